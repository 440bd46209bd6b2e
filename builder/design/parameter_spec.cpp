#include "design/parameter_spec.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "util/parameter_header.h"

namespace isoquad::design {
namespace {

std::string trim(const std::string& s) {
  size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  size_t e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) cells.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

double parseBound(const std::string& text, const std::string& where, const char* what) {
  char* end = nullptr;
  errno = 0;
  double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw std::runtime_error(where + ": " + what + " '" + text + "' is not a finite number");
  return v;
}

}  // namespace

std::vector<Parameter> readParameterSpec(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the parameter spec");
  std::string line;
  int lineno = 0;
  bool header_seen = false, has_unit = false;
  std::vector<Parameter> params;
  std::set<std::string> names;
  while (std::getline(in, line)) {
    ++lineno;
    std::string where = path + ":" + std::to_string(lineno);
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    auto cells = splitCsv(line);
    if (!header_seen) {
      bool ok = (cells.size() == 3 || cells.size() == 4) && cells[0] == "name" &&
                cells[1] == "min" && cells[2] == "max" && (cells.size() == 3 || cells[3] == "unit");
      if (!ok) throw std::runtime_error(where + ": header must be 'name,min,max' or 'name,min,max,unit', got '" + trim(line) + "'");
      has_unit = cells.size() == 4;
      header_seen = true;
      continue;
    }
    size_t expected = has_unit ? 4 : 3;
    // A missing trailing unit is allowed (an empty unit), nothing else is.
    if (cells.size() != expected && !(has_unit && cells.size() == 3))
      throw std::runtime_error(where + ": expected " + std::to_string(expected) + " columns, got " + std::to_string(cells.size()));
    Parameter p;
    if (cells[0].empty()) throw std::runtime_error(where + ": empty parameter name");
    try {
      ParameterHeader h = parseParameterHeader(cells[0]);
      p.name = h.name;
      p.unit = h.unit;
      // The unit column is written name[unit] into designs and tables: it obeys the same rule.
      if (has_unit && cells.size() == 4 && !cells[3].empty()) {
        const std::string& unit = cells[3];
        checkParameterUnit(unit);
        if (!p.unit.empty() && p.unit != unit)
          throw std::invalid_argument("'" + cells[0] + "' says unit '" + p.unit + "', the unit column '" + unit + "'");
        p.unit = unit;
      }
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(where + ": " + e.what());
    }
    if (!names.insert(p.name).second)
      throw std::runtime_error(where + ": parameter '" + p.name + "' appears twice");
    p.min = parseBound(cells[1], where, "min");
    p.max = parseBound(cells[2], where, "max");
    if (!(p.min < p.max))
      throw std::runtime_error(where + ": parameter '" + p.name + "' needs min < max, got [" + cells[1] + ", " + cells[2] + "]");
    params.push_back(p);
  }
  if (!header_seen) throw std::runtime_error(path + ": empty parameter spec (no header)");
  if (params.empty()) throw std::runtime_error(path + ": the spec lists no parameter");
  return params;
}

}  // namespace isoquad::design
