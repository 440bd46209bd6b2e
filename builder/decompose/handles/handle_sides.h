#pragma once
// The two sides of a handle loop. On the input a handle loop is ONE closed curve; cut open it
// is two boundary loops (of the genus-0 remainder, later of the pants), which the layout must
// tell apart the same way on every instance: by the side of the loop's direction their faces
// lie on, the direction fixed family-wide by the loop's vector area (decompose.cpp).
#include <vector>

#include "mesh/tri_mesh.h"
#include "surface/result.h"
#include "surface/surface_point.h"

namespace isoquad {

// Returns the vector area (1/2 sum p_i x p_i+1) of the closed polyline `p`: its normal
// direction says which way the polyline runs.
Vec3 vectorArea(const std::vector<Vec3>& p);
// Returns 0 if the faces of `patch` at its boundary loop `loop` (patch vertices, consecutive
// ones joined by a boundary edge) lie left of a closed curve through the same points run in
// the direction of `curve` (its vector area `curve_area`), 1 if they lie right; error if the
// loop and the curve run neither way (vector areas about orthogonal).
Result<int> sideOfCurve(const TriMesh& patch, const std::vector<int>& loop, const Vec3& curve_area);
// Returns `c` (on `cut`, a mesh made from `uncut` by duplicating vertices and keeping its
// faces in order, as cutAlongLoop does) as a curve on `uncut`; `cut_to_uncut` maps vertices.
Result<SurfaceCurve> curveOnUncut(const TriMesh& uncut, const TriMesh& cut, const std::vector<int>& cut_to_uncut,
                                  const SurfaceCurve& c);

}  // namespace isoquad
