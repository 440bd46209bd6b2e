#pragma once
// Internal to builder/mesh/cad: one B-Rep face's triangulation in its parameter plane, refined
// so no triangle edge is longer than a given length (BRepMesh bounds only the deflection, so on
// gently curved faces it leaves triangles as long as the face), new points on the exact surface.
#include <array>
#include <map>
#include <utility>
#include <vector>

#include <BRepAdaptor_Surface.hxx>
#include <gp_Pnt.hxx>
#include <gp_Pnt2d.hxx>

namespace isoquad::cad::detail {

struct FaceMesh {
  std::vector<gp_Pnt2d> uv;
  std::vector<gp_Pnt> xyz;
  std::vector<int> point;                  // output point id of each node, -1 until assigned
  std::vector<std::array<int, 3>> tris;    // node ids, in the face's orientation of (u, v)
  std::map<std::pair<int, int>, int> on_edge;  // node pairs (low, high) along a B-Rep edge

  int addNode(const gp_Pnt2d& p, const gp_Pnt& x, int id);
  // Splits the triangle on boundary segment a-b at `between` (new nodes in order from a to b).
  // Returns false if no triangle has that segment.
  bool splitBoundary(int a, int b, const std::vector<int>& between);
  // Bisects edges longer than `max_edge` (longest first, at the middle in (u, v), evaluated on
  // `surface`) until none is, never a B-Rep edge segment; then flips interior edges whose two
  // opposite angles add up to more than 180 deg (Delaunay) where the flip keeps both
  // triangles' orientation in (u, v).
  void refine(const BRepAdaptor_Surface& surface, double max_edge);
  // True when no triangle is flat in space (area below `min_area`) and no two nodes share a
  // position unless they are the same output point (a seam's two sides).
  bool sound(double min_area) const;

 private:
  bool splitLongEdges(const BRepAdaptor_Surface& surface, double max_edge);
  size_t flipTowardsDelaunay(double max_edge);
};

}  // namespace isoquad::cad::detail
