#pragma once
// Per-vertex principal curvatures and directions from a jet fit (CGAL Monge_via_jet_fitting,
// degree 2) over a k-ring neighbourhood grown until it holds enough points. Stored as named
// OpenMesh vertex properties so later stages (the cross field) find them by name.
#include "mesh/tri_mesh.h"

namespace isoquad {

inline constexpr const char* kPropK1 = "isoquad:k1";  // double, larger principal curvature
inline constexpr const char* kPropK2 = "isoquad:k2";  // double, smaller principal curvature
inline constexpr const char* kPropD1 = "isoquad:d1";  // Vec3, unit direction of k1
inline constexpr const char* kPropD2 = "isoquad:d2";  // Vec3, unit direction of k2

struct CurvatureOptions {
  int rings = 2;           // neighbourhood radius in edges, grown (up to 4) if points are few
  size_t min_points = 16;  // fit points wanted; a degree-2 jet needs at least 6
};

struct CurvatureSummary {
  size_t fitted = 0, failed = 0;  // failed vertices get NaN curvatures
  double k1_min = 0, k1_max = 0, k2_min = 0, k2_max = 0;
  double mean_abs_gaussian = 0;  // mean |k1 k2| over fitted vertices
};

// Returns a summary; fills the four properties (created if missing). Sign convention: with
// outward normals (as --repair orients closed meshes), a convex sphere of radius r has
// k1 = k2 = 1/r. Vertices on sharp edges get the fit across the crease (large values).
CurvatureSummary computePrincipalCurvatures(TriMesh& mesh, const CurvatureOptions& options = {});

}  // namespace isoquad
