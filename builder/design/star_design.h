#pragma once
// The "star" sparse design of the MEG-IsoQuad paper: the centre plus 4 levels along each axis.
#include "design/design.h"

namespace isoquad::design {

// The normalised levels used along each axis, the centre 0.5 excluded: 0, 0.25, 0.75, 1
// (min, mid-low, mid-high, max).
const std::vector<double>& starLevels();

// Returns 1 + 4*d points: the centre, then for each axis in order the 4 star levels on that
// axis with every other coordinate at the centre.
Design starDesign(int dims);

}  // namespace isoquad::design
