#pragma once
// params.csv of a family as the ROM needs it: the parameter values as one n x D matrix next
// to the mesh paths. Read by the one params.csv reader (util/params_csv.h).
#include <map>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace isoquad::rom {

struct ParamTable {
  std::string csv_path;
  std::vector<std::string> names;   // D parameter names
  std::vector<std::string> units;   // D units from the header's `name[unit]` cells ("" if none)
  std::vector<std::string> meshes;  // n mesh paths, resolved against the CSV's folder
  Eigen::MatrixXd values;           // n x D
};

// Returns the table in `csv_path`; throws InputError (util/input_error.h) naming the file,
// line and column of the first problem (missing file, bad header, wrong field count,
// non-numeric value, no parameter column).
ParamTable readParamTable(const std::string& csv_path);

// Returns parameter name -> unit for the columns whose header gives one (RomOptions::units).
std::map<std::string, std::string> parameterUnits(const ParamTable& table);

}  // namespace isoquad::rom
