#include "mesh/feature_curves.h"

namespace isoquad {

std::vector<int> featureDegrees(const TriMesh& mesh, const std::vector<char>& feature) {
  std::vector<int> degree(mesh.n_vertices(), 0);
  for (auto e : mesh.edges())
    if (feature[size_t(e.idx())]) {
      ++degree[size_t(mesh.to_vertex_handle(mesh.halfedge_handle(e, 0)).idx())];
      ++degree[size_t(mesh.from_vertex_handle(mesh.halfedge_handle(e, 0)).idx())];
    }
  return degree;
}

void chainFeatureCurves(const TriMesh& mesh, const std::vector<char>& feature, const std::vector<char>& corner,
                        FeatureGraph& g) {
  auto is_feature = [&](TriMesh::HalfedgeHandle h) { return feature[size_t(mesh.edge_handle(h).idx())] != 0; };
  // From every corner along each unvisited feature edge until the next corner.
  std::vector<char> used(mesh.n_edges(), 0);
  auto walk = [&](TriMesh::HalfedgeHandle h, FeatureCurve& c) {
    c.boundary = mesh.is_boundary(mesh.edge_handle(h));
    c.vertices.push_back(mesh.from_vertex_handle(h).idx());
    while (true) {
      used[size_t(mesh.edge_handle(h).idx())] = 1;
      c.length += mesh.calc_edge_length(h);
      auto v = mesh.to_vertex_handle(h);
      if (corner[size_t(v.idx())]) {
        c.vertices.push_back(v.idx());
        return;
      }
      TriMesh::HalfedgeHandle next;
      for (auto o : mesh.voh_range(v))
        if (is_feature(o) && !used[size_t(mesh.edge_handle(o).idx())]) next = o;
      if (!next.is_valid()) return;  // back at the start of a closed loop
      c.vertices.push_back(v.idx());
      h = next;
    }
  };
  for (int ci : g.corners)
    for (auto h : mesh.voh_range(TriMesh::VertexHandle(ci)))
      if (is_feature(h) && !used[size_t(mesh.edge_handle(h).idx())]) {
        FeatureCurve c;
        walk(h, c);
        g.curves.push_back(std::move(c));
      }
  for (auto e : mesh.edges())
    if (feature[size_t(e.idx())] && !used[size_t(e.idx())]) {
      FeatureCurve c;
      c.closed = true;
      walk(mesh.halfedge_handle(e, 0), c);
      g.curves.push_back(std::move(c));
    }
}

}  // namespace isoquad
