#pragma once
// A design: points in the unit cube [0,1]^d, one row per point. Scaled to the parameter
// ranges only when written (design_csv.h), so metrics compare designs of any units.
#include <vector>

namespace isoquad::design {

using Point = std::vector<double>;
using Design = std::vector<Point>;

}  // namespace isoquad::design
