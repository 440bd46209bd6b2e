#include "field/feature_sectors.h"

#include "field/connection.h"

namespace isoquad::field {

FeatureStructure featureStructure(const TriMesh& mesh, const std::vector<char>& sharp) {
  FeatureStructure s;
  s.feature.assign(mesh.n_edges(), 0);
  for (auto e : mesh.edges())
    s.feature[size_t(e.idx())] = mesh.is_boundary(e) || (!sharp.empty() && sharp[size_t(e.idx())]);

  // Regions: faces joined across non-feature edges.
  s.region.assign(mesh.n_faces(), -1);
  std::vector<int> stack;
  for (auto f0 : mesh.faces()) {
    if (s.region[size_t(f0.idx())] >= 0) continue;
    s.region[size_t(f0.idx())] = s.regions;
    stack.assign(1, f0.idx());
    while (!stack.empty()) {
      const auto f = TriMesh::FaceHandle(stack.back());
      stack.pop_back();
      for (auto h : mesh.fh_range(f)) {
        if (s.feature[size_t(mesh.edge_handle(h).idx())]) continue;
        const int g = mesh.face_handle(mesh.opposite_halfedge_handle(h)).idx();
        if (s.region[size_t(g)] < 0) s.region[size_t(g)] = s.regions, stack.push_back(g);
      }
    }
    ++s.regions;
  }

  s.constraint_edge.assign(mesh.n_faces(), -1);
  for (auto f : mesh.faces()) {
    double best = -1;
    for (auto h : mesh.fh_range(f)) {
      const auto e = mesh.edge_handle(h);
      if (!s.feature[size_t(e.idx())]) continue;
      const double len = mesh.calc_edge_length(e);
      if (len > best) best = len, s.constraint_edge[size_t(f.idx())] = e.idx();
    }
  }

  s.feature_vertex.assign(mesh.n_vertices(), 0);
  s.vertex_sectors.assign(mesh.n_vertices(), {});
  for (auto v : mesh.vertices()) {
    for (auto h : mesh.voh_range(v))
      if (s.feature[size_t(mesh.edge_handle(h).idx())]) s.feature_vertex[size_t(v.idx())] = 1;
    if (!s.feature_vertex[size_t(v.idx())]) continue;
    // One sector starts at every outgoing feature halfedge with a face on its left; walk
    // counter-clockwise until the next feature edge.
    for (auto h : mesh.voh_range(v)) {
      if (!s.feature[size_t(mesh.edge_handle(h).idx())] || mesh.is_boundary(h)) continue;
      Sector sec;
      sec.vertex = v.idx();
      sec.first_face = mesh.face_handle(h).idx();
      sec.region = s.region[size_t(sec.first_face)];
      sec.angle = cornerAngleAtStart(mesh, h);
      OpenMesh::HalfedgeHandle cur = h;
      for (size_t guard = 0; guard <= mesh.valence(v); ++guard) {
        const auto next = ccwOutgoing(mesh, cur);
        if (s.feature[size_t(mesh.edge_handle(next).idx())]) break;
        sec.crossed.push_back(next);
        sec.angle += cornerAngleAtStart(mesh, next);
        cur = next;
      }
      sec.last_face = mesh.face_handle(cur).idx();
      s.vertex_sectors[size_t(v.idx())].push_back(int(s.sectors.size()));
      s.sectors.push_back(std::move(sec));
    }
  }
  return s;
}

}  // namespace isoquad::field
