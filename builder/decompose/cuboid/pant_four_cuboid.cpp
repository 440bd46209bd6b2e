// The central cuboid of the four-cuboid pant scheme. On the "core" (the pant itself when the
// hub is sharp, else the pant cut along the hub's junction square) g is harmonic, 0 on B1 and
// 1 on B2. The X- and X+ squares' free sides are the iso-curves g = lo and g = hi, each
// joining two points of the hub square; lo and hi are chosen so that the hub square's pieces
// with g < lo and g > hi are each a quarter of its length (on a round junction: corners 90
// degrees apart, whatever the instance's proportions), or the fractions feature points give. The two edges under the cuboid are
// the steepest ascents of g from the points at `strip_split` of the g = lo side to g = hi.
//
// The corners are the paper's set C: proposed by the quarter-length rule, or placed near
// user-picked feature points (FourCuboidOptions::corner_points, the family config), both as
// length fractions that every instance evaluates again, so corners land at corresponding
// places across a family. Simplified with respect to the paper (Steps 1-3), this default
// construction: no temporary cylinders P_Tk with seeds and unit-square maps U_Tk / U_k, no
// partial line inverse mapping (the "paper-maps" construction has them); the edges come from
// iso-curves and gradient lines of one harmonic function.
#include "decompose/cuboid/pant_four_cuboid.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "decompose/cuboid/curvature_level.h"
#include "decompose/loops.h"
#include "decompose/cuboid/pant_branch_arcs.h"
#include "decompose/cuboid/pant_feature_curves.h"
#include "decompose/cuboid/pant_unit_maps.h"
#include "surface/cut.h"
#include "surface/harmonic.h"
#include "surface/iso_curves.h"
#include "surface/trace.h"

namespace isoquad {

namespace {

using R = Result<FourCuboid>;

// The length of `loop` where f < c (below) or f > c (above), linear along each edge.
double lengthBeyond(const TriMesh& m, const std::vector<int>& loop, const std::vector<double>& f, double c, bool below) {
  double s = 0;
  for (size_t i = 0; i < loop.size(); ++i) {
    const int a = loop[i], b = loop[(i + 1) % loop.size()];
    double fa = below ? c - f[a] : f[a] - c, fb = below ? c - f[b] : f[b] - c;  // > 0: inside
    const double len = (m.point(OpenMesh::VertexHandle(a)) - m.point(OpenMesh::VertexHandle(b))).norm();
    if (fa > 0 && fb > 0) s += len;
    else if (fa > 0 || fb > 0) s += len * std::max(fa, fb) / (std::abs(fa) + std::abs(fb));
  }
  return s;
}

// The level c where the loop's length with f < c (below) or f > c (above) equals `target`.
double levelForLength(const TriMesh& m, const std::vector<int>& loop, const std::vector<double>& f, double target,
                      bool below) {
  auto measure = [&](double c) { return lengthBeyond(m, loop, f, c, below); };
  double lo = 1e300, hi = -1e300;
  for (int v : loop) lo = std::min(lo, f[v]), hi = std::max(hi, f[v]);
  for (int it = 0; it < 60; ++it) {
    const double c = 0.5 * (lo + hi);
    if ((measure(c) < target) == below) lo = c;
    else hi = c;
  }
  return 0.5 * (lo + hi);
}

// The corner fractions (FourCuboidOptions::corner_fractions) that 4 given points ask for: g
// at the hub-square vertex nearest to each; lo, hi the means of the lower and the higher two.
Result<std::array<double, 2>> fractionsFromPoints(const TriMesh& m, const std::vector<int>& h, const std::vector<double>& g,
                                                  double total, const std::vector<Vec3>& points) {
  using F = Result<std::array<double, 2>>;
  if (points.size() != 4)
    return F::failure("four-cuboid: " + std::to_string(points.size()) + " feature points for the hub square's corners, it takes 4");
  std::vector<double> at;
  for (const Vec3& p : points) {
    int best = h.front();
    for (int v : h)
      if ((m.point(OpenMesh::VertexHandle(v)) - p).sqrnorm() < (m.point(OpenMesh::VertexHandle(best)) - p).sqrnorm()) best = v;
    at.push_back(g[size_t(best)]);
  }
  std::sort(at.begin(), at.end());
  const double lo = 0.5 * (at[0] + at[1]), hi = 0.5 * (at[2] + at[3]);
  const std::array<double, 2> f{lengthBeyond(m, h, g, lo, true) / total, lengthBeyond(m, h, g, hi, false) / total};
  // Each side at least 5 % of the square, and the pieces between the sides too.
  if (!(hi > lo) || !(f[0] > 0.05) || !(f[1] > 0.05) || !(f[0] + f[1] < 0.9))
    return F::failure("four-cuboid: the feature points put the hub square's corners at " + std::to_string(f[0]) + " and " +
                      std::to_string(f[1]) + " of its length (g < " + std::to_string(lo) + ", g > " + std::to_string(hi) +
                      "): each needs more than 0.05 and both less than 0.9 (two points near each end of the square, one pair on each side)");
  return F::success(f);
}

// The point at arc length s along c, in a face shared by points k and k+1 (k returned).
bool pointAtLength(const TriMesh& m, const SurfaceCurve& c, double s, size_t& k, SurfacePoint& q) {
  double acc = 0;
  for (k = 0; k + 1 < c.points.size(); ++k) {
    const Vec3 pa = position(m, c.points[k]), pb = position(m, c.points[k + 1]);
    const double len = (pb - pa).norm();
    if (acc + len < s && k + 2 < c.points.size()) {
      acc += len;
      continue;
    }
    const double t = len > 0 ? std::clamp((s - acc) / len, 0.0, 1.0) : 0.0;
    auto f = common_face(m, c.points[k], c.points[k + 1]);
    std::array<double, 3> ba, bb;
    if (!f.is_valid() || !barycentric_in_face(m, c.points[k], f, ba) || !barycentric_in_face(m, c.points[k + 1], f, bb))
      return false;
    q = from_barycentric(m, f, {(1 - t) * ba[0] + t * bb[0], (1 - t) * ba[1] + t * bb[1], (1 - t) * ba[2] + t * bb[2]});
    return true;
  }
  return false;
}

// Arc length along c up to point q lying on segment k.
double lengthTo(const TriMesh& m, const SurfaceCurve& c, size_t k, const SurfacePoint& q) {
  double s = 0;
  for (size_t i = 0; i < k; ++i) s += (position(m, c.points[i + 1]) - position(m, c.points[i])).norm();
  return s + (position(m, q) - position(m, c.points[k])).norm();
}

// The segment of c holding q (both ends share a face with q), nearest in 3D; -1 if none.
long segmentOf(const TriMesh& m, const SurfaceCurve& c, const SurfacePoint& q) {
  long best = -1;
  double bd = 1e300;
  const Vec3 x = position(m, q);
  for (size_t k = 0; k + 1 < c.points.size(); ++k) {
    if (!common_face(m, c.points[k], q).is_valid() || !common_face(m, q, c.points[k + 1]).is_valid()) continue;
    const Vec3 a = position(m, c.points[k]), d = position(m, c.points[k + 1]) - a;
    const double t = d.sqrnorm() > 0 ? std::clamp((x - a).dot(d) / d.sqrnorm(), 0.0, 1.0) : 0.0;
    const double dist = (a + t * d - x).norm();
    if (dist < bd) bd = dist, best = long(k);
  }
  return best;
}

// c split at the points q_i lying on segments k_i (in order along c) into pieces.
std::vector<SurfaceCurve> splitCurve(const TriMesh& m, const SurfaceCurve& c,
                                     const std::vector<std::pair<size_t, SurfacePoint>>& at) {
  std::vector<SurfaceCurve> out(1);
  size_t next = 0;
  auto push = [&](SurfaceCurve& s, const SurfacePoint& p) {
    if (s.points.empty() || !same_point(m, s.points.back(), p)) s.points.push_back(p);
  };
  for (size_t i = 0; i < c.points.size(); ++i) {
    push(out.back(), c.points[i]);
    while (next < at.size() && at[next].first == i) {
      push(out.back(), at[next].second);
      if (out.back().points.size() > 1) out.back().points.back() = at[next].second;
      out.emplace_back();
      out.back().points.push_back(at[next].second);
      ++next;
    }
  }
  return out;
}

// Appends the hub square's four pieces between consecutive corners (nodes 0-3) to out.
void appendHubPieces(const TriMesh& M, const std::vector<int>& h, const std::unordered_map<int, int>& at, FourCuboid& out) {
  const size_t n = h.size();
  for (int i = 0; i < 4; ++i) {
    const SurfacePoint &a = out.nodes[i], &b = out.nodes[(i + 1) % 4];
    const double ta = loopPosition(M, at, n, a);
    double tb = loopPosition(M, at, n, b);
    if (tb <= ta) tb += double(n);
    SurfaceCurve c;
    c.points.push_back(a);
    for (long v = long(std::floor(ta)) + 1; double(v) < tb; ++v)
      c.points.push_back(SurfacePoint::at_vertex(OpenMesh::VertexHandle(h[size_t(v) % n])));
    c.points.push_back(b);
    out.arcs.push_back({std::move(c), i, (i + 1) % 4, true});
  }
}

// The construction on the core mesh M whose loops are h (the hub square), b1, b2.
// legs_later: paper-maps on a smooth hub, where only the corners and hub pieces come from here.
R onCore(const TriMesh& M, const std::vector<int>& h, const std::vector<int>& b1, const std::vector<int>& b2,
         const FourCuboidOptions& o, bool legs_later) {
  auto gr = harmonic_function(M, b1, b2);
  if (!gr) return R::failure("four-cuboid harmonic function g: " + gr.error);
  const std::vector<double>& g = gr.value;
  const size_t n = h.size();
  double total = 0;
  size_t imin = 0;
  for (size_t i = 0; i < n; ++i) {
    total += (M.point(OpenMesh::VertexHandle(h[i])) - M.point(OpenMesh::VertexHandle(h[(i + 1) % n]))).norm();
    if (g[h[i]] < g[h[imin]]) imin = i;
  }
  std::unordered_map<int, int> at;
  for (size_t i = 0; i < n; ++i) at[h[i]] = int(i);
  auto rel = [&](double t) { return std::fmod(t - double(imin) + double(n), double(n)); };
  std::array<double, 2> fractions = o.corner_fractions;
  if (!o.corner_points.empty()) {
    auto f = fractionsFromPoints(M, h, g, total, o.corner_points);
    if (!f) return R::failure(f.error);
    fractions = f.value;
  }
  const double levels[2] = {levelForLength(M, h, g, fractions[0] * total, true), levelForLength(M, h, g, fractions[1] * total, false)};
  SurfaceCurve side[2];  // the X- (g = lo) and X+ (g = hi) squares' free sides, oriented along the hub
  double ends[2][2];
  for (int s = 0; s < 2; ++s) {
    auto curves = iso_curves(M, g, levels[s]);
    if (!curves) return R::failure("four-cuboid square side: " + curves.error);
    int found = 0;
    for (auto& cv : curves.value) {
      if (cv.closed || cv.points.size() < 2) continue;
      double ta = loopPosition(M, at, n, cv.points.front()), tb = loopPosition(M, at, n, cv.points.back());
      if (ta < 0 || tb < 0) continue;
      if (rel(ta) > rel(tb)) std::reverse(cv.points.begin(), cv.points.end()), std::swap(ta, tb);
      side[s] = std::move(cv), ends[s][0] = rel(ta), ends[s][1] = rel(tb), ++found;
    }
    if (found != 1)
      return R::failure("four-cuboid: the iso-curve g = " + std::to_string(levels[s]) + " has " + std::to_string(found) +
                        " pieces joining the hub square, expected 1 (g along the hub is not unimodal)");
  }
  if (!(ends[0][0] < ends[1][0] && ends[1][0] < ends[1][1] && ends[1][1] < ends[0][1]))
    return R::failure("four-cuboid: the square sides' ends are not in the order lo, hi, hi, lo along the hub");
  FourCuboid out;
  out.corner_fractions = fractions;
  out.nodes[0] = side[0].points.front(), out.nodes[1] = side[1].points.front();
  out.nodes[2] = side[1].points.back(), out.nodes[3] = side[0].points.back();
  if (o.construction == CuboidConstruction::PaperMaps && legs_later) {
    appendHubPieces(M, h, at, out);
    return R::success(std::move(out));
  }
  if (o.construction == CuboidConstruction::PaperMaps) {  // sharp hub: the leg maps on the flanged pant, then Step 3 [B] in U_3
    appendHubPieces(M, h, at, out);
    HubCylinderMap u3;
    std::optional<HubFlange> branch;
    if (o.hub_branch) {
      auto a = hubArm(M, h, *o.hub_branch, o.hub_branch_loop);
      if (!a) return R::failure(a.error);
      branch = std::move(a.value);
    }
    auto cuboid = paperMapsSharpHub(M, h, b1, b2, std::move(out), o.strip_split, &u3, branch ? &*branch : nullptr);
    if (!cuboid) return cuboid;
    auto legs = legBranchArcs(M, u3, b1, b2, cuboid.value, {o.branch_directions[0], o.branch_directions[1]});
    if (!legs) return R::failure(legs.error);
    return R::success(withBranchArcs(std::move(cuboid.value), {legs.value[0], legs.value[1]}));
  }
  // The two bottom edges: steepest ascents of g from the X- side to the X+ side.
  const double len0 = length(M, side[0]);
  std::vector<std::pair<size_t, SurfacePoint>> cuts[2];
  std::vector<double> s1;
  SurfaceCurve bottom[2];
  for (int e = 0; e < 2; ++e) {
    size_t k;
    SurfacePoint q;
    if (!pointAtLength(M, side[0], o.strip_split[e] * len0, k, q))
      return R::failure("four-cuboid: cannot place a bottom corner on the X- square's side");
    TraceOptions to;
    to.target = levels[1];
    auto tr = trace_gradient(M, g, q, to);
    if (!tr || tr.value.stop != TraceStop::Target)
      return R::failure("four-cuboid: the bottom edge " + std::to_string(e) + " (ascent of g) did not reach the X+ square" +
                        (tr ? "" : ": " + tr.error));
    SurfacePoint end = tr.value.curve.points.back();
    long j = segmentOf(M, side[1], end);
    if (j < 0) return R::failure("four-cuboid: the bottom edge " + std::to_string(e) + " ends off the X+ square's side");
    cuts[0].emplace_back(k, q);
    cuts[1].emplace_back(size_t(j), end);
    s1.push_back(lengthTo(M, side[1], size_t(j), end));
    bottom[e] = std::move(tr.value.curve);
    bottom[e].points.front() = q, bottom[e].points.back() = end;
    out.nodes[4 + e] = q, out.nodes[6 + e] = end;
  }
  if (!(s1[0] < s1[1])) return R::failure("four-cuboid: the bottom edges cross");
  auto p0 = splitCurve(M, side[0], cuts[0]), p1 = splitCurve(M, side[1], cuts[1]);
  if (p0.size() != 3 || p1.size() != 3) return R::failure("four-cuboid: a square side did not split into 3 edges");
  const int chain[2][4] = {{0, 4, 5, 3}, {1, 6, 7, 2}};
  for (int s = 0; s < 2; ++s)
    for (int i = 0; i < 3; ++i) out.arcs.push_back({(s ? p1 : p0)[i], chain[s][i], chain[s][i + 1], false});
  out.arcs.push_back({bottom[0], 4, 6, false});
  out.arcs.push_back({bottom[1], 5, 7, false});
  appendHubPieces(M, h, at, out);
  return R::success(std::move(out));
}

}  // namespace

Result<FourCuboid> fourCuboid(const TriMesh& pant, const std::vector<int>& hub, const std::vector<int>& b1,
                              const std::vector<int>& b2, bool hub_sharp, const FourCuboidOptions& options) {
  if (hub_sharp) return onCore(pant, hub, b1, b2, options, false);
  // Smooth hub: its branch cuboid has length; the junction square is an iso-curve of f3.
  std::vector<int> rest = b1;
  rest.insert(rest.end(), b2.begin(), b2.end());
  auto f3 = harmonic_function(pant, hub, rest);
  if (!f3) return R::failure("four-cuboid harmonic function f3: " + f3.error);
  double level = options.hub_square_level;
  bool from_curvature = false;
  if (options.hub_square != HubSquare::Level) {
    auto c = curvatureHubLevel(pant, f3.value);
    if (c) level = c.value.level, from_curvature = true;
    else if (options.hub_square == HubSquare::Curvature) return R::failure("four-cuboid hub square from curvature: " + c.error);
  }
  auto curves = iso_curves(pant, f3.value, level);
  if (!curves) return R::failure("four-cuboid hub square: " + curves.error);
  std::vector<SurfaceCurve> closed;
  for (auto& c : curves.value)
    if (c.closed) closed.push_back(std::move(c));
  if (closed.size() != 1)
    return R::failure("four-cuboid: the hub square (iso-curve f3 = " + std::to_string(level) + ") has " +
                      std::to_string(closed.size()) + " closed pieces, expected 1");
  auto cut = cut_along(pant, closed);
  if (!cut) return R::failure("four-cuboid: cutting along the hub square: " + cut.error);
  const std::unordered_set<int> in1(b1.begin(), b1.end()), in2(b2.begin(), b2.end());
  for (size_t pi = 0; pi < cut.value.patches.size(); ++pi) {
    const Patch& P = cut.value.patches[pi];
    auto loops = boundary_loops(P.mesh);
    if (loops.size() != 3) continue;
    const std::vector<int>*h = nullptr, *l1 = nullptr, *l2 = nullptr;
    for (auto& l : loops) {
      const SurfacePoint o = cut.value.refined.vertex_origin[size_t(P.vertex_refined[size_t(l[0])])];
      if (P.cut_side[size_t(l[0])] != 0) h = &l;
      else if (o.is_vertex() && in1.count(o.index)) l1 = &l;
      else if (o.is_vertex() && in2.count(o.index)) l2 = &l;
    }
    if (!h || !l1 || !l2) return R::failure("four-cuboid: the core's loops are not the hub square, B1 and B2");
    const bool legs = options.construction == CuboidConstruction::PaperMaps;
    auto core = onCore(P.mesh, *h, *l1, *l2, options, legs);
    if (!core) return core;
    core.value.square_from_curvature = from_curvature;
    for (auto& p : core.value.nodes) p = to_original(pant, cut.value, int(pi), p);
    for (auto& a : core.value.arcs) a.curve = to_original(pant, cut.value, int(pi), a.curve);
    if (!legs) return core;
    // C inside the pant: the leg branches' maps U_T1, U_T2, U_1 give the other edges; Step 3
    // [B]: U_3 (P_3 = this core, hub square filled) the legs' branch arcs, U_2 the hub's.
    LegFeatureCurves L;
    auto cuboid = paperMapsLegs(pant, hub, b1, b2, std::move(core.value), options.strip_split, &L);
    if (!cuboid) return cuboid;
    const auto& dirs = options.branch_directions;
    auto p3 = cylinderBeyond(pant, closed[0], b1, b2, "3", false);
    if (!p3) return R::failure(p3.error);
    auto arms = legBranchArcs(pant, p3.value, b1, b2, cuboid.value, {dirs[0], dirs[1]});
    if (!arms) return R::failure(arms.error);
    auto p2 = cylinderBeyond(pant, L.w_s2, hub, b1, "2", false);
    if (!p2) return R::failure(p2.error);
    auto top = hubBranchArcs(pant, p2.value, hub, cuboid.value, {arms.value[0], arms.value[1]}, dirs[2]);
    if (!top) return R::failure(top.error);
    return R::success(withBranchArcs(std::move(cuboid.value), {arms.value[0], arms.value[1], top.value}));
  }
  return R::failure("four-cuboid: cutting along the hub square left no piece bounded by three loops");
}

}  // namespace isoquad
