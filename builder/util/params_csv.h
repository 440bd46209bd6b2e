#pragma once
// A family file: `params.csv` with header `mesh,<p1>,<p2>,...` and one row per instance; a
// parameter's header cell may carry its unit, `height[mm]` (util/parameter_header.h).
// Mesh paths are relative to the CSV's folder; parameters must be finite numbers. The one
// reader of the format: the family stages and the ROM (rom/param_table.h) both use it.
#include <string>
#include <vector>

namespace isoquad {

struct FamilyInstance {
  std::string mesh;              // path as resolved (CSV folder + cell), for opening
  std::string mesh_cell;         // as written in the CSV
  std::vector<double> params;    // one per parameter name
  size_t row = 0;                // 1-based line number in the CSV
};

struct FamilyTable {
  std::string csv_path;
  std::vector<std::string> parameter_names;
  std::vector<std::string> parameter_units;  // one per name; "" when its header cell has no [unit]
  std::vector<FamilyInstance> instances;
};

// Returns the parsed table; throws InputError naming the CSV, the line and the column for a bad
// header, a wrong cell count, a non-numeric or non-finite value, or an empty family.
// Plain CSV: a cell may be wrapped in double quotes as a whole (spreadsheets write them);
// quotes inside a cell, and so commas inside quotes, are refused. '#' lines and blank lines
// are skipped.
FamilyTable readParamsCsv(const std::string& csv_path);

}  // namespace isoquad
