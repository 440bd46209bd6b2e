#pragma once
// The "sectors" template of a loops-n region (templates.h): a face with holes between an
// inner and an outer loop — the casting's flange faces (rim outside, hub or bore inside, bolt
// holes between). Radial arcs from the inner to the outer loop, one in each angular gap
// between consecutive holes, split the face into one sector per hole; each sector is then an
// annulus (its outer loop: inner-loop piece, radial, outer-loop piece, radial) round its hole,
// which the annulus template turns into an O-grid (four arcs from the sector's corners to the
// hole). Unlike a pants decomposition it leaves no two layout curves running side by side in
// a narrow waist, and every node sits at a family-consistent place: the radials at the middle
// of the holes' angular gaps, seen round the inner loop's axis (the normal of its best-fit
// plane through its centroid).
//
// A radial is the line of constant angle round that axis from its inner node: the integral
// curve of the radial direction projected into each face, straight on a planar face. Meant for
// flat or gently curved faces round an axis (CAD flanges, plates); needs the inner loop
// star-shaped round its centroid in its plane, the holes at disjoint angles round it and each
// radial reaching the outer loop; otherwise the error says which, and the caller may fall back
// to the pants route.
#include <string>
#include <vector>

#include "mesh/tri_mesh.h"
#include "surface/result.h"
#include "surface/surface_point.h"

namespace isoquad {

struct SectorRadials {
  std::vector<int> hole_order;         // holes by angle round the inner loop, starting with hole 0
  std::vector<SurfacePoint> inner;     // node k on the inner loop: in the gap after hole_order[k]
  std::vector<SurfacePoint> outer;     // where radial k lands on the outer loop
  std::vector<SurfaceCurve> radials;   // radial k: inner[k] -> outer[k]
};

// Returns the radials of region mesh `m` whose boundary loops are `inner`, `outer` and the
// `holes` (vertex lists of `m`, at least two holes); error naming `where` and the cause.
Result<SectorRadials> sectorRadials(const TriMesh& m, const std::vector<int>& inner, const std::vector<int>& outer,
                                    const std::vector<std::vector<int>>& holes, const std::string& where);

}  // namespace isoquad
