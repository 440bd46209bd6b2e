#pragma once
// Discrete Gaussian curvature: a vertex's angle defect is the integral of K over its
// neighbourhood, and the sum over a region equals 2 pi chi minus the geodesic turning of the
// region's boundary (discrete Gauss-Bonnet), so sums over bands are exact where per-vertex
// values are noisy (an irregular triangulation of a cylinder has defects of both signs).
#include <vector>

#include "mesh/tri_mesh.h"

namespace isoquad {

// Returns per vertex 2 pi minus the sum of its corner angles; 0 on boundary vertices (their
// defect is the boundary's geodesic curvature, not Gaussian curvature).
std::vector<double> angleDefects(const TriMesh& mesh);

}  // namespace isoquad
