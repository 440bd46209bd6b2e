#pragma once
// Point location in a map's parameter domain (the mesh's triangles drawn at their uv images)
// and the paper's "partial line inverse mapping": a straight segment of the domain pulled
// back onto the surface as a surface curve, crossing the uv triangulation's edges exactly.
#include <vector>

#include <Eigen/Core>

#include "mesh/tri_mesh.h"
#include "surface/result.h"
#include "surface/surface_point.h"

namespace isoquad {

// A uniform grid of uv triangles (about one triangle per cell); the mesh must outlive it.
class UvLocator {
 public:
  // Builds the grid for `mesh` drawn at per-vertex coordinates `uv`.
  UvLocator(const TriMesh& mesh, std::vector<Eigen::Vector2d> uv);
  // Returns the surface point whose image is q; error if q lies outside every triangle (beyond tol).
  Result<SurfacePoint> locate(const Eigen::Vector2d& q, double tol = 1e-9) const;
  // Returns the surface curve whose image is the segment a-b (ends and every edge crossing); error if it leaves the domain.
  Result<SurfaceCurve> inverse_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  // Returns the uv image of a surface point of the mesh (NaN for an invalid point or map).
  Eigen::Vector2d image(const SurfacePoint& p) const;

 private:
  std::vector<int> candidates(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) const;
  const TriMesh* mesh_;
  std::vector<Eigen::Vector2d> uv_;
  Eigen::Vector2d lo_, cell_;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> cells_;
};

}  // namespace isoquad
