// Partial line inverse mapping of the central cuboid's edges in U_1 (pant_feature_curves.h).
#include "decompose/pant_feature_curves.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "decompose/pant_unit_maps.h"
#include "surface/point_location.h"

namespace isoquad {

Result<FourCuboid> paperMapsCuboid(const TriMesh& core, const std::vector<int>& hub, const std::vector<int>& b1,
                                   const std::vector<int>& b2, const std::array<SurfacePoint, 4>& corners,
                                   const std::array<double, 2>& strip_split) {
  using R = Result<FourCuboid>;
  auto mr = hubCylinderMap(core, hub, b1, b2);
  if (!mr) return R::failure(mr.error);
  const HubCylinderMap& m = mr.value;
  std::array<Eigen::Vector2d, 8> uv;
  for (int i = 0; i < 4; ++i) {
    auto im = unitSquareImage(m, corners[size_t(i)]);
    if (!im) return R::failure("paper-maps: feature point c" + std::to_string(i) + ": " + im.error);
    uv[size_t(i)] = im.value;
  }
  // Classification in U_1: x runs from B1 (0) to B2 (1), y around the hub branch.
  if (!(std::max(uv[0].x(), uv[3].x()) < std::min(uv[1].x(), uv[2].x())))
    return R::failure("paper-maps: in U_1 the corners c0, c3 are not all nearer B1 than c1, c2");
  if ((uv[0].y() - uv[3].y()) * (uv[1].y() - uv[2].y()) <= 0)
    return R::failure("paper-maps: in U_1 the X- and X+ corner pairs run in opposite directions around the branch");
  for (int e = 0; e < 2; ++e) {
    const double s = strip_split[size_t(e)];
    uv[size_t(4 + e)] = uv[0] + s * (uv[3] - uv[0]);
    // Step 3 [D]: the X+ end is where the iso-v line through the X- point meets c1-c2.
    const double dy = uv[2].y() - uv[1].y();
    const double t = std::abs(dy) > 1e-12 ? (uv[size_t(4 + e)].y() - uv[1].y()) / dy : -1;
    if (!(t > 0 && t < 1)) return R::failure("paper-maps: the iso-v line of bottom edge " + std::to_string(e) + " misses c1-c2 in U_1");
    uv[size_t(6 + e)] = uv[1] + t * (uv[2] - uv[1]);
  }
  const Patch& P = m.map.cut.patches[0];
  UvLocator locator(P.mesh, m.map.map.uv);
  FourCuboid out;
  for (int i = 0; i < 4; ++i) out.nodes[size_t(i)] = corners[size_t(i)];
  std::array<bool, 8> placed{true, true, true, true, false, false, false, false};
  static const int edges[8][2] = {{0, 4}, {4, 5}, {5, 3}, {1, 6}, {6, 7}, {7, 2}, {4, 6}, {5, 7}};
  for (auto& e : edges) {
    const std::string name = "paper-maps: edge " + std::to_string(e[0]) + "-" + std::to_string(e[1]);
    auto seg = locator.inverse_segment(uv[size_t(e[0])], uv[size_t(e[1])]);
    if (!seg) return R::failure(name + " (partial line inverse mapping in U_1): " + seg.error);
    SurfaceCurve c = to_original(m.cylinder, m.map.cut, 0, seg.value);
    for (auto& p : c.points)
      if (!is_valid(m.cylinder, p) || !onCore(m, p)) return R::failure(name + " crosses the filled hub hole in U_1");
    for (int end = 0; end < 2; ++end) {
      const size_t n = size_t(e[end]);
      SurfacePoint& p = end == 0 ? c.points.front() : c.points.back();
      if (!placed[n]) out.nodes[n] = p, placed[n] = true;
      else p = out.nodes[n];  // the located end is this node up to rounding: use the node itself
    }
    if (first_broken_segment(core, c) >= 0) return R::failure(name + " has a segment outside every face of the core");
    out.arcs.push_back({std::move(c), e[0], e[1], false});
  }
  return R::success(std::move(out));
}

}  // namespace isoquad

// The leg branches (Step 1 [F] in U_T1, U_T2; Step 2 and the bottom edges in U_1). All these
// maps are the "open" ones of pant_unit_maps.h (fill triangles removed): the hole's rim lies on
// the square's sides y = 0, 1, so a straight segment between two points of the square never
// enters it. (With the fill kept in the solve the fill's fan takes most of the square, x from
// 0.07 to 0.93 on the generated pant, and every straight free side crossed it.)
//
// Classification of C in U_Tk (k = 1, 2; x: 0 on the hub B3, 1 on the other leg; y round it).
// W_Tk is the iso-curve of f_k through the corner of C nearest B_k, so the hub square's
// quarter facing B_k lies in the removed branch, and the seam (a gradient line of u from B3
// through the filled hole) enters the hole across that quarter and leaves it towards the other
// leg. The rest of the hub square (from one corner of that quarter round the other three)
// therefore does not cross the seam: along y, C's images appear in hub-loop order starting
// and ending at the B_k quarter (c0, c1, c2, c3 in U_T1; c2, c3, c0, c1 in U_T2), which is
// checked, not assumed. The other leg's square side (c1-c2 in U_T1, c3-c0 in U_T2) is the hub
// piece between two y-neighbours; its free side closes the loop round that leg the other way:
// from the second corner on in the same y direction to the seam, across it, on to the first
// corner, crossing the seam where it leaves the hole: two straight segments of U_Tk merged
// at the seam's first point beyond the hole's rim.
// Replaced / not done: the crossing was first taken where the seam meets the other leg's
// temporary curve W_Tj (f_j at W_Tj's level), but on every generated pant W_T1 and W_T2
// overlap in the crotch (the seam leaves the hole with f_j already 0.55 below W_Tj's level
// on makePants(8)), so the rule is the seam's exit from the hole, snapped to the next seam
// point. Nodes 4-7 split the free sides at strip_split of their 3D length (by uv length the
// X+ pieces came out lopsided and quads folded); the bottom edges are straight in U_1 between
// equal fractions (no line-line intersection; refused if U_1's seam runs between a bottom
// edge's ends); U_2 is computed only by tests (Step 3 [B], the branch arcs from D in U_k, is
// not done). With hub_square_level 0.4 on makePants(12) W_S1 is refused (a segment of its
// free side outside the pant's faces at the seam crossing, which there is the apex of a fan
// of zero-area ears; taking the next seam point avoided it but moved the crossing on the
// stretched replay and halved its SJ min): not solved.
namespace isoquad {

namespace {

using Parts = std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>;

// +1 / -1 if y strictly increases / decreases along C's images in `path` order; 0 otherwise.
int vOrder(const std::array<Eigen::Vector2d, 4>& im, const std::array<int, 4>& path) {
  int s = 0;
  for (int i = 0; i < 3; ++i) {
    const double d = im[size_t(path[size_t(i + 1)])].y() - im[size_t(path[size_t(i)])].y();
    const int si = d > 0 ? 1 : d < 0 ? -1 : 0;
    if (si == 0 || (s != 0 && si != s)) return 0;
    s = si;
  }
  return s;
}

const FourCuboidArc* hubPiece(const FourCuboid& f, int from, int to) {
  for (auto& a : f.arcs)
    if (a.on_hub && a.from == from && a.to == to) return &a;
  return nullptr;
}

// Appends c to out without repeating the joint point.
void append(SurfaceCurve& out, const SurfaceCurve& c) {
  out.points.insert(out.points.end(), c.points.begin() + (out.points.empty() ? 0 : 1), c.points.end());
}

Result<Eigen::Vector2d> oneImage(const TriMesh& pant, const BranchCylinderMap& T, const SurfacePoint& p, const std::string& what) {
  auto r = openSquareImages(pant, T, p);
  if (!r) return Result<Eigen::Vector2d>::failure(what + ": " + r.error);
  if (r.value.size() != 1) return Result<Eigen::Vector2d>::failure(what + " lies on the seam");
  return Result<Eigen::Vector2d>::success(r.value[0]);
}

// The chain a -> seam (copy y = 1 if dir > 0, else y = 0) | other copy -> b, for the pant point x on the seam.
Result<Parts> acrossSeam(const TriMesh& pant, const BranchCylinderMap& T, const SurfacePoint& x, Eigen::Vector2d a,
                         Eigen::Vector2d b, int dir) {
  auto im = openSquareImages(pant, T, x);
  if (!im) return Result<Parts>::failure("the seam crossing: " + im.error);
  if (im.value.size() != 2) return Result<Parts>::failure("the seam crossing does not have two copies");
  Eigen::Vector2d lo = im.value[0], hi = im.value[1];
  if (lo.y() > hi.y()) std::swap(lo, hi);
  if (!(lo.y() < 1e-9 && hi.y() > 1 - 1e-9)) return Result<Parts>::failure("the seam crossing is not on the sides y = 0, 1");
  return Result<Parts>::success(dir > 0 ? Parts{{a, hi}, {lo, b}} : Parts{{a, lo}, {hi, b}});
}

// The seam's first point beyond the hole's rim (its piece towards the other leg).
Result<SurfacePoint> seamCrossing(const TriMesh& pant, const BranchCylinderMap& T) {
  const auto& s = T.open.seam_out.points;
  if (s.size() < 3) return Result<SurfacePoint>::failure("the seam beyond the hole has no inner point");
  return Result<SurfacePoint>::success(canonical(pant, to_original(pant, T.pieces, T.piece, s[1])));
}

// c cut at the fractions fr of its 3D length into 3 curves (false if a cut point has no common face).
bool splitByLength(const TriMesh& m, const SurfaceCurve& c, const std::array<double, 2>& fr, std::array<SurfaceCurve, 3>& out) {
  const double total = length(m, c);
  size_t k = 0;
  double done = 0;
  out = {};
  out[0].points.push_back(c.points.front());
  for (size_t i = 0; i + 1 < c.points.size(); ++i) {
    const double len = (position(m, c.points[i + 1]) - position(m, c.points[i])).norm();
    while (k < 2 && fr[k] * total <= done + len) {
      const double t = len > 0 ? std::clamp((fr[k] * total - done) / len, 0.0, 1.0) : 0.0;
      auto f = common_face(m, c.points[i], c.points[i + 1]);
      std::array<double, 3> ba, bb;
      if (!f.is_valid() || !barycentric_in_face(m, c.points[i], f, ba) || !barycentric_in_face(m, c.points[i + 1], f, bb)) return false;
      const SurfacePoint q =
          from_barycentric(m, f, {(1 - t) * ba[0] + t * bb[0], (1 - t) * ba[1] + t * bb[1], (1 - t) * ba[2] + t * bb[2]});
      if (!same_point(m, out[k].points.back(), q)) out[k].points.push_back(q);
      out[++k].points.push_back(q);
    }
    if (!same_point(m, out[k].points.back(), c.points[i + 1])) out[k].points.push_back(c.points[i + 1]);
    done += len;
  }
  return k == 2 && out[0].points.size() > 1 && out[1].points.size() > 1 && out[2].points.size() > 1;
}

}  // namespace

Result<LegFeatureCurves> legFeatureCurves(const TriMesh& pant, const std::vector<int>& hub, const std::vector<int>& b1,
                                          const std::vector<int>& b2, const FourCuboid& hub_part,
                                          const std::array<double, 2>& strip_split) {
  using RL = Result<LegFeatureCurves>;
  const FourCuboidArc *h30 = hubPiece(hub_part, 3, 0), *h12 = hubPiece(hub_part, 1, 2);
  if (!h30 || !h12) return RL::failure("paper-maps: the hub square's pieces c3-c0 and c1-c2 are missing");
  const std::vector<SurfacePoint> C(hub_part.nodes.begin(), hub_part.nodes.begin() + 4);
  auto T1 = branchCylinderMap(pant, b1, hub, b2, C, 1);
  if (!T1) return RL::failure(T1.error);
  auto T2 = branchCylinderMap(pant, b2, hub, b1, C, 2);
  if (!T2) return RL::failure(T2.error);
  std::array<Eigen::Vector2d, 4> im1, im2;
  for (int i = 0; i < 4; ++i) {
    auto a = oneImage(pant, T1.value, C[size_t(i)], "paper-maps: c" + std::to_string(i) + " in U_T1");
    if (!a) return RL::failure(a.error);
    auto b = oneImage(pant, T2.value, C[size_t(i)], "paper-maps: c" + std::to_string(i) + " in U_T2");
    if (!b) return RL::failure(b.error);
    im1[size_t(i)] = a.value, im2[size_t(i)] = b.value;
  }
  const int d1 = vOrder(im1, {0, 1, 2, 3}), d2 = vOrder(im2, {2, 3, 0, 1});
  if (d1 == 0) return RL::failure("paper-maps: in U_T1 the points of C are not in the order c0, c1, c2, c3 along v (the seam crosses the hub square off its B1 quarter)");
  if (d2 == 0) return RL::failure("paper-maps: in U_T2 the points of C are not in the order c2, c3, c0, c1 along v (the seam crosses the hub square off its B2 quarter)");
  LegFeatureCurves out;
  // W_S1's free side in U_T2: c0 -> (the seam beyond W_T2) -> c3, split at strip_split of its length (nodes 4, 5).
  {
    auto x = seamCrossing(pant, T2.value);
    if (!x) return RL::failure("paper-maps: U_T2: " + x.error);
    auto chain = acrossSeam(pant, T2.value, x.value, im2[0], im2[3], d2);
    if (!chain) return RL::failure("paper-maps: W_S1's free side in U_T2: " + chain.error);
    UvLocator loc(T2.value.open.cut.patches[0].mesh, T2.value.open.map.uv);
    auto c = openSegments(pant, T2.value, loc, chain.value, {x.value});
    if (!c) return RL::failure("paper-maps: W_S1's free side (U_T2): " + c.error);
    pinEnd(pant, c.value, hub_part.nodes[0], true), pinEnd(pant, c.value, hub_part.nodes[3], false);
    if (!splitByLength(pant, c.value, strip_split, out.x_minus))
      return RL::failure("paper-maps: W_S1's free side cannot be split at strip_split");
    out.n4 = out.x_minus[0].points.back(), out.n5 = out.x_minus[1].points.back();
  }
  // W_S2's free side in U_T1: c2 -> (the seam beyond W_T1) -> c1, reversed, split like W_S1's (nodes 6, 7).
  {
    auto x = seamCrossing(pant, T1.value);
    if (!x) return RL::failure("paper-maps: U_T1: " + x.error);
    auto chain = acrossSeam(pant, T1.value, x.value, im1[2], im1[1], d1);
    if (!chain) return RL::failure("paper-maps: W_S2's free side in U_T1: " + chain.error);
    UvLocator loc(T1.value.open.cut.patches[0].mesh, T1.value.open.map.uv);
    auto c = openSegments(pant, T1.value, loc, chain.value, {x.value});
    if (!c) return RL::failure("paper-maps: W_S2's free side (U_T1): " + c.error);
    std::reverse(c.value.points.begin(), c.value.points.end());
    pinEnd(pant, c.value, hub_part.nodes[1], true), pinEnd(pant, c.value, hub_part.nodes[2], false);
    if (!splitByLength(pant, c.value, strip_split, out.x_plus))
      return RL::failure("paper-maps: W_S2's free side cannot be split at strip_split");
    out.n6 = out.x_plus[0].points.back(), out.n7 = out.x_plus[1].points.back();
  }
  // Merged with the hub pieces: the closed feature cutting curves.
  append(out.w_s1, h30->curve);
  for (auto& c : out.x_minus) append(out.w_s1, c);
  out.w_s1.points.pop_back(), out.w_s1.closed = true;
  append(out.w_s2, h12->curve);
  for (int i = 2; i >= 0; --i) {
    SurfaceCurve back = out.x_plus[size_t(i)];
    std::reverse(back.points.begin(), back.points.end());
    append(out.w_s2, back);
  }
  out.w_s2.points.pop_back(), out.w_s2.closed = true;
  for (const SurfaceCurve* w : {&out.w_s1, &out.w_s2})
    if (first_broken_segment(pant, *w) >= 0)
      return RL::failure(std::string("paper-maps: ") + (w == &out.w_s1 ? "W_S1" : "W_S2") + " has a segment outside every face of the pant");
  return RL::success(std::move(out));
}

Result<FourCuboid> paperMapsLegs(const TriMesh& pant, const std::vector<int>& hub, const std::vector<int>& b1,
                                 const std::vector<int>& b2, FourCuboid hub_part, const std::array<double, 2>& strip_split) {
  using R = Result<FourCuboid>;
  auto L = legFeatureCurves(pant, hub, b1, b2, hub_part, strip_split);
  if (!L) return R::failure(L.error);
  // Step 2 for k = 1: P_1 = the pant cut along W_S1 without B1's branch, U_1 its open map
  // (u: 0 on the hub, 1 on B2). Step 3 [D] in U_1: the bottom edges.
  auto P1 = cylinderBeyond(pant, L.value.w_s1, hub, b2, "1");
  if (!P1) return R::failure(P1.error);
  UvLocator loc(P1.value.open.cut.patches[0].mesh, P1.value.open.map.uv);
  // Step 3 [D] in U_1: the bottom edges, straight from nodes 4, 5 (on the hole's rim) to 6, 7.
  const SurfacePoint from[2] = {L.value.n4, L.value.n5}, to[2] = {L.value.n6, L.value.n7};
  SurfaceCurve bottom[2];
  for (int e = 0; e < 2; ++e) {
    const std::string name = "paper-maps: bottom edge " + std::to_string(4 + e) + "-" + std::to_string(6 + e);
    auto a = oneImage(pant, P1.value, from[e], name + ": its start in U_1");
    if (!a) return R::failure(a.error);
    auto b = oneImage(pant, P1.value, to[e], name + ": its end in U_1");
    if (!b) return R::failure(b.error);
    if (std::abs(a.value.y() - b.value.y()) > 0.5) return R::failure(name + ": the seam of U_1 runs between its ends");
    auto c = openSegments(pant, P1.value, loc, {{a.value, b.value}});
    if (!c) return R::failure(name + " (partial line inverse mapping in U_1): " + c.error);
    pinEnd(pant, c.value, from[e], true), pinEnd(pant, c.value, to[e], false);
    if (first_broken_segment(pant, c.value) >= 0) return R::failure(name + " has a segment outside every face of the pant");
    bottom[e] = std::move(c.value);
  }
  FourCuboid out;
  for (int i = 0; i < 4; ++i) out.nodes[size_t(i)] = hub_part.nodes[size_t(i)];
  out.nodes[4] = L.value.n4, out.nodes[5] = L.value.n5, out.nodes[6] = L.value.n6, out.nodes[7] = L.value.n7;
  const int chain[2][4] = {{0, 4, 5, 3}, {1, 6, 7, 2}};
  for (int i = 0; i < 3; ++i) out.arcs.push_back({L.value.x_minus[size_t(i)], chain[0][i], chain[0][i + 1], false});
  for (int i = 0; i < 3; ++i) out.arcs.push_back({L.value.x_plus[size_t(i)], chain[1][i], chain[1][i + 1], false});
  out.arcs.push_back({bottom[0], 4, 6, false});
  out.arcs.push_back({bottom[1], 5, 7, false});
  for (auto& a : hub_part.arcs) out.arcs.push_back(std::move(a));
  return R::success(std::move(out));
}

}  // namespace isoquad
