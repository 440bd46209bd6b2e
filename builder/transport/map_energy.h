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

// Returns the x in [lo, hi] where f is least, by golden-section search with `steps` evaluations
// after the two first (f unimodal on the interval; else a local minimum).
template <class F>
double goldenSection(F f, double lo, double hi, int steps) {
  const double g = 0.6180339887498949;
  double a = lo, b = hi, x1 = b - g * (b - a), x2 = a + g * (b - a);
  double f1 = f(x1), f2 = f(x2);
  for (int i = 0; i < steps; ++i) {
    if (f1 <= f2) b = x2, x2 = x1, f2 = f1, x1 = b - g * (b - a), f1 = f(x1);
    else a = x1, x1 = x2, f1 = f2, x2 = a + g * (b - a), f2 = f(x2);
  }
  return f1 <= f2 ? x1 : x2;
}

}  // namespace isoquad::transport
