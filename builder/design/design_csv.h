#pragma once
// Writes a design in the parameters' units, ready to become a family's params.csv.
#include <ostream>

#include "design/design.h"
#include "design/parameter_spec.h"

namespace isoquad::design {

// Returns the point mapped from [0,1]^d to the parameter ranges.
Point scaleToRanges(const Point& unit_point, const std::vector<Parameter>& params);

// Writes a header of parameter names, `name[unit]` when the unit is known, and one row per
// point (8 significant digits).
void writeDesignCsv(std::ostream& out, const Design& design, const std::vector<Parameter>& params);

}  // namespace isoquad::design
