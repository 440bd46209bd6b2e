#pragma once
// Arcs across an annulus between GIVEN nodes on its two loops (the paper's partial line
// inverse mapping): the annulus is opened along a seam into the unit square (`map_annulus`,
// MVC with a convex boundary, hence bijective), each near node is paired with a far node and
// the straight segment between their images is pulled back onto the surface. Straight
// segments between the rims x = 0 and x = 1 of a bijective map cross each other iff their
// end orders differ, which is checked, so the arcs are disjoint on the surface too.
// Not purely straight in uv at a corner node (a ring end, interior angle < 150°): the arc first
// runs ~2 edge lengths along the wedge's bisector on the surface and the segment starts there
// (checked against the other segments), since the map squeezes the wedge and a segment from
// its tip leaves at a poor angle. And where the whole arc from a corner node allowed by
// options.straight_from lies on a flat stretch, it is the straight 3D segment to its far
// node instead (if it reaches it without touching the rim and crosses no other arc in the
// map): the pulled-back segment zigzags at the vertices of the large triangles there.
#include <string>
#include <vector>

#include "mesh/tri_mesh.h"
#include "surface/result.h"
#include "surface/surface_point.h"

namespace isoquad {

struct AnnulusArcsOptions {
  // The near node the seam starts from; -1: near node 0, then the next ones, then the rim
  // points halfway between them, while the seam cannot be traced, the map folds, a segment
  // would have to cross the seam, or two arcs would cross.
  int seed = -1;
  // Node names for error messages (default: "near node i" / "far node j").
  std::vector<std::string> near_names, far_names;
  // No far nodes given: arc i runs straight across the opened annulus from near node i (at
  // its height y) and its end on the other rim is far node i (partner = identity). Arcs and
  // far nodes come from one map, so they never cross, and never meet the way gradient lines
  // converging on a concave stretch of the far loop do.
  bool straight_across = false;
  // Far node i pairs with near node i (an instance replaying the reference's pairing): only
  // the whole turns of the cover are chosen by least twist; error if the far nodes are not in
  // the near nodes' cyclic order. Otherwise the cyclic shift of least total twist pairs them.
  bool pair_in_order = false;
  // Per near node: true where straight arcs may start (the caller: in the annuli of CAD faces
  // with vertices, where CAD meshers leave fans of large triangles): there, if the node is a
  // corner of the annulus and its whole arc lies on a flat stretch, the arc is the straight 3D
  // segment to its far node. Empty: none.
  std::vector<bool> straight_from;
};

struct AnnulusArcs {
  std::vector<SurfaceCurve> arcs;  // arcs[i] runs from near[i] to far[partner[i]], on the cylinder
  std::vector<int> partner;        // near node -> far node
};

// Returns the arcs between the near nodes (boundary points on one rim of `cylinder`) and as
// many far nodes (on the other rim), paired in loop order with the cyclic shift of least total
// twist; error naming the nodes when a node is off its rim, the counts differ, a segment
// would have to cross the seam, or two arcs would cross.
Result<AnnulusArcs> annulusArcs(const TriMesh& cylinder, const std::vector<SurfacePoint>& near,
                                const std::vector<SurfacePoint>& far, const AnnulusArcsOptions& options = {});

// Returns, per near node (boundary points on one rim of `cylinder`), the end of its straight-
// across arc (annulusArcs with `straight_across`): the point of the other rim at its height.
Result<std::vector<SurfacePoint>> oppositeRimPoints(const TriMesh& cylinder, const std::vector<SurfacePoint>& near);

}  // namespace isoquad
