#pragma once
// Helpers shared by the surface tests: makeCylinder's rims (z = 0 and z = 2) and its harmonic
// height function, coordinate functions, topology and extremum checks.
#include <cmath>
#include <vector>

#include "mesh/tri_mesh.h"
#include "surface/harmonic.h"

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

// Returns the MVC harmonic function 0 on makeCylinder's bottom rim and 1 on its top rim.
inline std::vector<double> cylinder_height_function(const TriMesh& m) {
  return harmonic_function(m, vertices_at_height(m, 0.0), vertices_at_height(m, 2.0)).value;
}

// Returns coordinate `axis` of every vertex (a linear function on the mesh).
inline std::vector<double> coordinate(const TriMesh& m, int axis) {
  std::vector<double> out;
  for (auto v : m.vertices()) out.push_back(m.point(v)[axis]);
  return out;
}

// Returns an interior vertex with no lower or no higher neighbour (an extremum), or -1.
inline int interior_extremum(const TriMesh& m, const std::vector<double>& f) {
  for (auto v : m.vertices()) {
    if (m.is_boundary(v)) continue;
    bool lower = false, higher = false;
    for (auto w : m.vv_range(v)) {
      lower |= f[w.idx()] < f[v.idx()];
      higher |= f[w.idx()] > f[v.idx()];
    }
    if (!lower || !higher) return v.idx();
  }
  return -1;
}

}  // namespace isoquad::test
