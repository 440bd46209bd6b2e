#pragma once
// Space-filling measures of a design in the unit cube.
#include "design/design.h"

namespace isoquad::design {

// Returns the smallest Euclidean distance between two points of the design (normalised
// [0,1]^d coordinates); infinity for fewer than two points.
double minPairwiseDistance(const Design& design);

}  // namespace isoquad::design
