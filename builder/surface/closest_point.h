#pragma once
// The point of a triangle mesh nearest to a point in space, as a surface point (face and
// barycentrics, reduced to an edge or vertex point where it lies there), for placing points
// known only by their positions (a quad mesh's vertices on the mesh they were made on).
#include <memory>

#include "mesh/tri_mesh.h"
#include "surface/surface_point.h"

namespace isoquad {

class ClosestPoint {
 public:
  // Builds a search tree over `mesh`'s faces; the mesh must outlive the object.
  explicit ClosestPoint(const TriMesh& mesh);
  ~ClosestPoint();
  ClosestPoint(const ClosestPoint&) = delete;
  ClosestPoint& operator=(const ClosestPoint&) = delete;

  // The surface point nearest to x (invalid on a mesh without faces).
  SurfacePoint operator()(const Vec3& x) const;

 private:
  struct Tree;
  const TriMesh& mesh_;
  std::unique_ptr<Tree> tree_;
};

}  // namespace isoquad
