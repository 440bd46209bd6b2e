#pragma once
// Smolyak sparse grid on nested Clenshaw-Curtis points.
#include <cstddef>

#include "design/design.h"

namespace isoquad::design {

// Returns the points of the level-`level` Smolyak grid in [0,1]^dims built on nested
// Clenshaw-Curtis nodes (1, 3, 5, 9, 17, ... points per 1-D level; level 0 is the centre).
// Counts follow the literature: d=2 gives 1, 5, 13, 29, 65 points for levels 0..4; level 1
// gives 2d+1, level 2 gives 2d^2+2d+1.
Design smolyakGrid(int dims, int level);

// Returns the number of points smolyakGrid(dims, level) would produce, without building it.
size_t smolyakGridSize(int dims, int level);

}  // namespace isoquad::design
