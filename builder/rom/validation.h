#pragma once
// Held-out validation: evaluate a ROM at instances it was not built from and measure the
// vertex errors against their meshes.
#include <string>
#include <vector>

#include "rom/param_table.h"
#include "rom/rom.h"
#include "util/progress.h"

namespace isoquad::rom {

struct ValidationResult {
  std::vector<std::string> meshes;
  std::vector<double> rms, max;  // per instance, length units
  double rms_all = 0, max_all = 0;
  size_t extrapolated = 0;       // instances outside the training ranges
};

// Returns the vertex errors of `rom` at every instance of `table` (columns matched by
// parameter name); throws std::runtime_error naming the file and instance on a missing
// parameter or a mesh whose connectivity differs from the ROM's.
ValidationResult validateRom(const Rom& rom, const ParamTable& table, Progress& progress);

}  // namespace isoquad::rom
