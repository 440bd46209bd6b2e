// Red-green refinement of a SplitMesh round seed vertices.
#include "param/refine_round_vertices.h"

#include <algorithm>
#include <array>
#include <map>

namespace isoquad {

namespace {

using OpenMesh::FaceHandle;
using OpenMesh::VertexHandle;

// One level: the marked faces and the closure (two or more split edges) split 1-to-4, the
// faces with one split edge bisected. Returns false when nothing was marked.
bool refineOnce(SplitMesh& S, std::vector<char> red) {
  const TriMesh& M = S.mesh;
  auto splitEdge = [&](OpenMesh::EdgeHandle e) {
    for (int k = 0; k < 2; ++k) {
      const auto f = M.face_handle(M.halfedge_handle(e, k));
      if (f.is_valid() && red[size_t(f.idx())]) return true;
    }
    return false;
  };
  for (bool grew = true; grew;) {
    grew = false;
    for (auto f : M.faces()) {
      if (red[size_t(f.idx())]) continue;
      int n = 0;
      for (auto e : M.fe_range(f)) n += splitEdge(e);
      if (n >= 2) red[size_t(f.idx())] = 1, grew = true;
    }
  }
  if (std::find(red.begin(), red.end(), 1) == red.end()) return false;

  SplitMesh out;
  for (auto v : M.vertices()) out.mesh.add_vertex(M.point(v));
  out.centroid = S.centroid;
  std::vector<int> mid(M.n_edges(), -1);  // split edge -> its midpoint
  std::map<std::pair<int, int>, char> feature;  // new edge (sorted ends) -> feature
  for (auto e : M.edges()) {
    const auto h = M.halfedge_handle(e, 0);
    const int a = M.from_vertex_handle(h).idx(), b = M.to_vertex_handle(h).idx();
    const char fe = S.feature[size_t(e.idx())];
    if (!splitEdge(e)) {
      feature[{std::min(a, b), std::max(a, b)}] = fe;
      continue;
    }
    mid[size_t(e.idx())] = out.mesh.add_vertex((M.point(VertexHandle(a)) + M.point(VertexHandle(b))) / 2.0).idx();
    out.centroid.push_back(0);
    const int m = mid[size_t(e.idx())];
    feature[{std::min(a, m), std::max(a, m)}] = fe;
    feature[{std::min(b, m), std::max(b, m)}] = fe;
  }
  auto addFace = [&](int origin, std::array<int, 3> v, std::array<UV, 3> uv) {
    const auto nf = out.mesh.add_face(VertexHandle(v[0]), VertexHandle(v[1]), VertexHandle(v[2]));
    out.face_origin.push_back(origin);
    out.corner_uv.resize(out.mesh.n_halfedges(), UV{0, 0});
    for (auto h : out.mesh.fh_range(nf))
      for (int k = 0; k < 3; ++k)
        if (out.mesh.from_vertex_handle(h).idx() == v[size_t(k)]) out.corner_uv[size_t(h.idx())] = uv[size_t(k)];
  };
  auto half = [](UV a, UV b) { return UV{(a[0] + b[0]) / 2, (a[1] + b[1]) / 2}; };
  for (auto f : M.faces()) {
    std::array<int, 3> v{}, m{};
    std::array<UV, 3> uv{};
    int i = 0;
    for (auto h : M.fh_range(f)) {  // corner i, and the midpoint of the edge from corner i to i + 1
      v[size_t(i)] = M.from_vertex_handle(h).idx(), uv[size_t(i)] = S.corner_uv[size_t(h.idx())];
      m[size_t(i)] = mid[size_t(M.edge_handle(h).idx())];
      ++i;
    }
    const int origin = S.face_origin[size_t(f.idx())];
    if (red[size_t(f.idx())]) {
      const std::array<UV, 3> mu{half(uv[0], uv[1]), half(uv[1], uv[2]), half(uv[2], uv[0])};
      addFace(origin, {v[0], m[0], m[2]}, {uv[0], mu[0], mu[2]});
      addFace(origin, {m[0], v[1], m[1]}, {mu[0], uv[1], mu[1]});
      addFace(origin, {m[2], m[1], v[2]}, {mu[2], mu[1], uv[2]});
      addFace(origin, {m[0], m[1], m[2]}, {mu[0], mu[1], mu[2]});
      continue;
    }
    int k = -1;
    for (int j = 0; j < 3; ++j)
      if (m[size_t(j)] >= 0) k = j;
    if (k < 0) {
      addFace(origin, v, uv);
      continue;
    }
    // Bisect edge k (corner k to k + 1) towards the opposite corner k + 2.
    const size_t a = size_t(k), b = size_t((k + 1) % 3), c = size_t((k + 2) % 3);
    const UV mu = half(uv[a], uv[b]);
    addFace(origin, {v[a], m[a], v[c]}, {uv[a], mu, uv[c]});
    addFace(origin, {m[a], v[b], v[c]}, {mu, uv[b], uv[c]});
  }
  out.corner_uv.resize(out.mesh.n_halfedges(), UV{0, 0});
  out.feature.assign(out.mesh.n_edges(), 0);
  for (auto e : out.mesh.edges()) {
    const auto h = out.mesh.halfedge_handle(e, 0);
    const int a = out.mesh.from_vertex_handle(h).idx(), b = out.mesh.to_vertex_handle(h).idx();
    const auto it = feature.find({std::min(a, b), std::max(a, b)});
    out.feature[size_t(e.idx())] = it != feature.end() && it->second;
  }
  S = std::move(out);
  return true;
}

}  // namespace

RefineRoundReport refineRoundVertices(SplitMesh& S, const std::vector<int>& seeds, const RefineRoundOptions& o) {
  RefineRoundReport rep;
  rep.faces_before = rep.faces_after = S.mesh.n_faces();
  if (seeds.empty() || !(o.radius > 0) || !(o.max_edge > 0)) return rep;
  std::vector<Vec3> at;
  for (int s : seeds) at.push_back(S.mesh.point(VertexHandle(s)));
  for (int level = 0; level < o.max_levels; ++level) {
    const TriMesh& M = S.mesh;
    std::vector<char> near(M.n_vertices(), 0);
    for (auto v : M.vertices())
      for (const Vec3& p : at)
        if ((M.point(v) - p).norm() <= o.radius) near[size_t(v.idx())] = 1;
    std::vector<char> red(M.n_faces(), 0);
    for (auto f : M.faces()) {
      bool close = false;
      for (auto v : M.fv_range(f)) close |= near[size_t(v.idx())] != 0;
      if (!close) continue;
      double longest = 0;
      for (auto e : M.fe_range(f)) longest = std::max(longest, double(M.calc_edge_length(e)));
      red[size_t(f.idx())] = longest > o.max_edge;
    }
    if (!refineOnce(S, std::move(red))) break;
    ++rep.levels;
  }
  rep.faces_after = S.mesh.n_faces();
  return rep;
}

}  // namespace isoquad
