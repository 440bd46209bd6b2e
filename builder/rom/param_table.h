#pragma once
// params.csv of a family as the ROM reads it: header `mesh,<p1>,...,<pD>`, one instance a
// row, mesh paths relative to the CSV. (The family module has its own reader downstream of
// rom; this small one exists so rom does not link family. They may be merged later.)
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace isoquad::rom {

struct ParamTable {
  std::string csv_path;
  std::vector<std::string> names;   // D parameter names
  std::vector<std::string> meshes;  // n mesh paths, resolved against the CSV's folder
  Eigen::MatrixXd values;           // n x D
};

// Returns the table in `csv_path`; throws std::runtime_error naming the file, line and column
// of the first problem (missing file, bad header, wrong field count, non-numeric value).
ParamTable readParamTable(const std::string& csv_path);

}  // namespace isoquad::rom
