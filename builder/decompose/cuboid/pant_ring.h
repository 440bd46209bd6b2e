#pragma once
// The pant's "hub-ring" scheme (templates.h): four hub nodes and the ring that splits the pant
// into two annuli. Computed on the pant region's own mesh.
#include <array>
#include <vector>

#include "mesh/tri_mesh.h"
#include "surface/result.h"
#include "surface/surface_point.h"

namespace isoquad {

struct HubRing {
  // On the hub, in the hub loop's order: g's max, the ring's start, g's min, the ring's end.
  std::array<SurfacePoint, 4> nodes;
  SurfaceCurve ring;  // from nodes[1] to nodes[3]
};

// Returns the hub nodes and ring of a pant whose loops are `hub`, `zero` and `one` (vertex
// lists in boundary order); error when g along the hub is not unimodal or the ring is not one curve.
Result<HubRing> hubRing(const TriMesh& pant, const std::vector<int>& hub, const std::vector<int>& zero,
                        const std::vector<int>& one, double level);

}  // namespace isoquad
