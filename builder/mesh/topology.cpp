#include "mesh/topology.h"

#include <algorithm>

namespace isoquad {

int faceComponents(const TriMesh& mesh, std::vector<int>& component) {
  component.assign(mesh.n_faces(), -1);
  int n = 0;
  std::vector<TriMesh::FaceHandle> stack;
  for (auto seed : mesh.faces()) {
    if (component[seed.idx()] >= 0) continue;
    component[seed.idx()] = n;
    stack.push_back(seed);
    while (!stack.empty()) {
      auto f = stack.back();
      stack.pop_back();
      for (auto g : mesh.ff_range(f))
        if (component[g.idx()] < 0) {
          component[g.idx()] = n;
          stack.push_back(g);
        }
    }
    ++n;
  }
  return n;
}

std::vector<BoundaryLoop> boundaryLoops(const TriMesh& mesh) {
  std::vector<char> seen(mesh.n_halfedges(), 0);
  std::vector<BoundaryLoop> loops;
  for (auto h : mesh.halfedges()) {
    if (!mesh.is_boundary(h) || seen[h.idx()]) continue;
    BoundaryLoop loop;
    loop.first_vertex = mesh.from_vertex_handle(h).idx();
    for (auto g = h; !seen[g.idx()]; g = mesh.next_halfedge_handle(g)) {
      seen[g.idx()] = 1;
      ++loop.edges;
      loop.length += mesh.calc_edge_length(g);
    }
    loops.push_back(loop);
  }
  std::stable_sort(loops.begin(), loops.end(),
                   [](const BoundaryLoop& a, const BoundaryLoop& b) { return a.length > b.length; });
  return loops;
}

Topology computeTopology(const TriMesh& mesh, bool orientable) {
  Topology t;
  t.vertices = mesh.n_vertices();
  t.edges = mesh.n_edges();
  t.faces = mesh.n_faces();
  std::vector<int> comp;
  t.components = faceComponents(mesh, comp);
  // Isolated vertices are a component each (chi 1 each); the readers drop them, so count
  // only what faces reach.
  t.boundaries = boundaryLoops(mesh);
  t.euler = long(t.vertices) - long(t.edges) + long(t.faces);
  t.genus = (2L * t.components - t.euler - long(t.boundaries.size())) / 2;
  t.orientable = orientable;
  return t;
}

}  // namespace isoquad
