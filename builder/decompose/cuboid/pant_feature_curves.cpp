// Partial line inverse mapping of the central cuboid's edges in U_1 (pant_feature_curves.h).
#include "decompose/cuboid/pant_feature_curves.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "decompose/cuboid/pant_unit_maps.h"
#include "surface/point_location.h"

namespace isoquad {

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
// at the seam point where the free side turns least in 3D (seamCrossing).
// Replaced / not done: the paper's crossing is a feature point; this build has none there. The
// crossing was first taken where the seam meets the other leg's temporary curve W_Tj (f_j at
// W_Tj's level), but on every generated pant W_T1 and W_T2 overlap in the crotch (the seam
// leaves the hole with f_j already 0.55 below W_Tj's level on makePants(8)); then the seam's
// first point beyond the hole's rim (a 50-degree kink in W_S2 where the seam bends there); now the seam
// point of least turning (the same point as before on the generated pants). Tried: the seam
// point giving the shortest two segments in uv picks the first point beyond the rim again.
// Nodes 4-7 split the free sides at strip_split of their 3D length (by uv length the X+ pieces
// came out lopsided and quads folded); the bottom edges are straight in U_1 between equal
// fractions (no line-line intersection; refused if U_1's seam runs between a bottom edge's
// ends); U_2 and U_3 serve the branch arcs (Step 3 [B], pant_branch_arcs.h). With
// hub_square_level 0.4 on makePants(12) W_S1 was refused under the first-point rule (a segment
// of its free side outside the pant's faces at the seam crossing, the apex of a fan of
// zero-area ears; taking the next seam point avoided it but moved the crossing on the
// stretched replay and halved its SJ min): not retried.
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

// The point of the seam beyond the hole's rim (its piece towards the other leg, inner points)
// where the free side a -> seam | seam -> b turns least in 3D. The map is not continuous across
// its seam, so the two straight segments meet there at an angle; the seam's first point beyond
// the rim (the rule before) left a 50-degree kink in W_S2 on a T-shape instance (SJ 0.495
// beside it). The tangents are taken 1e-3 into the square from each copy.
Result<SurfacePoint> seamCrossing(const TriMesh& pant, const BranchCylinderMap& T, const UvLocator& loc, const Eigen::Vector2d& a,
                                  const Eigen::Vector2d& b, int dir) {
  using RP = Result<SurfacePoint>;
  const auto& s = T.open.seam_out.points;
  const TriMesh& U = T.open.cut.patches[0].mesh;
  double best = 1e300;
  SurfacePoint out;
  for (size_t k = 1; k + 1 < s.size(); ++k) {
    const SurfacePoint q = canonical(pant, to_original(pant, T.pieces, T.piece, s[k]));
    auto ch = acrossSeam(pant, T, q, a, b, dir);
    if (!ch) continue;
    const Eigen::Vector2d x1 = ch.value[0].second, x2 = ch.value[1].first;
    auto p1 = loc.locate(x1 + 1e-3 * (a - x1).normalized()), p2 = loc.locate(x2 + 1e-3 * (b - x2).normalized());
    if (!p1 || !p2) continue;
    const Vec3 xq = position(pant, q);
    const Vec3 d1 = (xq - position(U, p1.value)).normalized(), d2 = (position(U, p2.value) - xq).normalized();
    const double turn = std::acos(std::clamp(double(d1.dot(d2)), -1.0, 1.0));
    if (turn < best) best = turn, out = q;
  }
  if (!(best < 1e300)) return RP::failure("the seam beyond the hole has no inner point with both copies on the square's sides");
  return RP::success(out);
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

// One leg's free side (Step 1 [F]) in the other leg's map T: two straight segments from C's image im[from] to
// the seam crossing and on from its other copy to im[to] (dir: the seam copy first reached), pulled back,
// reversed if `reverse`, its ends pinned to the nodes and cut at strip_split of its 3D length.
Result<std::array<SurfaceCurve, 3>> freeSide(const TriMesh& pant, const BranchCylinderMap& T, const std::array<Eigen::Vector2d, 4>& im,
                                             const std::array<SurfacePoint, 8>& nodes, int from, int to, int dir, bool reverse,
                                             const std::array<double, 2>& strip_split, const std::string& w, const std::string& map) {
  using RS = Result<std::array<SurfaceCurve, 3>>;
  UvLocator loc(T.open.cut.patches[0].mesh, T.open.map.uv);
  auto x = seamCrossing(pant, T, loc, im[size_t(from)], im[size_t(to)], dir);
  if (!x) return RS::failure("paper-maps: " + map + ": " + x.error);
  auto chain = acrossSeam(pant, T, x.value, im[size_t(from)], im[size_t(to)], dir);
  if (!chain) return RS::failure("paper-maps: " + w + "'s free side in " + map + ": " + chain.error);
  auto c = openSegments(pant, T, loc, chain.value, {x.value});
  if (!c) return RS::failure("paper-maps: " + w + "'s free side (" + map + "): " + c.error);
  if (reverse) std::reverse(c.value.points.begin(), c.value.points.end()), std::swap(from, to);
  pinEnd(pant, c.value, nodes[size_t(from)], true), pinEnd(pant, c.value, nodes[size_t(to)], false);
  std::array<SurfaceCurve, 3> out;
  if (!splitByLength(pant, c.value, strip_split, out)) return RS::failure("paper-maps: " + w + "'s free side cannot be split at strip_split");
  return RS::success(std::move(out));
}

// The central cuboid from the hub part (nodes 0-3, hub pieces), the free sides and the two bottom edges.
Result<FourCuboid> assemble(FourCuboid hub_part, const LegFeatureCurves& L, const SurfaceCurve (&bottom)[2]) {
  FourCuboid out;
  out.corner_fractions = hub_part.corner_fractions;  // the corners C were placed at (recorded)
  for (int i = 0; i < 4; ++i) out.nodes[size_t(i)] = hub_part.nodes[size_t(i)];
  out.nodes[4] = L.n4, out.nodes[5] = L.n5, out.nodes[6] = L.n6, out.nodes[7] = L.n7;
  const int chain[2][4] = {{0, 4, 5, 3}, {1, 6, 7, 2}};
  for (int i = 0; i < 3; ++i) out.arcs.push_back({L.x_minus[size_t(i)], chain[0][i], chain[0][i + 1], false});
  for (int i = 0; i < 3; ++i) out.arcs.push_back({L.x_plus[size_t(i)], chain[1][i], chain[1][i + 1], false});
  out.arcs.push_back({bottom[0], 4, 6, false});
  out.arcs.push_back({bottom[1], 5, 7, false});
  for (auto& a : hub_part.arcs) out.arcs.push_back(std::move(a));
  return Result<FourCuboid>::success(std::move(out));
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
  // W_S1's free side in U_T2: c0 -> (the seam beyond W_T2) -> c3, split at strip_split of its length (nodes 4, 5);
  // W_S2's free side in U_T1: c2 -> (the seam beyond W_T1) -> c1, reversed to run c1 -> c2 (nodes 6, 7).
  auto xm = freeSide(pant, T2.value, im2, hub_part.nodes, 0, 3, d2, false, strip_split, "W_S1", "U_T2");
  if (!xm) return RL::failure(xm.error);
  auto xp = freeSide(pant, T1.value, im1, hub_part.nodes, 2, 1, d1, true, strip_split, "W_S2", "U_T1");
  if (!xp) return RL::failure(xp.error);
  out.x_minus = std::move(xm.value), out.x_plus = std::move(xp.value);
  out.n4 = out.x_minus[0].points.back(), out.n5 = out.x_minus[1].points.back();
  out.n6 = out.x_plus[0].points.back(), out.n7 = out.x_plus[1].points.back();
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
                                 const std::vector<int>& b2, FourCuboid hub_part, const std::array<double, 2>& strip_split,
                                 LegFeatureCurves* curves) {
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
  auto out = assemble(std::move(hub_part), L.value, bottom);
  if (curves) *curves = std::move(L.value);
  return out;
}

// The sharp hub (C on B3, where f1 = f2 = 1): the paper's pant for the T-shape still has its
// third arm beyond the junction, so C lies inside it and W_T1, W_T2 are ordinary iso-curves.
// Our feature regions cut that arm off at the junction curve; the builder glues it back on
// (hubArm, pant_unit_maps.h: the annulus region across the hub), or where there is no such
// region a flange stands in for it, so the leg construction above runs unchanged on the
// extended pant and every curve it returns must stay on the pant. Rejected: W_Tk = the level set f_k = 1 - eps (for
// every eps below 1 - f_k's saddle value it has two pieces, one round B3 and one round the
// other leg, so there is no P_Tk; just past the saddle it pinches between them); W_Tk = the hub
// arc facing B_k closed by an iso-curve (P_Tk is then a cylinder whose hub end is W_Tk itself,
// the seam leaves it at u = 0 and the other leg's free side would run along W_Tk).
// The flange (the stand-in) is the hub loop scaled towards its centroid at kHubFlangeScale.

Result<FourCuboid> paperMapsSharpHub(const TriMesh& pant, const std::vector<int>& hub, const std::vector<int>& b1,
                                     const std::vector<int>& b2, FourCuboid hub_part, const std::array<double, 2>& strip_split,
                                     HubCylinderMap* u3, const HubFlange* branch) {
  using R = Result<FourCuboid>;
  auto F = branch ? Result<HubFlange>::success(*branch) : hubFlange(pant, hub, kHubFlangeScale);
  if (!F) return R::failure(F.error);
  auto L = legFeatureCurves(F.value.mesh, F.value.rim, b1, b2, hub_part, strip_split);
  if (!L) return R::failure(std::string("sharp hub (") + (branch ? "pant with its branch" : "flanged pant") + "): " + L.error);
  for (const SurfaceCurve* w : {&L.value.w_s1, &L.value.w_s2}) {
    const std::string name = std::string("paper-maps, sharp hub: ") + (w == &L.value.w_s1 ? "W_S1" : "W_S2");
    for (auto& p : w->points)
      if (!onPant(F.value, p)) return R::failure(name + " enters the hub flange");
    if (first_broken_segment(pant, *w) >= 0) return R::failure(name + " has a segment outside every face of the pant");
  }
  // Step 3 [D] in U_3 (the pant with the hub hole filled; W_S3 = W_T3 = the hub): the bottom
  // edges straight from nodes 4, 5 to 6, 7. Not in U_1 as for a smooth hub: on the T-shape
  // U_1's seam (from the flange through W_S1's hole) leaves the hole under the cuboid and
  // runs between the bottom edges' ends; U_3's runs through the hub fill, above them.
  auto m3 = hubCylinderMap(pant, hub, b1, b2, "3");
  if (!m3) return R::failure(m3.error);
  const HubCylinderMap& m = m3.value;
  UvLocator loc(m.map.cut.patches[0].mesh, m.map.map.uv);
  const SurfacePoint from[2] = {L.value.n4, L.value.n5}, to[2] = {L.value.n6, L.value.n7};
  SurfaceCurve bottom[2];
  for (int e = 0; e < 2; ++e) {
    const std::string name = "paper-maps, sharp hub: bottom edge " + std::to_string(4 + e) + "-" + std::to_string(6 + e);
    auto a = cylinderSquareImages(m, from[e]), b = cylinderSquareImages(m, to[e]);
    if (!a || !b) return R::failure(name + ": its ends in U_3: " + (a ? b.error : a.error));
    if (a.value.size() != 1 || b.value.size() != 1) return R::failure(name + ": an end lies on the seam of U_3");
    auto seg = loc.inverse_segment(a.value[0], b.value[0]);
    if (!seg) return R::failure(name + " (partial line inverse mapping in U_3): " + seg.error);
    SurfaceCurve c = to_original(m.cylinder, m.map.cut, 0, seg.value);
    for (auto& p : c.points)
      if (!is_valid(m.cylinder, p) || !onCore(m, p)) return R::failure(name + " crosses the filled hub hole in U_3");
    pinEnd(pant, c, from[e], true), pinEnd(pant, c, to[e], false);
    if (first_broken_segment(pant, c) >= 0) return R::failure(name + " has a segment outside every face of the pant");
    bottom[e] = std::move(c);
  }
  auto out = assemble(std::move(hub_part), L.value, bottom);
  if (u3) *u3 = std::move(m3.value);
  return out;
}

}  // namespace isoquad
