#pragma once
// Helpers shared by the surface tests: the rims of makeCylinder (z = 0 and z = 2).
#include <cmath>
#include <vector>

#include "mesh/tri_mesh.h"

namespace isoquad::test {

// Returns the vertex indices whose z equals `z` (within 1e-9).
inline std::vector<int> vertices_at_height(const TriMesh& m, double z) {
  std::vector<int> out;
  for (auto v : m.vertices())
    if (std::abs(m.point(v)[2] - z) < 1e-9) out.push_back(v.idx());
  return out;
}

// Returns the Euler characteristic V - E + F.
inline long euler_characteristic(const TriMesh& m) {
  return long(m.n_vertices()) - long(m.n_edges()) + long(m.n_faces());
}

// Returns the total area of the mesh.
inline double total_area(const TriMesh& m) {
  double a = 0;
  for (auto f : m.faces()) {
    auto h = m.halfedge_handle(f);
    Vec3 p0 = m.point(m.from_vertex_handle(h)), p1 = m.point(m.to_vertex_handle(h)),
         p2 = m.point(m.to_vertex_handle(m.next_halfedge_handle(h)));
    a += 0.5 * (p1 - p0).cross(p2 - p0).norm();
  }
  return a;
}

}  // namespace isoquad::test
