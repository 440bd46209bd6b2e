#pragma once
// Where two surface curves on the same mesh meet.
#include <vector>

#include "mesh/tri_mesh.h"
#include "surface/surface_point.h"

namespace isoquad {

struct CurveCrossing {
  SurfacePoint point;
  double param_a = 0;  // segment index in curve a plus the fraction along it
  double param_b = 0;  // same for curve b
};

// Returns the points where curves a and b cross or touch, sorted along a; collinear overlaps
// are reported by their two end points. Segments that share no face are skipped.
std::vector<CurveCrossing> intersect_curves(const TriMesh& mesh, const SurfaceCurve& a, const SurfaceCurve& b);
// Returns a copy of c with the points at the given parameters (segment index + fraction) inserted in order.
SurfaceCurve insert_points(const TriMesh& mesh, const SurfaceCurve& c, std::vector<std::pair<double, SurfacePoint>> at);
// Returns a and b with their crossings inserted into both, so that cut_along accepts them together.
std::pair<SurfaceCurve, SurfaceCurve> with_crossings(const TriMesh& mesh, const SurfaceCurve& a, const SurfaceCurve& b);

}  // namespace isoquad
