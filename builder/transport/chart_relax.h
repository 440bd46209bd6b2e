#pragma once
// Internal to the transport: the instance's disk map improved so that the map instance ->
// reference is as rigid as possible (ARAP, Liu et al. 2008, local/global), its boundary kept:
// per instance triangle the closest rotation to the composite Jacobian (instance triangle ->
// its image on the reference surface, through the reference's disk map), then one sparse
// Cholesky solve for the interior uv. The MVC map is the start; an iteration that would flip a
// triangle is not taken (a step rejection standing in for the injectivity barrier).
#include "transport/region_chart.h"

namespace isoquad::transport {

struct RelaxReport {
  int iterations = 0;        // iterations taken
  bool stopped_by_flip = false;
};

// Improves inst's interior uv against `ref` (the paired reference chart) in `iterations`
// local/global steps and rebuilds its locator; error when the solve fails.
Result<RelaxReport> relaxChart(const RegionChart& ref, RegionChart& inst, int iterations);

}  // namespace isoquad::transport
