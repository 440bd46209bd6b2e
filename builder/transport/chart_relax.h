#pragma once
// Internal to the transport: the instance's disk map improved so that the map instance ->
// reference is as rigid as possible (ARAP, Liu et al. 2008, local/global), its boundary kept:
// per instance triangle the closest rotation to the composite Jacobian (instance triangle ->
// its image on the reference surface, through the reference's disk map), then one sparse
// Cholesky solve for the interior uv. The MVC map is the start.
//
// The strain is measured in an L1 norm, not squared (iteratively reweighted: each triangle's
// weight 1 / its strain): a least-squares energy spreads a change that happens in one place (an
// arm that shortens) over the whole region, so vertices slide where the shape did not change;
// the L1 minimiser keeps the strain where it must be and leaves the rest rigid (the T-shape's
// fixed junction: 6.0 -> 2.1 edge lengths of drift, docs/layout.md). A step is shortened (halved,
// at most 6 times) until no triangle flips and the worst triangle's shape under the map gets no
// worse than the floor below (a step rejection standing in for the injectivity barrier).
#include "transport/region_chart.h"

namespace isoquad::transport {

struct RelaxReport {
  int iterations = 0;        // iterations taken
  bool stopped_by_flip = false;
};

struct RelaxOptions {
  int iterations = 40;  // local/global steps (the reweighting settles in about 20)
  // The strain's norm: 1 (L1, the default) or 2 (least squares, plain ARAP).
  double norm = 1;
  // Strains below this (relative to the triangle's size) weigh as this one: the L1 weights' floor,
  // a strain of 1 %, the order of what two triangulations of one surface differ by (a map
  // between them is piecewise linear over both: its strain there is noise, not shape).
  double strain_floor = 1e-2;
  // A step may not squash a triangle below this shape (det / squared Frobenius norm of the
  // composite Jacobian: 1/2 for a similarity; 0.01 = a 100:1 stretch), unless it already was:
  // the L1 weights would otherwise let a triangle in the strained part collapse. (A floor of
  // 0.1 also held the least-squares steps back: the affine family's drift went 0.97 -> 2.2.)
  double worst_shape = 0.01;
};

// Improves inst's interior uv against `ref` (the paired reference chart) and rebuilds its
// locator; error when the solve fails.
Result<RelaxReport> relaxChart(const RegionChart& ref, RegionChart& inst, const RelaxOptions& options = {});

}  // namespace isoquad::transport
