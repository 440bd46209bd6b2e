#pragma once
// A parameter space read from a SPEC.csv with header `name,min,max[,unit]`; a name cell may
// also carry its unit as `height[mm]` (util/parameter_header.h).
#include <string>
#include <vector>

namespace isoquad::design {

struct Parameter {
  std::string name;
  double min = 0, max = 0;
  std::string unit;  // empty when the SPEC gives none
};

// Returns the parameters of SPEC.csv; throws std::runtime_error naming the file, the line
// and the fault (bad header, non-numeric bound, min >= max, duplicate or empty name, a bad or
// contradicting unit).
std::vector<Parameter> readParameterSpec(const std::string& path);

}  // namespace isoquad::design
