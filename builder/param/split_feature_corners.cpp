// Splitting the one-triangle corners of a feature network at their centroids.
#include "param/split_feature_corners.h"

#include <array>

namespace isoquad {

using OpenMesh::VertexHandle;

SplitMesh splitFeatureCorners(const TriMesh& R, const std::vector<char>& on_curve, const std::vector<UV>& refined_uv) {
  SplitMesh S;
  for (auto v : R.vertices()) S.mesh.add_vertex(R.point(v));
  std::vector<std::pair<int, UV>> corners;  // per new face's halfedge, in face order
  for (auto f : R.faces()) {
    std::array<int, 3> v{}, h{};
    int i = 0, features = 0;
    for (auto rh : R.fh_range(f)) {
      h[size_t(i)] = rh.idx(), v[size_t(i)] = R.from_vertex_handle(rh).idx(), ++i;
      features += on_curve[size_t(R.edge_handle(rh).idx())] != 0 || R.is_boundary(R.edge_handle(rh));
    }
    auto addFace = [&](std::array<int, 3> vs, std::array<UV, 3> uv) {
      auto nf = S.mesh.add_face(VertexHandle(vs[0]), VertexHandle(vs[1]), VertexHandle(vs[2]));
      S.face_origin.push_back(f.idx());
      S.corner_uv.resize(S.mesh.n_halfedges(), UV{0, 0});
      for (auto nh : S.mesh.fh_range(nf))
        for (int k = 0; k < 3; ++k)
          if (S.mesh.from_vertex_handle(nh).idx() == vs[size_t(k)]) S.corner_uv[size_t(nh.idx())] = uv[size_t(k)];
    };
    const std::array<UV, 3> uv{refined_uv[size_t(h[0])], refined_uv[size_t(h[1])], refined_uv[size_t(h[2])]};
    if (features < 2) {
      addFace(v, uv);
      continue;
    }
    const Vec3 c = (R.point(VertexHandle(v[0])) + R.point(VertexHandle(v[1])) + R.point(VertexHandle(v[2]))) / 3.0;
    const int cv = S.mesh.add_vertex(c).idx();
    const UV cu{(uv[0][0] + uv[1][0] + uv[2][0]) / 3, (uv[0][1] + uv[1][1] + uv[2][1]) / 3};
    for (int k = 0; k < 3; ++k) addFace({v[size_t(k)], v[size_t((k + 1) % 3)], cv}, {uv[size_t(k)], uv[size_t((k + 1) % 3)], cu});
  }
  S.corner_uv.resize(S.mesh.n_halfedges(), UV{0, 0});
  S.centroid.assign(S.mesh.n_vertices(), 0);
  for (size_t v = R.n_vertices(); v < S.mesh.n_vertices(); ++v) S.centroid[v] = 1;
  S.feature.assign(S.mesh.n_edges(), 0);
  const int nv = int(R.n_vertices());
  for (auto e : S.mesh.edges()) {
    const auto h = S.mesh.halfedge_handle(e, 0);
    const int a = S.mesh.from_vertex_handle(h).idx(), b = S.mesh.to_vertex_handle(h).idx();
    if (a >= nv || b >= nv) continue;
    const auto rh = R.find_halfedge(VertexHandle(a), VertexHandle(b));
    S.feature[size_t(e.idx())] = rh.is_valid() && on_curve[size_t(R.edge_handle(rh).idx())];
  }
  return S;
}

}  // namespace isoquad
