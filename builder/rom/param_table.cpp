#include "rom/param_table.h"

#include "util/input_error.h"
#include "util/params_csv.h"

namespace isoquad::rom {

ParamTable readParamTable(const std::string& csv_path) {
  const FamilyTable f = readParamsCsv(csv_path);
  // A ROM needs at least one parameter to interpolate over; the family stages do not.
  if (f.parameter_names.empty()) throw InputError(csv_path, "line 1: no parameter columns after 'mesh'");
  ParamTable t;
  t.csv_path = csv_path;
  t.names = f.parameter_names;
  t.units = f.parameter_units;
  t.values.resize(Eigen::Index(f.instances.size()), Eigen::Index(t.names.size()));
  for (size_t i = 0; i < f.instances.size(); ++i) {
    t.meshes.push_back(f.instances[i].mesh);
    for (size_t c = 0; c < t.names.size(); ++c) t.values(Eigen::Index(i), Eigen::Index(c)) = f.instances[i].params[c];
  }
  return t;
}

std::map<std::string, std::string> parameterUnits(const ParamTable& table) {
  std::map<std::string, std::string> units;
  for (size_t c = 0; c < table.names.size() && c < table.units.size(); ++c)
    if (!table.units[c].empty()) units[table.names[c]] = table.units[c];
  return units;
}

}  // namespace isoquad::rom
