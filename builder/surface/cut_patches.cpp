// cut_along / to_original: duplicating vertices along inserted curves and splitting into patches.
#include <numeric>
#include <string>

#include "surface/cut.h"

namespace isoquad {

using OpenMesh::EdgeHandle;
using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;

namespace {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(int a, int b) { parent[find(a)] = find(b); }
};

// Corner slot (3 * face + k) of vertex v in face f, k in face_corners order.
int corner(const TriMesh& m, FaceHandle f, VertexHandle v) {
  auto c = face_corners(m, f);
  for (int k = 0; k < 3; ++k)
    if (c[k] == v) return 3 * f.idx() + k;
  return -1;
}

}  // namespace

Result<CutMesh> cut_along(const TriMesh& mesh, const std::vector<SurfaceCurve>& curves) {
  using R = Result<CutMesh>;
  auto refined = insert_curves(mesh, curves);
  if (!refined) return R::failure(refined.error);
  CutMesh out;
  out.refined = std::move(refined.value);
  const TriMesh& M = out.refined.mesh;
  const auto& on_curve = out.refined.on_curve;
  const int nf = int(M.n_faces());

  // Connected patches: faces joined across edges that are not on a curve.
  out.face_patch.assign(nf, -1);
  int npatch = 0;
  for (int f0 = 0; f0 < nf; ++f0) {
    if (out.face_patch[f0] >= 0) continue;
    std::vector<int> stack{f0};
    out.face_patch[f0] = npatch;
    while (!stack.empty()) {
      FaceHandle f(stack.back());
      stack.pop_back();
      for (HalfedgeHandle h : M.fh_range(f)) {
        if (on_curve[M.edge_handle(h).idx()]) continue;
        FaceHandle g = M.opposite_face_handle(h);
        if (g.is_valid() && out.face_patch[g.idx()] < 0) {
          out.face_patch[g.idx()] = npatch;
          stack.push_back(g.idx());
        }
      }
    }
    ++npatch;
  }

  // Corners of one vertex joined across uncut edges become one patch vertex; each fan sector
  // between two cut edges gets its own copy.
  UnionFind uf(3 * size_t(nf));
  for (EdgeHandle e : M.edges()) {
    if (on_curve[e.idx()] || M.is_boundary(e)) continue;
    HalfedgeHandle h = M.halfedge_handle(e, 0);
    FaceHandle f = M.face_handle(h), g = M.opposite_face_handle(h);
    for (VertexHandle v : {M.from_vertex_handle(h), M.to_vertex_handle(h)}) uf.unite(corner(M, f, v), corner(M, g, v));
  }
  // Which side of each curve a corner sits on (bit 1: left of the curve direction, bit 2: right).
  std::vector<int> corner_side(3 * size_t(nf), 0);
  for (size_t ci = 0; ci < out.refined.curve_vertices.size(); ++ci) {
    const auto& ids = out.refined.curve_vertices[ci];
    size_t segs = curves[ci].closed ? ids.size() : (ids.empty() ? 0 : ids.size() - 1);
    for (size_t j = 0; j < segs; ++j) {
      VertexHandle a(ids[j]), b(ids[(j + 1) % ids.size()]);
      HalfedgeHandle h = M.find_halfedge(a, b);
      if (!h.is_valid()) continue;  // segment split by another curve's point: sides come from its neighbours
      for (int side = 0; side < 2; ++side, h = M.opposite_halfedge_handle(h)) {
        FaceHandle f = M.face_handle(h);
        if (!f.is_valid()) continue;
        for (VertexHandle v : {a, b}) corner_side[corner(M, f, v)] |= (side == 0 ? 1 : 2);
      }
    }
  }

  out.patches.resize(npatch);
  std::vector<int> class_vertex(3 * size_t(nf), -1);
  std::vector<int> class_side(3 * size_t(nf), 0);
  for (int c = 0; c < 3 * nf; ++c) class_side[uf.find(c)] |= corner_side[c];
  for (int f = 0; f < nf; ++f) {
    Patch& P = out.patches[out.face_patch[f]];
    auto cs = face_corners(M, FaceHandle(f));
    VertexHandle pv[3];
    for (int k = 0; k < 3; ++k) {
      int root = uf.find(3 * f + k);
      if (class_vertex[root] < 0) {
        class_vertex[root] = int(P.mesh.n_vertices());
        P.mesh.add_vertex(M.point(cs[k]));
        P.vertex_refined.push_back(cs[k].idx());
        int s = class_side[root];
        P.cut_side.push_back(s == 1 ? 1 : s == 2 ? -1 : s == 3 ? 2 : 0);
      }
      pv[k] = VertexHandle(class_vertex[root]);
    }
    if (!P.mesh.add_face(pv[0], pv[1], pv[2]).is_valid())
      return R::failure("cutting produced a non-manifold patch at refined face " + std::to_string(f));
    P.face_refined.push_back(f);
  }
  return R::success(std::move(out));
}

SurfacePoint to_original(const TriMesh& original, const CutMesh& cut, int patch, const SurfacePoint& p) {
  if (patch < 0 || patch >= int(cut.patches.size()) || !is_valid(cut.patches[patch].mesh, p)) return SurfacePoint{};
  const Patch& P = cut.patches[patch];
  auto faces = incident_faces(P.mesh, p);
  if (faces.empty()) return SurfacePoint{};
  FaceHandle f = faces.front();
  std::array<double, 3> b;
  barycentric_in_face(P.mesh, p, f, b);
  FaceHandle of(cut.refined.face_origin[P.face_refined[f.idx()]]);
  auto corners = face_corners(P.mesh, f);
  std::array<double, 3> sum{0, 0, 0};
  for (int k = 0; k < 3; ++k) {
    std::array<double, 3> ob;
    barycentric_in_face(original, cut.refined.vertex_origin[P.vertex_refined[corners[k].idx()]], of, ob);
    for (int i = 0; i < 3; ++i) sum[i] += b[k] * ob[i];
  }
  return from_barycentric(original, of, sum);
}

SurfaceCurve to_original(const TriMesh& original, const CutMesh& cut, int patch, const SurfaceCurve& c) {
  SurfaceCurve out;
  out.closed = c.closed;
  for (const SurfacePoint& p : c.points) out.points.push_back(to_original(original, cut, patch, p));
  return out;
}

}  // namespace isoquad
