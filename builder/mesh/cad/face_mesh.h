#pragma once
// Internal to builder/mesh/cad: one B-Rep face's BRepMesh triangulation while its boundary
// segments are split at the points its edges were sampled at.
#include <array>
#include <vector>

#include <gp_Pnt.hxx>

namespace isoquad::cad::detail {

struct FaceMesh {
  std::vector<gp_Pnt> xyz;
  std::vector<int> point;                  // output point id of each node, -1 until assigned
  std::vector<std::array<int, 3>> tris;    // node ids, in the face's orientation of (u, v)

  int addNode(const gp_Pnt& x, int id);
  // Splits the triangle on boundary segment a-b at `between` (new nodes in order from a to b).
  // Returns false if no triangle has that segment.
  bool splitBoundary(int a, int b, const std::vector<int>& between);
};

}  // namespace isoquad::cad::detail
