#include "util/params_csv.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <stdexcept>

#include "util/input_error.h"
#include "util/parameter_header.h"

namespace isoquad {
namespace {

std::string trim(const std::string& s) {
  size_t b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

std::vector<std::string> splitCells(const std::string& line) {
  std::vector<std::string> cells;
  size_t start = 0;
  while (true) {
    size_t comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) return cells;
    start = comma + 1;
  }
}

std::string folderOf(const std::string& path) {
  auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}

}  // namespace

FamilyTable readParamsCsv(const std::string& csv_path) {
  std::ifstream in(csv_path);
  if (!in) throw InputError(csv_path, "cannot open the family file");
  FamilyTable t;
  t.csv_path = csv_path;
  std::string line;
  size_t line_no = 0;
  bool have_header = false;
  const std::string folder = folderOf(csv_path);
  auto fail = [&](const std::string& what) {
    throw InputError(csv_path, "line " + std::to_string(line_no) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++line_no;
    std::string body = trim(line);
    if (body.empty() || body[0] == '#') continue;
    auto cells = splitCells(body);
    for (size_t c = 0; c < cells.size(); ++c) {
      std::string& cell = cells[c];
      if (cell.size() >= 2 && cell.front() == '"' && cell.back() == '"') cell = trim(cell.substr(1, cell.size() - 2));
      if (cell.find('"') != std::string::npos)
        fail("column " + std::to_string(c + 1) + ": quotes inside a cell (or commas inside quotes) are not supported");
    }
    if (!have_header) {
      if (cells[0] != "mesh") fail("header must start with 'mesh', found '" + cells[0] + "'");
      std::set<std::string> names;
      for (size_t c = 1; c < cells.size(); ++c) {
        if (cells[c].empty()) fail("column " + std::to_string(c + 1) + ": empty parameter name");
        ParameterHeader h;
        try {
          h = parseParameterHeader(cells[c]);
        } catch (const std::invalid_argument& e) {
          fail("column " + std::to_string(c + 1) + ": " + e.what());
        }
        if (!names.insert(h.name).second) fail("column " + std::to_string(c + 1) + ": parameter '" + h.name + "' repeated");
        t.parameter_names.push_back(h.name);
        t.parameter_units.push_back(h.unit);
      }
      have_header = true;
      continue;
    }
    if (cells.size() != t.parameter_names.size() + 1)
      fail(std::to_string(cells.size()) + " cells, the header has " + std::to_string(t.parameter_names.size() + 1));
    FamilyInstance inst;
    inst.row = line_no;
    inst.mesh_cell = cells[0];
    if (inst.mesh_cell.empty()) fail("column 1 (mesh): empty path");
    inst.mesh = inst.mesh_cell[0] == '/' ? inst.mesh_cell : folder + inst.mesh_cell;
    for (size_t c = 1; c < cells.size(); ++c) {
      const std::string& v = cells[c];
      char* end = nullptr;
      errno = 0;
      double d = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(d))
        fail("column " + std::to_string(c + 1) + " (" + t.parameter_names[c - 1] + "): '" + v +
             "' is not a finite number");
      inst.params.push_back(d);
    }
    t.instances.push_back(std::move(inst));
  }
  if (!have_header) throw InputError(csv_path, "empty family file: no 'mesh,...' header");
  if (t.instances.empty()) throw InputError(csv_path, "no instances (only a header)");
  return t;
}

}  // namespace isoquad
