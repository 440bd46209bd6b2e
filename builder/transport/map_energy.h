#pragma once
// Internal to the transport: the distortion of the reference -> instance maps, measured on the
// instance's triangles (each vertex located in the reference's disk, the triangle compared
// with its image on the reference surface): area-weighted mean of the symmetric Dirichlet
// energy |J|^2 + |J^-1|^2, 4 for an isometry.
#include <vector>

#include "transport/region_chart.h"

namespace isoquad::transport {

// Returns the energy over the regions (ref[r] paired with inst[r]); infinity when a vertex
// cannot be located or a triangle's image degenerates.
double mapEnergy(const std::vector<RegionChart>& ref, const std::vector<RegionChart>& inst);
// The same for one region.
double regionEnergy(const RegionChart& ref, const RegionChart& inst, double* area = nullptr);

}  // namespace isoquad::transport
