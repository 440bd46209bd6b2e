// P_Tk and U_Tk of pant_unit_maps.h. The fill is appended by fill_hole, so every handle of the
// core keeps its index in the cylinder: a cylinder curve that avoids the fill is a core curve.
#include "decompose/cuboid/pant_unit_maps.h"

#include <string>
#include <cmath>
#include <algorithm>
#include <unordered_map>
#include <unordered_set>

#include "surface/harmonic.h"
#include "surface/iso_curves.h"
#include "surface/trace.h"
#include "surface/point_location.h"

namespace isoquad {

using R = Result<HubCylinderMap>;

bool onCore(const HubCylinderMap& m, const SurfacePoint& p) {
  if (p.is_vertex()) return size_t(p.index) < m.core_vertices;
  if (p.is_edge()) return size_t(p.index) < m.core_edges;
  return size_t(p.index) < m.core_faces;
}

Result<HubFlange> hubFlange(const TriMesh& pant, const std::vector<int>& hub, double scale) {
  using RF = Result<HubFlange>;
  if (hub.size() < 3 || !(scale > 0 && scale < 1)) return RF::failure("paper-maps: the hub flange needs a loop and a scale in (0, 1)");
  HubFlange out;
  out.mesh = pant;
  out.pant_vertices = pant.n_vertices(), out.pant_edges = pant.n_edges(), out.pant_faces = pant.n_faces();
  Vec3 centroid(0, 0, 0);
  double total = 0;
  for (size_t i = 0; i < hub.size(); ++i) {  // length-weighted, like fill_hole's centre
    const Vec3 a = pant.point(OpenMesh::VertexHandle(hub[i])), b = pant.point(OpenMesh::VertexHandle(hub[(i + 1) % hub.size()]));
    centroid += 0.5 * (b - a).norm() * (a + b), total += (b - a).norm();
  }
  if (!(total > 0)) return RF::failure("paper-maps: the hub loop has zero length");
  centroid /= total;
  for (int v : hub) {
    const Vec3 x = pant.point(OpenMesh::VertexHandle(v));
    out.rim.push_back(out.mesh.add_vertex(centroid + scale * (x - centroid)).idx());
  }
  for (size_t i = 0; i < hub.size(); ++i) {
    const size_t j = (i + 1) % hub.size();
    OpenMesh::VertexHandle a(hub[i]), b(hub[j]), a2(out.rim[i]), b2(out.rim[j]);
    // Each flange face takes the hub's boundary halfedge a -> b, so it continues the pant's orientation.
    auto h = out.mesh.find_halfedge(a, b);
    if (!h.is_valid() || !out.mesh.is_boundary(h)) std::swap(a, b), std::swap(a2, b2), h = out.mesh.find_halfedge(a, b);
    if (!h.is_valid() || !out.mesh.is_boundary(h)) return RF::failure("paper-maps: the hub loop is not a boundary loop of the pant");
    if (!out.mesh.add_face(a, b, b2).is_valid() || !out.mesh.add_face(a, b2, a2).is_valid())
      return RF::failure("paper-maps: the hub flange could not be glued (non-manifold hub vertex)");
  }
  return RF::success(std::move(out));
}

Result<HubFlange> hubArm(const TriMesh& pant, const std::vector<int>& hub, const TriMesh& arm, const std::vector<int>& arm_hub) {
  using RF = Result<HubFlange>;
  auto loops = boundary_loops(arm);
  if (loops.size() != 2) return RF::failure("paper-maps: the branch across the hub has " + std::to_string(loops.size()) + " loops, not 2");
  HubFlange out;
  out.mesh = pant;
  out.pant_vertices = pant.n_vertices(), out.pant_edges = pant.n_edges(), out.pant_faces = pant.n_faces();
  const double tol = 1e-9 * (boundingBoxDiagonal(pant) + boundingBoxDiagonal(arm));
  std::vector<int> to(arm.n_vertices(), -1);
  for (int a : arm_hub) {  // the two sides of one loop of the input: the same points
    const Vec3 x = arm.point(OpenMesh::VertexHandle(a));
    for (int v : hub)
      if ((pant.point(OpenMesh::VertexHandle(v)) - x).norm() <= tol) to[size_t(a)] = v;
    if (to[size_t(a)] < 0) return RF::failure("paper-maps: the branch's loop along the hub does not lie on the hub loop");
  }
  for (auto v : arm.vertices())
    if (to[size_t(v.idx())] < 0) to[size_t(v.idx())] = out.mesh.add_vertex(arm.point(v)).idx();
  for (auto f : arm.faces()) {
    std::vector<OpenMesh::VertexHandle> c;
    for (auto v : arm.fv_range(f)) c.push_back(OpenMesh::VertexHandle(to[size_t(v.idx())]));
    if (!out.mesh.add_face(c).is_valid()) return RF::failure("paper-maps: the branch across the hub could not be glued to the pant");
  }
  const std::vector<int>& far = loops[0].front() == arm_hub.front() || std::count(arm_hub.begin(), arm_hub.end(), loops[0].front()) ? loops[1] : loops[0];
  for (int v : far) out.rim.push_back(to[size_t(v)]);
  return RF::success(std::move(out));
}

bool onPant(const HubFlange& f, const SurfacePoint& p) {
  if (p.is_vertex()) return size_t(p.index) < f.pant_vertices;
  if (p.is_edge()) return size_t(p.index) < f.pant_edges;
  return size_t(p.index) < f.pant_faces;
}

Result<HubCylinderMap> hubCylinderMap(const TriMesh& core, const std::vector<int>& hub, const std::vector<int>& b1,
                                      const std::vector<int>& b2, const std::string& K) {
  if (hub.size() < 3 || b1.empty() || b2.empty()) return R::failure("paper-maps: a pant loop is empty");
  HubCylinderMap out;
  out.cylinder = core;
  out.core_faces = core.n_faces(), out.core_vertices = core.n_vertices(), out.core_edges = core.n_edges();
  OpenMesh::HalfedgeHandle hb;
  for (auto h : out.cylinder.voh_range(OpenMesh::VertexHandle(hub[0])))
    if (out.cylinder.is_boundary(h)) hb = h;
  if (!hb.is_valid()) return R::failure("paper-maps: the first vertex of the hole of P_" + K + " is not on the boundary");
  auto fill = fill_hole(out.cylinder, hb);
  if (!fill) return R::failure("paper-maps: filling the hole of P_" + K + ": " + fill.error);
  out.fill = fill.value;
  // Step 1 [D]: the gradient line of u through the filled hub; descending from the fill's
  // centre finds its seed on B1, map_annulus ascends from there to B2 and cuts along it.
  auto u = harmonic_function(out.cylinder, b1, b2);
  if (!u) return R::failure("paper-maps: harmonic u on P_" + K + ": " + u.error);
  TraceOptions down;
  down.descend = true;
  auto tr = trace_gradient(out.cylinder, u.value, SurfacePoint::at_vertex(out.fill.centre), down);
  if (!tr || tr.value.stop != TraceStop::Boundary || interpolate(out.cylinder, u.value, tr.value.curve.points.back()) > 1e-6)
    return R::failure("paper-maps: the descent of u from the filled hole of P_" + K + " did not reach its first loop" + (tr ? "" : ": " + tr.error));
  out.seed_b1 = tr.value.curve.points.back();
  auto map = map_annulus(out.cylinder, out.seed_b1);
  if (!map) return R::failure("paper-maps: U_" + K + ": " + map.error);
  out.map = std::move(map.value);
  out.seed_b2 = out.map.seam.points.back();
  bool meets_fill = false;
  for (auto& p : out.map.seam.points) meets_fill = meets_fill || !onCore(out, p);
  if (!meets_fill) return R::failure("paper-maps: the seam of U_" + K + " misses the filled hole");
  // Only the core's faces count: a fan over a non-convex hole can hold flat triangles the map
  // folds, and a curve that would enter the fill is refused by its users anyway.
  const Patch& P = out.map.cut.patches[0];
  size_t folded = 0;
  for (int f : out.map.map.flipped)
    folded += size_t(out.map.cut.refined.face_origin[size_t(P.face_refined[size_t(f)])]) < out.core_faces;
  if (folded > 0) return R::failure("paper-maps: U_" + K + " has " + std::to_string(folded) + " flipped faces");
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
  // Step 1 [C]-[E] on the piece bounded by W_Tk, B_i, B_j.
  auto cyl = cylinderBeyond(pant, out.w_t, bi, bj, "T" + std::to_string(k));
  if (!cyl) return cyl;
  cyl.value.level = out.level;
  return cyl;
}

namespace {

// U_name without the fill: the core cut along seam_in (B_i -> rim) and seam_out (rim -> B_j), mapped onto the square.
Result<OpenSquareMap> openSquareMap(const TriMesh& core, SurfaceCurve seam_in, SurfaceCurve seam_out, const std::string& name);

// The core pieces of the filled cylinder's seam.
Result<OpenSquareMap> openSquareMap(const TriMesh& core, const HubCylinderMap& m, const std::string& name) {
  using RO = Result<OpenSquareMap>;
  OpenSquareMap out;
  const auto& s = m.map.seam.points;
  size_t first_in = s.size(), last_in = 0;
  for (size_t i = 0; i < s.size(); ++i)
    if (!onCore(m, s[i])) first_in = std::min(first_in, i), last_in = i;
  if (first_in == 0 || first_in >= s.size() || last_in + 1 >= s.size())
    return RO::failure("paper-maps: the seam of U_" + name + " does not run rim - fill - rim");
  for (size_t i = first_in; i < last_in; ++i)
    if (onCore(m, s[i])) return RO::failure("paper-maps: the seam of U_" + name + " leaves the filled hole and enters it again");
  out.seam_in.points.assign(s.begin(), s.begin() + long(first_in));
  out.seam_out.points.assign(s.begin() + long(last_in) + 1, s.end());
  return openSquareMap(core, std::move(out.seam_in), std::move(out.seam_out), name);
}

Result<OpenSquareMap> openSquareMap(const TriMesh& core, SurfaceCurve seam_in, SurfaceCurve seam_out, const std::string& name) {
  using RO = Result<OpenSquareMap>;
  OpenSquareMap out;
  out.seam_in = std::move(seam_in), out.seam_out = std::move(seam_out);
  if (out.seam_in.points.size() < 2 || out.seam_out.points.size() < 2)
    return RO::failure("paper-maps: a piece of the seam of U_" + name + " outside the fill is a single point");
  auto cut = cut_along(core, {out.seam_in, out.seam_out});
  if (!cut) return RO::failure("paper-maps: opening P_" + name + " along its seam: " + cut.error);
  out.cut = std::move(cut.value);
  if (out.cut.patches.size() != 1) return RO::failure("paper-maps: opening P_" + name + " along its seam did not give one piece");
  const Patch& P = out.cut.patches[0];
  auto disk = check_disk(P.mesh);
  if (!disk) return RO::failure("paper-maps: P_" + name + " opened along its seam: " + disk.error);
  const int s_id = out.cut.refined.curve_vertices[0].front(), e_id = out.cut.refined.curve_vertices[1].back();
  int sl = -1, sr = -1, el = -1, er = -1;
  for (size_t v = 0; v < P.vertex_refined.size(); ++v) {
    const int r = P.vertex_refined[v], side = P.cut_side[v];
    if (r == s_id) (side == 1 ? sl : sr) = int(v);
    if (r == e_id) (side == 1 ? el : er) = int(v);
  }
  if (sl < 0 || sr < 0 || el < 0 || er < 0) return RO::failure("paper-maps: opened P_" + name + " lacks the seam's corner copies");
  std::array<int, 4> corners{sl, el, er, sr};
  if (corner_order(P.mesh, corners) <= 0) corners = {sr, er, el, sl};
  auto map = map_to_square(P.mesh, corners);
  if (!map) return RO::failure("paper-maps: U_" + name + ": " + map.error);
  out.map = std::move(map.value);
  // Ears of the flattened rim (all three corners on one side of the square) have zero area;
  // they fold nothing and no segment between two points of the square enters them.
  std::vector<int> folded;
  for (int f : out.map.flipped) {
    std::array<Eigen::Vector2d, 3> q;
    int n = 0, nb = 0;
    for (auto v : P.mesh.fv_range(OpenMesh::FaceHandle(f))) q[size_t(n++)] = out.map.uv[size_t(v.idx())], nb += P.mesh.is_boundary(v);
    const double area = (q[1] - q[0]).x() * (q[2] - q[0]).y() - (q[1] - q[0]).y() * (q[2] - q[0]).x();
    if (!(nb == 3 && std::abs(area) < 1e-14)) folded.push_back(f);
  }
  out.map.flipped = std::move(folded);
  if (!out.map.flipped.empty())
    return RO::failure("paper-maps: U_" + name + " has " + std::to_string(out.map.flipped.size()) + " flipped faces");
  return RO::success(std::move(out));
}

}  // namespace

Result<BranchCylinderMap> cylinderBeyond(const TriMesh& pant, const SurfaceCurve& w, const std::vector<int>& bi,
                                        const std::vector<int>& bj, const std::string& name, bool open_map) {
  using RB = Result<BranchCylinderMap>;
  BranchCylinderMap out;
  out.w_t = w;
  auto cut = cut_along(pant, {w});
  if (!cut) return RB::failure("paper-maps: cutting the pant along the boundary of P_" + name + ": " + cut.error);
  out.pieces = std::move(cut.value);
  const std::unordered_set<int> in_i(bi.begin(), bi.end()), in_j(bj.begin(), bj.end());
  for (size_t pi = 0; pi < out.pieces.patches.size(); ++pi) {
    const Patch& P = out.pieces.patches[pi];
    auto loops = boundary_loops(P.mesh);
    if (loops.size() != 3) continue;
    const std::vector<int>*wl = nullptr, *li = nullptr, *lj = nullptr;
    for (auto& l : loops) {
      const SurfacePoint o = out.pieces.refined.vertex_origin[size_t(P.vertex_refined[size_t(l[0])])];
      if (P.cut_side[size_t(l[0])] != 0) wl = &l;
      else if (o.is_vertex() && in_i.count(o.index)) li = &l;
      else if (o.is_vertex() && in_j.count(o.index)) lj = &l;
    }
    if (!wl || !li || !lj) return RB::failure("paper-maps: the piece P_" + name + " is not bounded by its cut and the two other loops");
    // the same fill, u, seeds and square map as for the hub branch
    auto m = hubCylinderMap(P.mesh, *wl, *li, *lj, name);
    if (!m) return RB::failure(m.error);
    out.piece = int(pi);
    if (open_map) {
      auto open = openSquareMap(P.mesh, m.value, name);
      if (!open) return RB::failure(open.error);
      out.open = std::move(open.value);
    }
    out.map = std::move(m.value);
    return RB::success(std::move(out));
  }
  return RB::failure("paper-maps: cutting along the boundary of P_" + name + " left no piece bounded by three loops");
}

void pinEnd(const TriMesh& pant, SurfaceCurve& c, const SurfacePoint& p, bool front) {
  // A point on the square's side can be the apex of a zero-area ear of the flattened rim: a
  // segment from it is located in the triangle beyond the ear, at the ear's far edge. The
  // point itself then precedes that end (both lie on the ear's face of the pant).
  SurfacePoint& end = front ? c.points.front() : c.points.back();
  const Vec3 x = position(pant, p);
  // The same point up to the round-off of locating it: 1e-9 of the pant's size.
  if ((position(pant, end) - x).norm() <= 1e-9 * boundingBoxDiagonal(pant)) end = p;
  else if (front) c.points.insert(c.points.begin(), p);
  else c.points.push_back(p);
}

Result<SurfaceCurve> openSegments(const TriMesh& pant, const BranchCylinderMap& m, const UvLocator& locator,
                                  const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>& parts,
                                  const std::vector<SurfacePoint>& joints) {
  using RC = Result<SurfaceCurve>;
  if (joints.size() + 1 != parts.size()) return RC::failure("openSegments: one joint between each two parts expected");
  const TriMesh& core = m.pieces.patches[size_t(m.piece)].mesh;
  SurfaceCurve out;
  for (size_t i = 0; i < parts.size(); ++i) {
    auto seg = locator.inverse_segment(parts[i].first, parts[i].second);
    if (!seg) return RC::failure(seg.error);
    SurfaceCurve c = to_original(pant, m.pieces, m.piece, to_original(core, m.open.cut, 0, seg.value));
    if (i > 0) pinEnd(pant, c, joints[i - 1], true);
    if (i + 1 < parts.size()) pinEnd(pant, c, joints[i], false);
    out.points.insert(out.points.end(), c.points.begin() + (i > 0 ? 1 : 0), c.points.end());
  }
  return RC::success(std::move(out));
}

}  // namespace isoquad

namespace isoquad {

namespace {

// The distinct images of pant point c in the map `uv` of patch U, by position: the faces of U
// whose pant face (`toPant`, -1 for a fill triangle) holds c and whose triangle contains it.
template <class ToPant>
Result<std::vector<Eigen::Vector2d>> imagesByPosition(const TriMesh& pant, const Patch& U, const std::vector<Eigen::Vector2d>& uvs,
                                                      const SurfacePoint& c0, ToPant toPant) {
  using RV = Result<std::vector<Eigen::Vector2d>>;
  const SurfacePoint c = canonical(pant, c0);
  if (!is_valid(pant, c)) return RV::failure("the point is not a point of the pant");
  std::vector<int> holders;
  for (auto f : incident_faces(pant, c)) holders.push_back(f.idx());
  const Vec3 x = position(pant, c);
  std::vector<Eigen::Vector2d> out;
  for (auto f : U.mesh.faces()) {
    const int orig = toPant(f.idx());
    if (orig < 0 || std::find(holders.begin(), holders.end(), orig) == holders.end()) continue;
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
    const Eigen::Vector2d q = wa * uvs[size_t(v[0].idx())] + wb * uvs[size_t(v[1].idx())] + wd * uvs[size_t(v[2].idx())];
    bool known = false;
    for (auto& o : out) known = known || (o - q).norm() < 1e-9;
    if (!known) out.push_back(q);
  }
  if (out.empty()) return RV::failure("the point is not in the piece (beyond its cut)");
  return RV::success(std::move(out));
}

}  // namespace

Result<std::vector<Eigen::Vector2d>> branchSquareImages(const TriMesh& pant, const BranchCylinderMap& m, const SurfacePoint& c) {
  // C may lie inside pant faces (the smooth hub square's corners), so the image is found by
  // position through both cuts; two images mean c lies on the seam.
  const Patch& piece = m.pieces.patches[size_t(m.piece)];
  const HubCylinderMap& cm = m.map;
  const Patch& U = cm.map.cut.patches[0];
  return imagesByPosition(pant, U, cm.map.map.uv, c, [&](int f) {
    const int cyl = cm.map.cut.refined.face_origin[size_t(U.face_refined[size_t(f)])];
    if (size_t(cyl) >= cm.core_faces) return -1;  // a fill triangle
    return m.pieces.refined.face_origin[size_t(piece.face_refined[size_t(cyl)])];
  });
}

Result<Eigen::Vector2d> branchSquareImage(const TriMesh& pant, const BranchCylinderMap& m, const SurfacePoint& c) {
  using RV = Result<Eigen::Vector2d>;
  auto im = branchSquareImages(pant, m, c);
  if (!im) return RV::failure(im.error);
  if (im.value.size() > 1) return RV::failure("the feature point lies on the seam of U_Tk");
  return RV::success(im.value[0]);
}

Result<std::vector<Eigen::Vector2d>> cylinderSquareImages(const HubCylinderMap& m, const SurfacePoint& c) {
  const Patch& U = m.map.cut.patches[0];
  return imagesByPosition(m.cylinder, U, m.map.map.uv, c, [&](int f) {
    const int cyl = m.map.cut.refined.face_origin[size_t(U.face_refined[size_t(f)])];
    return size_t(cyl) < m.core_faces ? cyl : -1;  // -1: a fill triangle
  });
}

Result<std::vector<Eigen::Vector2d>> openSquareImages(const TriMesh& pant, const BranchCylinderMap& m, const SurfacePoint& c) {
  const Patch& piece = m.pieces.patches[size_t(m.piece)];
  const Patch& U = m.open.cut.patches[0];
  return imagesByPosition(pant, U, m.open.map.uv, c, [&](int f) {
    const int pf = m.open.cut.refined.face_origin[size_t(U.face_refined[size_t(f)])];
    return m.pieces.refined.face_origin[size_t(piece.face_refined[size_t(pf)])];
  });
}

}  // namespace isoquad
