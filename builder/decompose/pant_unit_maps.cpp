// P_Tk and U_Tk of pant_unit_maps.h. The fill is appended by fill_hole, so every handle of the
// core keeps its index in the cylinder: a cylinder curve that avoids the fill is a core curve.
#include "decompose/pant_unit_maps.h"

#include <string>
#include <algorithm>
#include <unordered_map>
#include <unordered_set>

#include "surface/harmonic.h"
#include "surface/iso_curves.h"
#include "surface/trace.h"

namespace isoquad {

using R = Result<HubCylinderMap>;

bool onCore(const HubCylinderMap& m, const SurfacePoint& p) {
  if (p.is_vertex()) return size_t(p.index) < m.core_vertices;
  if (p.is_edge()) return size_t(p.index) < m.core_edges;
  return size_t(p.index) < m.core_faces;
}

Result<HubCylinderMap> hubCylinderMap(const TriMesh& core, const std::vector<int>& hub, const std::vector<int>& b1,
                                      const std::vector<int>& b2, int k) {
  const std::string K = std::to_string(k);
  if (hub.size() < 3 || b1.empty() || b2.empty()) return R::failure("paper-maps: a pant loop is empty");
  HubCylinderMap out;
  out.cylinder = core;
  out.core_faces = core.n_faces(), out.core_vertices = core.n_vertices(), out.core_edges = core.n_edges();
  OpenMesh::HalfedgeHandle hb;
  for (auto h : out.cylinder.voh_range(OpenMesh::VertexHandle(hub[0])))
    if (out.cylinder.is_boundary(h)) hb = h;
  if (!hb.is_valid()) return R::failure("paper-maps: the first vertex of the hole of P_T" + K + " is not on the boundary");
  auto fill = fill_hole(out.cylinder, hb);
  if (!fill) return R::failure("paper-maps: filling the hole of P_T" + K + ": " + fill.error);
  out.fill = fill.value;
  // Step 1 [D]: the gradient line of u through the filled hub; descending from the fill's
  // centre finds its seed on B1, map_annulus ascends from there to B2 and cuts along it.
  auto u = harmonic_function(out.cylinder, b1, b2);
  if (!u) return R::failure("paper-maps: harmonic u on P_T" + K + ": " + u.error);
  TraceOptions down;
  down.descend = true;
  auto tr = trace_gradient(out.cylinder, u.value, SurfacePoint::at_vertex(out.fill.centre), down);
  if (!tr || tr.value.stop != TraceStop::Boundary || interpolate(out.cylinder, u.value, tr.value.curve.points.back()) > 1e-6)
    return R::failure("paper-maps: the descent of u from the filled hole of P_T" + K + " did not reach its first loop" + (tr ? "" : ": " + tr.error));
  out.seed_b1 = tr.value.curve.points.back();
  auto map = map_annulus(out.cylinder, out.seed_b1);
  if (!map) return R::failure("paper-maps: U_T" + K + ": " + map.error);
  out.map = std::move(map.value);
  out.seed_b2 = out.map.seam.points.back();
  bool meets_fill = false;
  for (auto& p : out.map.seam.points) meets_fill = meets_fill || !onCore(out, p);
  if (!meets_fill) return R::failure("paper-maps: the seam of U_T" + K + " misses the filled hole");
  if (!out.map.map.flipped.empty())
    return R::failure("paper-maps: U_T" + K + " has " + std::to_string(out.map.map.flipped.size()) + " flipped faces");
  return R::success(std::move(out));
}

Result<BranchCylinderMap> branchCylinderMap(const TriMesh& pant, const std::vector<int>& bk, const std::vector<int>& bi,
                                            const std::vector<int>& bj, const std::vector<SurfacePoint>& C, int k) {
  using RB = Result<BranchCylinderMap>;
  if (bk.empty() || bi.empty() || bj.empty() || C.empty()) return RB::failure("paper-maps: a pant loop or C is empty");
  std::vector<int> rest = bi;
  rest.insert(rest.end(), bj.begin(), bj.end());
  // Step 1 [A], [B]: f_k (0 on B_k, 1 on the other two) and its minimum over C.
  auto f = harmonic_function(pant, bk, rest);
  if (!f) return RB::failure("paper-maps: harmonic f" + std::to_string(k) + ": " + f.error);
  BranchCylinderMap out;
  out.level = 2;
  for (auto& c : C) out.level = std::min(out.level, interpolate(pant, f.value, c));
  // C on B_k or on the other loops (a sharp hub) leaves no branch to remove.
  if (!(out.level > 1e-9 && out.level < 1 - 1e-9))
    return RB::failure("paper-maps: f" + std::to_string(k) + "'s minimum over C is " + std::to_string(out.level) + ": C must lie inside the pant");
  auto iso = iso_curves(pant, f.value, out.level);
  if (!iso) return RB::failure("paper-maps: W_T" + std::to_string(k) + " (iso-curve of f" + std::to_string(k) + "): " + iso.error);
  int closed = 0;
  for (auto& c : iso.value)
    if (c.closed) out.w_t = c, ++closed;
  if (closed != 1)
    return RB::failure("paper-maps: W_T" + std::to_string(k) + " (f" + std::to_string(k) + " = " + std::to_string(out.level) + ") has " + std::to_string(closed) +
                       " closed pieces, expected 1");
  // Step 1 [C]: the piece bounded by W_Tk, B_i, B_j.
  auto cut = cut_along(pant, {out.w_t});
  if (!cut) return RB::failure("paper-maps: cutting along W_T" + std::to_string(k) + ": " + cut.error);
  out.pieces = std::move(cut.value);
  const std::unordered_set<int> in_i(bi.begin(), bi.end()), in_j(bj.begin(), bj.end());
  for (size_t pi = 0; pi < out.pieces.patches.size(); ++pi) {
    const Patch& P = out.pieces.patches[pi];
    auto loops = boundary_loops(P.mesh);
    if (loops.size() != 3) continue;
    const std::vector<int>*w = nullptr, *li = nullptr, *lj = nullptr;
    for (auto& l : loops) {
      const SurfacePoint o = out.pieces.refined.vertex_origin[size_t(P.vertex_refined[size_t(l[0])])];
      if (P.cut_side[size_t(l[0])] != 0) w = &l;
      else if (o.is_vertex() && in_i.count(o.index)) li = &l;
      else if (o.is_vertex() && in_j.count(o.index)) lj = &l;
    }
    if (!w || !li || !lj) return RB::failure("paper-maps: the piece beyond W_T" + std::to_string(k) + " is not bounded by it and the two other loops");
    // Step 1 [C]-[E] on that piece: the same fill, u, seeds and square map as for k = 3.
    auto m = hubCylinderMap(P.mesh, *w, *li, *lj, k);
    if (!m) return RB::failure(m.error);
    out.piece = int(pi), out.map = std::move(m.value);
    return RB::success(std::move(out));
  }
  return RB::failure("paper-maps: cutting along W_T" + std::to_string(k) + " left no piece bounded by three loops");
}

Result<Eigen::Vector2d> unitSquareImage(const HubCylinderMap& m, const SurfacePoint& p0) {
  using RV = Result<Eigen::Vector2d>;
  const SurfacePoint p = canonical(m.cylinder, p0);
  const Patch& P = m.map.cut.patches[0];
  // The patch copy of a cylinder vertex; -1 if it has none, -2 if the seam doubled it.
  auto copyOf = [&](int v) {
    int found = -1;
    for (size_t i = 0; i < P.vertex_refined.size(); ++i) {
      const SurfacePoint& o = m.map.cut.refined.vertex_origin[size_t(P.vertex_refined[i])];
      if (o.is_vertex() && o.index == v) found = found == -1 ? int(i) : -2;
    }
    return found;
  };
  if (p.is_vertex()) {
    const int a = copyOf(p.index);
    if (a < 0) return RV::failure("vertex " + std::to_string(p.index) + (a == -2 ? " lies on the seam of U_T3" : " is not in U_T3"));
    return RV::success(m.map.map.uv[size_t(a)]);
  }
  if (!p.is_edge()) return RV::failure("a point inside a face has no corner image in U_T3 (expected a loop point)");
  auto h = m.cylinder.halfedge_handle(OpenMesh::EdgeHandle(p.index), 0);
  const int a = copyOf(m.cylinder.from_vertex_handle(h).idx()), b = copyOf(m.cylinder.to_vertex_handle(h).idx());
  bool joined = false;
  if (a >= 0 && b >= 0)
    for (auto vv : P.mesh.vv_range(OpenMesh::VertexHandle(a))) joined = joined || vv.idx() == b;
  if (!joined) return RV::failure("edge " + std::to_string(p.index) + " is crossed by the seam of U_T3");
  return RV::success((1 - p.t) * m.map.map.uv[size_t(a)] + p.t * m.map.map.uv[size_t(b)]);
}

}  // namespace isoquad

namespace isoquad {

Result<Eigen::Vector2d> branchSquareImage(const TriMesh& pant, const BranchCylinderMap& m, const SurfacePoint& c0) {
  using RV = Result<Eigen::Vector2d>;
  const SurfacePoint c = canonical(pant, c0);
  if (!is_valid(pant, c)) return RV::failure("the feature point is not a point of the pant");
  // C may lie inside pant faces (the smooth hub square's corners), so the image is found by
  // position: a face of U_Tk whose face in the pant (through both cuts) holds c and whose
  // triangle contains it; two such faces with different uv mean c lies on the seam.
  std::vector<int> holders;
  if (c.is_face()) holders.push_back(c.index);
  else if (c.is_edge()) {
    const auto e = OpenMesh::EdgeHandle(c.index);
    for (int s = 0; s < 2; ++s)
      if (auto f = pant.face_handle(pant.halfedge_handle(e, s)); f.is_valid()) holders.push_back(f.idx());
  } else
    for (auto f : pant.vf_range(OpenMesh::VertexHandle(c.index))) holders.push_back(f.idx());
  const Vec3 x = position(pant, c);
  const Patch& piece = m.pieces.patches[size_t(m.piece)];
  const HubCylinderMap& cm = m.map;
  const Patch& U = cm.map.cut.patches[0];
  bool found = false;
  Eigen::Vector2d uv;
  for (auto f : U.mesh.faces()) {
    const int cyl = cm.map.cut.refined.face_origin[size_t(U.face_refined[size_t(f.idx())])];
    if (size_t(cyl) >= cm.core_faces) continue;  // a fill triangle
    const int orig = m.pieces.refined.face_origin[size_t(piece.face_refined[size_t(cyl)])];
    if (std::find(holders.begin(), holders.end(), orig) == holders.end()) continue;
    std::array<OpenMesh::VertexHandle, 3> v;
    int n = 0;
    for (auto fv : U.mesh.fv_range(f)) v[size_t(n++)] = fv;
    const Vec3 a = U.mesh.point(v[0]), b = U.mesh.point(v[1]), d = U.mesh.point(v[2]);
    const Vec3 nrm = (b - a).cross(d - a);
    const double area2 = nrm.sqrnorm();
    if (!(area2 > 0)) continue;
    const double wb = (x - a).cross(d - a).dot(nrm) / area2, wd = (b - a).cross(x - a).dot(nrm) / area2;
    const double wa = 1 - wb - wd, tol = 1e-9;
    if (wa < -tol || wb < -tol || wd < -tol) continue;
    const Eigen::Vector2d q = wa * cm.map.map.uv[size_t(v[0].idx())] + wb * cm.map.map.uv[size_t(v[1].idx())] +
                              wd * cm.map.map.uv[size_t(v[2].idx())];
    if (found && (q - uv).norm() > 1e-9) return RV::failure("the feature point lies on the seam of U_Tk");
    found = true, uv = q;
  }
  if (!found) return RV::failure("the feature point is not in P_Tk (beyond W_Tk)");
  return RV::success(uv);
}

}  // namespace isoquad
