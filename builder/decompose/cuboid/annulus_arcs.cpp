// Arcs across an annulus between given nodes: open it into the unit square, pair the nodes,
// pull the straight segments back (partial line inverse mapping).
#include "decompose/cuboid/annulus_arcs.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "surface/harmonic.h"
#include "surface/point_location.h"
#include "surface/square_map.h"
#include "surface/trace.h"

namespace isoquad {

namespace {

// The y coordinates (around the annulus) of the images of a rim point: one, or two for a
// point at the seam (y = 0 and y = 1). Found geometrically on the opened disk's rim edges
// x = rim, so a node given on the cylinder needs no map through the cut's refinement.
std::vector<double> rimImages(const TriMesh& disk, const std::vector<Eigen::Vector2d>& uv, const Vec3& p, double rim,
                              double tol) {
  std::vector<double> ys;
  for (auto h : disk.halfedges()) {
    if (!disk.is_boundary(h)) continue;
    const int a = disk.from_vertex_handle(h).idx(), b = disk.to_vertex_handle(h).idx();
    if (std::abs(uv[a].x() - rim) > 1e-9 || std::abs(uv[b].x() - rim) > 1e-9) continue;
    const Vec3 pa = disk.point(OpenMesh::VertexHandle(a)), pb = disk.point(OpenMesh::VertexHandle(b));
    const double l2 = (pb - pa).sqrnorm();
    const double t = l2 > 0 ? std::clamp((p - pa).dot(pb - pa) / l2, 0.0, 1.0) : 0.0;
    if ((pa + (pb - pa) * t - p).norm() > tol) continue;
    const double y = uv[a].y() + t * (uv[b].y() - uv[a].y());
    if (std::none_of(ys.begin(), ys.end(), [&](double o) { return std::abs(o - y) < 1e-9; })) ys.push_back(y);
  }
  std::sort(ys.begin(), ys.end());
  return ys;
}

// Points of the near rim halfway (by arc length) between consecutive near nodes: seeds away
// from the nodes, where the seam's gradient curve can start even if every node is a corner.
std::vector<SurfacePoint> rimMidpoints(const TriMesh& cyl, const std::vector<SurfacePoint>& near, double tol) {
  for (const auto& loop : boundary_loops(cyl)) {
    const size_t m = loop.size();
    auto at = [&](size_t i) { return cyl.point(OpenMesh::VertexHandle(loop[i % m])); };
    std::vector<double> cum(m + 1, 0.0);
    for (size_t i = 0; i < m; ++i) cum[i + 1] = cum[i] + (at(i + 1) - at(i)).norm();
    std::vector<double> s;
    for (const SurfacePoint& p : near) {
      const Vec3 x = position(cyl, p);
      double best = std::numeric_limits<double>::infinity(), where = 0;
      for (size_t i = 0; i < m; ++i) {
        const Vec3 a = at(i), d = at(i + 1) - a;
        const double t = d.sqrnorm() > 0 ? std::clamp((x - a).dot(d) / d.sqrnorm(), 0.0, 1.0) : 0.0;
        const double dist = (a + d * t - x).norm();
        if (dist < best) best = dist, where = cum[i] + t * (cum[i + 1] - cum[i]);
      }
      if (best > tol) break;
      s.push_back(where);
    }
    if (s.size() != near.size()) continue;
    std::sort(s.begin(), s.end());
    std::vector<SurfacePoint> out;
    for (size_t k = 0; k < s.size(); ++k) {
      const double b = k + 1 < s.size() ? s[k + 1] : s[0] + cum[m];
      const double mid = std::fmod(0.5 * (s[k] + b), cum[m]);
      size_t i = size_t(std::upper_bound(cum.begin(), cum.end(), mid) - cum.begin());
      i = std::min(std::max<size_t>(i, 1), m) - 1;
      const double len = cum[i + 1] - cum[i];
      const double t = len > 0 ? (mid - cum[i]) / len : 0.0;
      auto h = cyl.find_halfedge(OpenMesh::VertexHandle(loop[i]), OpenMesh::VertexHandle(loop[(i + 1) % m]));
      if (!h.is_valid()) continue;
      const auto e = cyl.edge_handle(h);
      out.push_back(canonical(cyl, SurfacePoint::on_edge(e, cyl.halfedge_handle(e, 0) == h ? t : 1 - t)));
    }
    return out;
  }
  return {};
}

struct Attempt {
  AnnulusArcs arcs;
  std::string error;  // empty: success
  bool seed_dependent = false;  // another seam may do (trace failed, map folded, seam or arcs crossed)
};

// The map collapses a fan of "ears" (triangles with all three corners on the boundary, as in
// the wedge at a ring end) onto the rim, so the straight segment from a node at the fan's tip
// pulls back to a point `end` across the fan. Returns the lead-in from the node to `end`: the
// straight 3D ray from the node towards `end` across the fan, up to the first point sharing a
// face with `end` (the old gradient arcs crossed such corners the same way); empty if none.
std::vector<SurfacePoint> leadIn(const TriMesh& cyl, const SurfacePoint& node, const SurfacePoint& end) {
  TraceOptions straight;
  straight.max_steps = 256;
  straight.stop_at_boundary = false;
  const Vec3 d = position(cyl, end) - position(cyl, node);
  auto ray = trace_field(cyl, std::vector<Vec3>(cyl.n_faces(), d), node, straight);
  if (!ray) return {};
  const auto& pts = ray.value.curve.points;
  for (size_t k = 1; k < pts.size(); ++k)
    if (common_face(cyl, pts[k], end).is_valid()) return std::vector<SurfacePoint>(pts.begin(), pts.begin() + long(k) + 1);
  return {};
}

// Returns the straight run from a corner node (a rim vertex whose interior angle is below
// 150°, as at a ring end), about two edge lengths long and never touching the rim again,
// starting with the node; empty for other nodes. Its direction turns from the rim's forward
// direction towards its backward one by the fraction `t` of the wedge (0.5: the bisector).
// There the straight segment of the square map would leave the corner at whatever angle the
// discrete map squeezes the wedge to (poor quads); the gradient arcs started the same way.
std::vector<SurfacePoint> cornerRun(const TriMesh& cyl, const SurfacePoint& node, double t) {
  if (!node.is_vertex()) return {};
  const OpenMesh::VertexHandle vh(node.index);
  if (!cyl.is_boundary(vh)) return {};
  const Vec3 p = cyl.point(vh);
  double wedge = 0, edge = 0;
  int edges = 0;
  OpenMesh::HalfedgeHandle out_b;
  for (auto hh : cyl.voh_range(vh)) {
    edge += cyl.calc_edge_length(hh), ++edges;
    if (cyl.is_boundary(hh)) out_b = hh;
    if (cyl.face_handle(hh).is_valid()) {
      const Vec3 a = cyl.point(cyl.to_vertex_handle(hh)) - p, b = cyl.point(cyl.to_vertex_handle(cyl.next_halfedge_handle(hh))) - p;
      wedge += std::acos(std::clamp(a.dot(b) / (a.norm() * b.norm()), -1.0, 1.0));
    }
  }
  if (!out_b.is_valid() || !(wedge < 150.0 * M_PI / 180.0)) return {};
  const double run = 2.0 * edge / std::max(edges, 1);
  // Each rim direction towards the first rim vertex at least `run` away (the immediate
  // neighbours can be a sliver's width away where a curve was inserted).
  auto away = [&](bool forward) {
    OpenMesh::HalfedgeHandle h = forward ? out_b : cyl.prev_halfedge_handle(out_b);
    for (int k = 0; k < 64; ++k) {
      const Vec3 q = cyl.point(forward ? cyl.to_vertex_handle(h) : cyl.from_vertex_handle(h));
      if ((q - p).norm() >= run) return Vec3((q - p).normalized());
      h = forward ? cyl.next_halfedge_handle(h) : cyl.prev_halfedge_handle(h);
    }
    return Vec3(0, 0, 0);
  };
  const Vec3 f = away(true), g = away(false);
  const double w = std::acos(std::clamp(f.dot(g), -1.0, 1.0));
  if (!(w > 1e-3)) return {};
  const Vec3 d = f * (std::sin((1 - t) * w) / std::sin(w)) + g * (std::sin(t * w) / std::sin(w));
  if (!(d.norm() > 1e-9)) return {};
  TraceOptions straight;
  straight.max_steps = 256;
  straight.stop_at_boundary = false;
  auto ray = trace_field(cyl, std::vector<Vec3>(cyl.n_faces(), d), node, straight);
  if (!ray) return {};
  const auto& pts = ray.value.curve.points;
  std::vector<SurfacePoint> out{node};
  for (size_t k = 1; k < pts.size(); ++k) {
    const SurfacePoint& q = pts[k];
    if ((q.is_vertex() && cyl.is_boundary(OpenMesh::VertexHandle(q.index))) ||
        (q.is_edge() && cyl.is_boundary(OpenMesh::EdgeHandle(q.index))))
      break;
    out.push_back(q);
    if ((position(cyl, q) - p).norm() >= run) break;
  }
  return out.size() > 1 ? out : std::vector<SurfacePoint>{};
}

// Returns true after replacing the first `fraction` (by 3D length) of `arc` by the straight 3D
// ray from its start towards the point there (up to the first point sharing a face with it);
// false, arc unchanged, if that stretch is not flat, or the ray touches the rim again or
// misses. For arcs from corner nodes: near a corner the input's few large triangles (CAD
// fans) give the map a strongly varying affine
// piece per triangle, so a straight uv segment pulls back zigzagging at their vertices
// (±15-30° on the plate's box corners: its worst quads, SJ 0.12; on a coarse triangulation
// all along the arc). A fraction of 1 makes the whole arc the straight 3D segment.
bool chordStart(const TriMesh& cyl, SurfaceCurve& arc, double fraction) {
  const auto& pts = arc.points;
  std::vector<double> cum{0.0};
  for (size_t k = 1; k < pts.size(); ++k) cum.push_back(cum.back() + (position(cyl, pts[k]) - position(cyl, pts[k - 1])).norm());
  if (pts.size() < 3 || !(cum.back() > 0)) return false;
  size_t q = 1;
  while (q + 1 < pts.size() && cum[q] < fraction * cum.back()) ++q;
  // Only on a flat stretch (a CAD face's plane: normals within ~5°): a straight 3D ray on a
  // curved one leaves the map's curve (the smooth genus-2 fell from SJ 0.3 to 0.13).
  Vec3 n0(0, 0, 0);
  for (size_t k = 0; k <= q; ++k)
    for (auto f : incident_faces(cyl, pts[k])) {
      const Vec3 n = cyl.calc_face_normal(f);
      if (n0.sqrnorm() == 0) n0 = n;
      if (n.dot(n0) < std::cos(5.0 * M_PI / 180)) return false;
    }
  TraceOptions straight;
  straight.max_steps = 256;
  straight.stop_at_boundary = false;
  const Vec3 d = position(cyl, pts[q]) - position(cyl, pts[0]);
  auto ray = trace_field(cyl, std::vector<Vec3>(cyl.n_faces(), d), pts[0], straight);
  if (!ray) return false;
  const auto& r = ray.value.curve.points;
  auto onRim = [&](const SurfacePoint& x) {
    return (x.is_vertex() && cyl.is_boundary(OpenMesh::VertexHandle(x.index))) || (x.is_edge() && cyl.is_boundary(OpenMesh::EdgeHandle(x.index)));
  };
  for (size_t k = 1; k < r.size(); ++k) {
    if (onRim(r[k])) return false;
    if (!common_face(cyl, r[k], pts[q]).is_valid()) continue;
    // The ray's last point dropped where it is the arc's point itself (no zero-length piece):
    // the same point up to round-off, 1e-12 of the arc's length.
    const bool same = (position(cyl, r[k]) - position(cyl, pts[q])).norm() <= 1e-12 * cum.back() && k > 1 &&
                      common_face(cyl, r[k - 1], pts[q]).is_valid();
    std::vector<SurfacePoint> out(r.begin(), r.begin() + long(same ? k : k + 1));
    out.insert(out.end(), pts.begin() + long(q), pts.end());
    arc.points = std::move(out);
    return true;
  }
  return false;
}

// Returns the uv image of a cylinder point `q` off the seam under the opened annulus map; false if not found.
bool imageOf(const TriMesh& cyl, const AnnulusMap& am, const SurfacePoint& q, Eigen::Vector2d& uv) {
  const Patch& P = am.cut.patches[0];
  const Vec3 x = position(cyl, q);
  std::vector<int> origin;
  for (auto f : incident_faces(cyl, q)) origin.push_back(f.idx());
  for (auto f : P.mesh.faces()) {
    const int of = am.cut.refined.face_origin[size_t(P.face_refined[size_t(f.idx())])];
    if (std::find(origin.begin(), origin.end(), of) == origin.end()) continue;
    auto c = face_corners(P.mesh, f);
    const Vec3 a = P.mesh.point(c[0]), e1 = P.mesh.point(c[1]) - a, e2 = P.mesh.point(c[2]) - a, r = x - a;
    // Barycentrics of x in the triangle's plane (least squares).
    const double d11 = e1.dot(e1), d12 = e1.dot(e2), d22 = e2.dot(e2), r1 = r.dot(e1), r2 = r.dot(e2);
    const double den = d11 * d22 - d12 * d12;
    if (!(den > 0)) continue;
    const double u = (d22 * r1 - d12 * r2) / den, v = (d11 * r2 - d12 * r1) / den;
    if (u < -1e-9 || v < -1e-9 || u + v > 1 + 1e-9) continue;
    if ((a + e1 * u + e2 * v - x).norm() > 1e-6 * std::sqrt(d11 + d22)) continue;
    uv = (1 - u - v) * am.map.uv[size_t(c[0].idx())] + u * am.map.uv[size_t(c[1].idx())] + v * am.map.uv[size_t(c[2].idx())];
    return true;
  }
  return false;
}

// One period of the opened annulus up, none, down: its cover's copies of a segment.
constexpr double kShifts[] = {-1.0, 0.0, 1.0};

// Returns true if the open segments p0-p1 and q0-q1 cross.
bool segmentsCross(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, const Eigen::Vector2d& q0, const Eigen::Vector2d& q1) {
  auto side = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
    return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  };
  return side(p0, p1, q0) * side(p0, p1, q1) < 0 && side(q0, q1, p0) * side(q0, q1, p1) < 0;
}

// One try with the seam from `seed`; `straight`: far is ignored, each arc runs across at its near node's height.
Attempt attempt(const TriMesh& cyl, const std::vector<SurfacePoint>& near, const std::vector<SurfacePoint>& far,
                const SurfacePoint& seed, const std::string& seed_name, const std::vector<std::string>& nn,
                const std::vector<std::string>& fn, double tol, bool straight, bool in_order,
                const std::vector<bool>& straight_from) {
  Attempt out;
  auto am = map_annulus(cyl, seed);
  out.seed_dependent = true;  // the seam (a gradient curve from the seed) may fail from a corner: try another seed
  if (!am) return out.error = "opening the annulus at " + seed_name + ": " + am.error, out;
  out.seed_dependent = false;
  const TriMesh& disk = am.value.cut.patches[0].mesh;
  const auto& uv = am.value.map.uv;
  // A triangle with all three corners on the boundary (an ear, e.g. at a ring end's corner)
  // has zero uv area by construction and covers nothing; any other flip is a failed map (as
  // in param/layout_embedding.cpp).
  size_t flips = 0;
  for (int f : am.value.map.flipped) {
    auto c = face_corners(disk, OpenMesh::FaceHandle(f));
    const Eigen::Vector2d e1 = uv[c[1].idx()] - uv[c[0].idx()], e2 = uv[c[2].idx()] - uv[c[0].idx()];
    const bool ear = std::abs(e1.x() * e2.y() - e1.y() * e2.x()) < 1e-14 && disk.is_boundary(c[0]) && disk.is_boundary(c[1]) &&
                     disk.is_boundary(c[2]);
    flips += !ear;
  }
  if (flips > 0) {
    out.seed_dependent = true;
    return out.error = "the annulus' square map (opened at " + seed_name + ") has " + std::to_string(flips) + " flipped triangles", out;
  }
  const size_t n = near.size();
  std::vector<std::vector<double>> yn(n), yf(n);
  for (size_t i = 0; i < n; ++i) {
    yn[i] = rimImages(disk, uv, position(cyl, near[i]), 0.0, tol);
    if (yn[i].empty()) return out.error = nn[i] + " is not on the rim of " + seed_name, out;
    yf[i] = straight ? yn[i] : rimImages(disk, uv, position(cyl, far[i]), 1.0, tol);
    if (yf[i].empty()) return out.error = fn[i] + " is not on the rim opposite " + seed_name, out;
  }
  // Loop order = order of y. In the strip's cover (period 1 in y) the far images of the
  // sorted far nodes, continued past the period, are an increasing sequence; the pairing is
  // the cyclic shift k of it, moved by whole periods m, of least total twist. Both ends
  // then increase together, so the straight segments never cross in the cover; a segment
  // whose far end leaves [0, 1] crosses the seam (pull() splits it there).
  std::vector<int> on(n), of(n);
  std::iota(on.begin(), on.end(), 0);
  std::iota(of.begin(), of.end(), 0);
  std::sort(on.begin(), on.end(), [&](int a, int b) { return yn[a][0] < yn[b][0]; });
  std::sort(of.begin(), of.end(), [&](int a, int b) { return yf[a][0] < yf[b][0]; });
  auto farUp = [&](size_t i, size_t k, int m) { return yf[of[(i + k) % n]][0] + double((i + k) / n) + m; };
  size_t best = 0;
  int best_m = 0;
  double best_total = std::numeric_limits<double>::infinity();
  size_t k_given = 0;  // in_order: the shift that pairs far i with near i
  if (in_order && !straight) {
    while (k_given < n && of[k_given] != on[0]) ++k_given;
    for (size_t i = 0; i < n; ++i)
      if (of[(i + k_given) % n] != on[i])
        return out.error = "the far nodes are not in the near nodes' order round the annulus (" + fn[of[(i + k_given) % n]] +
                           " comes where " + fn[on[i]] + " should)", out;
  }
  for (size_t k = 0; k < n; ++k)
    for (int m = -2; m <= 1; ++m) {
      if (in_order && !straight && k != k_given) continue;
      double total = 0;
      for (size_t i = 0; i < n; ++i) total += std::abs(farUp(i, k, m) - yn[on[i]][0]);
      if (total < best_total - 1e-12) best_total = total, best = k, best_m = m;
    }
  out.arcs.partner.assign(n, -1);
  std::vector<Eigen::Vector2d> a(n), b(n);
  for (size_t i = 0; i < n; ++i) {
    const int p = on[i];
    out.arcs.partner[p] = of[(i + best) % n];
    a[p] = {0.0, yn[p][0]};
    b[p] = {1.0, farUp(i, best, best_m)};
  }
  // Two straight segments from x = 0 to x = 1 cross iff their end orders differ, in the cover:
  // compare each with the other's copies one period up and down.
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j)
      for (double k : kShifts)
        if ((a[i].y() - a[j].y() - k) * (b[i].y() - b[j].y() - k) <= 0) {
          out.seed_dependent = true;
          return out.error = "the arcs from " + nn[i] + " and " + nn[j] + " would cross (to " + fn[out.arcs.partner[i]] +
                             " and " + fn[out.arcs.partner[j]] + ")", out;
        }
  // Corner nodes start with their bisector run; the segment then starts at the run's end.
  // (A run at the segment's uv angle scaled to the wedge instead moved the T-shape's SJ min
  // from 0.66 to 0.63; on the plate's flat faces chordStart below replaces these arcs anyway.)
  std::vector<std::vector<SurfacePoint>> runs(n);
  std::vector<Eigen::Vector2d> start = a;
  for (size_t i = 0; i < n; ++i) {
    runs[i] = cornerRun(cyl, near[i], 0.5);
    if (!runs[i].empty() && !imageOf(cyl, am.value, runs[i].back(), start[i])) runs[i].clear();
  }
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j)
      if (i != j && !runs[i].empty() &&
          std::any_of(std::begin(kShifts), std::end(kShifts), [&](double k) {
            const Eigen::Vector2d up(0.0, k);
            return segmentsCross(start[i], b[i], start[j] + up, b[j] + up);
          })) {
        out.seed_dependent = true;
        return out.error = "the arc from " + nn[i] + " (after its corner run) would cross the arc from " + nn[j], out;
      }
  UvLocator loc(disk, uv);
  // The pull-back of one segment inside the square, as a curve on the cylinder.
  auto piece = [&](const Eigen::Vector2d& p0, const Eigen::Vector2d& p1) {
    auto c = loc.inverse_segment(p0, p1);
    // A segment through a uv vertex within round-off can lose a crossing; the same segment
    // moved by a hair along the sides its ends lie on misses the vertex (rim ends are
    // re-attached below, seam ends joined by position).
    auto nudge = [](Eigen::Vector2d q, double hair) {
      const bool seam = q.y() <= 1e-12 || q.y() >= 1 - 1e-12;
      double& c = seam ? q.x() : q.y();
      c += c + hair < 0 || c + hair > 1 ? -hair : hair;
      return q;
    };
    for (double hair : {1e-6, -1e-6, 1e-5, -1e-5}) {
      if (c) break;
      if (auto retry = loc.inverse_segment(nudge(p0, hair), nudge(p1, hair))) c = retry;
    }
    if (c) c.value = to_original(cyl, am.value.cut, 0, c.value);
    return c;
  };
  // The pull-back of the segment from uv point a_i to b[i] (in the cover): split where it
  // crosses the seam (y an integer), each piece moved into the square and pulled back, the
  // pieces joined at the seam's two copies of one point.
  auto pull = [&](const Eigen::Vector2d& a_i, size_t i) {
    const Eigen::Vector2d& e = b[i];
    std::vector<double> cuts{0.0};
    const double lo = std::min(a_i.y(), e.y()), hi = std::max(a_i.y(), e.y());
    for (double y = std::floor(lo) + 1; y < hi - 1e-12; y += 1)
      if (y > lo + 1e-12) cuts.push_back((y - a_i.y()) / (e.y() - a_i.y()));
    cuts.push_back(1.0);
    std::sort(cuts.begin(), cuts.end());
    Result<SurfaceCurve> arc = Result<SurfaceCurve>::failure("empty segment");
    for (size_t c = 0; c + 1 < cuts.size(); ++c) {
      Eigen::Vector2d p0 = a_i + cuts[c] * (e - a_i), p1 = a_i + cuts[c + 1] * (e - a_i);
      const double period = std::floor(0.5 * (p0.y() + p1.y()));
      p0.y() -= period, p1.y() -= period;
      auto part = piece(p0, p1);
      if (!part) return part;
      if (c == 0) {
        arc = std::move(part);
        continue;
      }
      auto& p = arc.value.points;
      const auto& q = part.value.points;
      // The two copies of the seam point, up to a retry's hair (~1e-6 in uv).
      const bool same = (position(cyl, p.back()) - position(cyl, q.front())).norm() <= 100 * tol;
      if (!same && !common_face(cyl, p.back(), q.front()).is_valid())
        return Result<SurfaceCurve>::failure("the pieces of the arc across the seam do not meet");
      p.insert(p.end(), q.begin() + (same ? 1 : 0), q.end());
    }
    return arc;
  };
  for (size_t i = 0; i < n; ++i) {
    auto c = Result<SurfaceCurve>::failure("no run");
    if (!runs[i].empty()) {  // the run, then the segment from the run's end
      c = pull(start[i], i);
      if (c && common_face(cyl, c.value.points.size() > 1 ? c.value.points[1] : c.value.points[0], runs[i].back()).is_valid()) {
        c.value.points.front() = runs[i].back();
        c.value.points.insert(c.value.points.begin(), runs[i].begin(), runs[i].end() - 1);
      } else {
        c.error = "no run";  // the run's end and the segment do not join: the plain segment
      }
    }
    if (!c) c = pull(a[i], i);
    if (!c) return out.error = "arc from " + nn[i] + ": " + c.error, out;
    SurfaceCurve arc = std::move(c.value);
    if (straight) {  // its end on the far rim is the far node
      arc.points.back() = canonical(cyl, arc.points.back());
    }
    const SurfacePoint& to = straight ? arc.points.back() : far[out.arcs.partner[i]];
    // Usually the pulled-back end is the node up to round-off; next to collapsed ears the arc
    // runs from the node across them first (leadIn).
    auto attach = [&](SurfacePoint& end, const SurfacePoint& node, bool front) {
      if ((position(cyl, end) - position(cyl, node)).norm() <= tol) return end = canonical(cyl, node), true;
      // A hair off the node (a retried segment): the node replaces the end if it shares a face
      // with the next point; a lead-in along the rim would cut off a sliver patch.
      const SurfacePoint& next = arc.points.size() > 2 ? (front ? arc.points[1] : arc.points[arc.points.size() - 2]) : node;
      if (common_face(cyl, next, node).is_valid()) return end = canonical(cyl, node), true;
      const bool on_rim = end.is_vertex() ? cyl.is_boundary(OpenMesh::VertexHandle(end.index))
                                          : end.is_edge() && cyl.is_boundary(OpenMesh::EdgeHandle(end.index));
      std::vector<SurfacePoint> lead;
      if (!on_rim && common_face(cyl, end, node).is_valid()) lead = {node};
      else if (!on_rim) lead = leadIn(cyl, node, end);
      if (lead.empty()) return false;
      lead.front() = canonical(cyl, node);
      if (front) {
        arc.points.insert(arc.points.begin(), lead.begin(), lead.end());
      } else {
        arc.points.insert(arc.points.end(), lead.rbegin(), lead.rend());
      }
      return true;
    };
    if (!attach(arc.points.front(), near[i], true))
      return out.error = "the arc from " + nn[i] + " does not start at it (the map's image of it lies elsewhere)", out;
    if (!straight && !attach(arc.points.back(), to, false))
      return out.error = "the arc from " + nn[i] + " does not end at " + fn[out.arcs.partner[i]], out;
    out.arcs.arcs.push_back(std::move(arc));
  }
  // Corner nodes allowed by `straight_from` on a flat stretch: the whole arc straight in 3D
  // (chordStart), kept only if its uv image crosses no other arc's segment or chord (in the
  // cover). Not everywhere: on the casting's bolt-hole sectors straight arcs lowered SJ min
  // from 0.52 to 0.36. A third of it straight
  // (then the map's curve) left the coarse plate's zigzags farther out: SJ min 0.001-0.24 on
  // its worst instances; the whole arc: 0.315-0.40 (full plate 0.321-0.40).
  std::vector<std::vector<Eigen::Vector2d>> chord_uv(n);
  for (size_t i = 0; i < n; ++i) {
    if (runs[i].empty() || !(i < straight_from.size() && straight_from[i])) continue;
    SurfaceCurve c = out.arcs.arcs[i];
    if (!chordStart(cyl, c, 1.0)) continue;
    std::vector<Eigen::Vector2d> poly{a[i]};
    bool mapped = true;
    for (size_t k = 1; k < c.points.size() && mapped; ++k) {
      Eigen::Vector2d x;
      mapped = imageOf(cyl, am.value, c.points[k], x);
      x.y() -= std::round(x.y() - poly.back().y());
      poly.push_back(x);
    }
    if (!mapped) continue;
    bool crosses = false;
    for (size_t j = 0; j < n && !crosses; ++j) {
      if (j == i) continue;
      std::vector<Eigen::Vector2d> other = chord_uv[j];
      if (other.empty()) other = {start[j], b[j]};
      else other.push_back(b[j]);
      for (double k : kShifts)
        for (size_t u = 0; u + 1 < poly.size() && !crosses; ++u)
          for (size_t v = 0; v + 1 < other.size() && !crosses; ++v)
            crosses = segmentsCross(poly[u], poly[u + 1], other[v] + Eigen::Vector2d(0, k), other[v + 1] + Eigen::Vector2d(0, k));
    }
    if (crosses) continue;
    chord_uv[i] = std::move(poly);
    out.arcs.arcs[i] = std::move(c);
  }
  return out;
}

}  // namespace

Result<std::vector<SurfacePoint>> oppositeRimPoints(const TriMesh& cylinder, const std::vector<SurfacePoint>& near) {
  AnnulusArcsOptions o;
  o.straight_across = true;
  auto arcs = annulusArcs(cylinder, near, {}, o);
  if (!arcs) return Result<std::vector<SurfacePoint>>::failure(arcs.error);
  std::vector<SurfacePoint> far;
  for (const SurfaceCurve& c : arcs.value.arcs) far.push_back(c.points.back());
  return Result<std::vector<SurfacePoint>>::success(std::move(far));
}

Result<AnnulusArcs> annulusArcs(const TriMesh& cylinder, const std::vector<SurfacePoint>& near,
                                const std::vector<SurfacePoint>& far, const AnnulusArcsOptions& options) {
  using R = Result<AnnulusArcs>;
  const bool straight = options.straight_across;
  if (straight && !far.empty()) return R::failure("straight-across arcs take no far nodes");
  if (near.empty() || (!straight && near.size() != far.size()))
    return R::failure("annulus arcs need equal, non-zero node counts on both loops (" + std::to_string(near.size()) + " and " +
                      std::to_string(far.size()) + ")");
  const size_t n = near.size();
  auto names = [](const std::vector<std::string>& given, size_t count, const char* what) {
    if (given.size() == count) return given;
    std::vector<std::string> out;
    for (size_t i = 0; i < count; ++i) out.push_back(std::string(what) + " " + std::to_string(i));
    return out;
  };
  const auto nn = names(options.near_names, n, "near node"), fn = names(options.far_names, n, "far node");
  for (size_t i = 0; i < n; ++i) {
    if (!is_valid(cylinder, near[i])) return R::failure(nn[i] + " is not a point of the annulus mesh");
    if (!straight && !is_valid(cylinder, far[i])) return R::failure(fn[i] + " is not a point of the annulus mesh");
  }
  if (options.seed >= int(n)) return R::failure("seed " + std::to_string(options.seed) + " names no near node");
  const double tol = 1e-7 * boundingBoxDiagonal(cylinder);
  std::vector<std::pair<SurfacePoint, std::string>> seeds;
  if (options.seed >= 0) {
    seeds.emplace_back(near[size_t(options.seed)], nn[size_t(options.seed)]);
  } else {
    for (size_t i = 0; i < n; ++i) seeds.emplace_back(near[i], nn[i]);
    auto mids = rimMidpoints(cylinder, near, tol);
    for (size_t k = 0; k < mids.size(); ++k) seeds.emplace_back(mids[k], "rim point " + std::to_string(k) + " between near nodes");
  }
  std::string first;
  for (auto& [seed, name] : seeds) {
    Attempt a = attempt(cylinder, near, far, seed, name, nn, fn, tol, straight, options.pair_in_order, options.straight_from);
    if (a.error.empty()) return R::success(std::move(a.arcs));
    if (first.empty()) first = a.error;
    if (!a.seed_dependent) break;
  }
  return R::failure(seeds.size() > 1 ? first + " (and from every other seed tried)" : first);
}

}  // namespace isoquad
