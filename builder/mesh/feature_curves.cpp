#include "mesh/feature_curves.h"

namespace isoquad {

std::vector<int> featureDegrees(const TriMesh& mesh, OpenMesh::EPropHandleT<bool> feature) {
  std::vector<int> degree(mesh.n_vertices(), 0);
  for (auto e : mesh.edges())
    if (mesh.property(feature, e)) {
      ++degree[mesh.to_vertex_handle(mesh.halfedge_handle(e, 0)).idx()];
      ++degree[mesh.from_vertex_handle(mesh.halfedge_handle(e, 0)).idx()];
    }
  return degree;
}

void chainFeatureCurves(const TriMesh& mesh, FeatureGraph& g) {
  OpenMesh::EPropHandleT<bool> feature;
  OpenMesh::VPropHandleT<bool> corner;
  mesh.get_property_handle(feature, kPropFeatureEdge);
  mesh.get_property_handle(corner, kPropCorner);
  // From every corner along each unvisited feature edge until the next corner.
  std::vector<char> used(mesh.n_edges(), 0);
  auto walk = [&](TriMesh::HalfedgeHandle h, FeatureCurve& c) {
    c.boundary = mesh.is_boundary(mesh.edge_handle(h));
    c.vertices.push_back(mesh.from_vertex_handle(h).idx());
    while (true) {
      used[mesh.edge_handle(h).idx()] = 1;
      c.length += mesh.calc_edge_length(h);
      auto v = mesh.to_vertex_handle(h);
      if (mesh.property(corner, v)) {
        c.vertices.push_back(v.idx());
        return;
      }
      TriMesh::HalfedgeHandle next;
      for (auto o : mesh.voh_range(v))
        if (mesh.property(feature, mesh.edge_handle(o)) && !used[mesh.edge_handle(o).idx()]) next = o;
      if (!next.is_valid()) return;  // back at the start of a closed loop
      c.vertices.push_back(v.idx());
      h = next;
    }
  };
  for (int ci : g.corners)
    for (auto h : mesh.voh_range(TriMesh::VertexHandle(ci)))
      if (mesh.property(feature, mesh.edge_handle(h)) && !used[mesh.edge_handle(h).idx()]) {
        FeatureCurve c;
        walk(h, c);
        g.curves.push_back(std::move(c));
      }
  for (auto e : mesh.edges())
    if (mesh.property(feature, e) && !used[e.idx()]) {
      FeatureCurve c;
      c.closed = true;
      walk(mesh.halfedge_handle(e, 0), c);
      g.curves.push_back(std::move(c));
    }
}

}  // namespace isoquad
