#include "rom/param_table.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace isoquad::rom {
namespace {

std::string trim(const std::string& s) {
  size_t b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
  if (b == std::string::npos) return "";
  std::string t = s.substr(b, e - b + 1);
  if (t.size() >= 2 && t.front() == '"' && t.back() == '"') t = t.substr(1, t.size() - 2);
  return t;
}

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream ss(line);
  while (std::getline(ss, field, ',')) out.push_back(trim(field));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

std::string folderOf(const std::string& path) {
  auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}

}  // namespace

ParamTable readParamTable(const std::string& csv_path) {
  std::ifstream in(csv_path);
  if (!in) throw std::runtime_error(csv_path + ": cannot open: " + std::strerror(errno));
  ParamTable t;
  t.csv_path = csv_path;
  std::vector<std::vector<double>> rows;
  std::string line;
  size_t line_no = 0;
  bool header = false;
  const std::string base = folderOf(csv_path);
  while (std::getline(in, line)) {
    ++line_no;
    const std::string where = csv_path + ":" + std::to_string(line_no);
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    auto f = splitFields(line);
    if (!header) {
      if (f.empty() || f[0] != "mesh")
        throw std::runtime_error(where + ": header must start with 'mesh' (got '" + (f.empty() ? "" : f[0]) + "')");
      std::set<std::string> seen;
      for (size_t c = 1; c < f.size(); ++c) {
        if (f[c].empty()) throw std::runtime_error(where + ": empty parameter name in column " + std::to_string(c + 1));
        if (!seen.insert(f[c]).second) throw std::runtime_error(where + ": parameter '" + f[c] + "' appears twice");
        t.names.push_back(f[c]);
      }
      if (t.names.empty()) throw std::runtime_error(where + ": no parameter columns after 'mesh'");
      header = true;
      continue;
    }
    if (f.size() != t.names.size() + 1)
      throw std::runtime_error(where + ": " + std::to_string(f.size()) + " fields, the header has " +
                               std::to_string(t.names.size() + 1));
    if (f[0].empty()) throw std::runtime_error(where + ": empty mesh path");
    std::vector<double> v;
    for (size_t c = 1; c < f.size(); ++c) {
      char* end = nullptr;
      errno = 0;
      double x = std::strtod(f[c].c_str(), &end);
      if (f[c].empty() || *end != '\0' || errno == ERANGE || !std::isfinite(x))
        throw std::runtime_error(where + ": parameter '" + t.names[c - 1] + "' is not a number ('" + f[c] + "')");
      v.push_back(x);
    }
    t.meshes.push_back(f[0][0] == '/' ? f[0] : base + f[0]);
    rows.push_back(std::move(v));
  }
  if (!header) throw std::runtime_error(csv_path + ": empty file (no header)");
  if (rows.empty()) throw std::runtime_error(csv_path + ": no instances after the header");
  t.values.resize(Eigen::Index(rows.size()), Eigen::Index(t.names.size()));
  for (size_t i = 0; i < rows.size(); ++i)
    for (size_t c = 0; c < rows[i].size(); ++c) t.values(Eigen::Index(i), Eigen::Index(c)) = rows[i][c];
  return t;
}

}  // namespace isoquad::rom
