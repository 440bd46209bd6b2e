// A feature region cut into a disk along paths between its loops, mapped onto the unit circle.
#include "transport/region_chart.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <unordered_set>

#include <Eigen/Dense>

#include "surface/cut.h"
#include "surface/harmonic.h"
#include "surface/square_map.h"
#include "transport/geodesic_path.h"

namespace isoquad::transport {

using OpenMesh::FaceHandle;
using OpenMesh::VertexHandle;

namespace {

// Shortest edge path in region r's patch from any of `sources` to any of `targets` (patch
// vertices). It runs through interior vertices only: a boundary vertex is a start or an end,
// never passed, and no step runs along a boundary edge (that is a loop, not a cut).
std::vector<int> dijkstra(const TriMesh& P, const std::vector<int>& sources, const std::unordered_set<int>& targets,
                          const std::unordered_set<int>& blocked) {
  const size_t n = P.n_vertices();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int> prev(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (int v : sources)
    if (!blocked.count(v)) dist[size_t(v)] = 0, queue.push({0.0, v});
  while (!queue.empty()) {
    auto [d, u] = queue.top();
    queue.pop();
    if (d > dist[size_t(u)]) continue;
    if (targets.count(u)) {
      std::vector<int> path{u};
      while (prev[size_t(path.back())] >= 0) path.push_back(prev[size_t(path.back())]);
      std::reverse(path.begin(), path.end());
      return path;
    }
    const VertexHandle vu(u);
    if (P.is_boundary(vu) && prev[size_t(u)] >= 0) continue;  // reached a loop that is not a target
    for (auto h : P.voh_range(vu)) {
      const int w = P.to_vertex_handle(h).idx();
      if (blocked.count(w) || P.is_boundary(P.edge_handle(h))) continue;
      if (P.is_boundary(P.to_vertex_handle(h)) && !targets.count(w)) continue;
      const double nd = d + P.calc_edge_length(h);
      if (nd < dist[size_t(w)]) dist[size_t(w)] = nd, prev[size_t(w)] = u, queue.push({nd, w});
    }
  }
  return {};
}

// Patch vertices that earlier cut curves pass through or beside (both ends of a crossed edge).
std::unordered_set<int> takenVertices(const TriMesh& P, const std::vector<CutPath>& paths) {
  std::unordered_set<int> out;
  for (const CutPath& p : paths)
    for (const SurfacePoint& q : p.curve.points) {
      if (q.is_vertex()) out.insert(q.index);
      else if (q.is_edge())
        for (int k = 0; k < 2; ++k) out.insert(P.to_vertex_handle(P.halfedge_handle(OpenMesh::EdgeHandle(q.index), k)).idx());
    }
  return out;
}

// Whether c runs through the patch's interior: no point after the first and before the last on
// the boundary (a loop).
bool throughInterior(const TriMesh& P, const SurfaceCurve& c) {
  if (c.points.size() < 2) return false;
  for (size_t i = 1; i + 1 < c.points.size(); ++i) {
    const SurfacePoint& q = c.points[i];
    if (q.is_vertex() && P.is_boundary(OpenMesh::VertexHandle(q.index))) return false;
    if (q.is_edge() && P.is_boundary(OpenMesh::EdgeHandle(q.index))) return false;
  }
  return true;
}

const TriMesh& patchMesh(const RegionSet& s, int region) {
  return s.split.cut.patches[size_t(s.split.regions[size_t(region)].patch)].mesh;
}

double wrap(double x, double period) {
  x = std::fmod(x, period);
  if (x <= -period / 2) x += period;
  if (x > period / 2) x -= period;
  return x;
}

}  // namespace

Result<std::vector<CutPath>> referenceCutEnds(const RegionSet& s, int region) {
  using R = Result<std::vector<CutPath>>;
  const RegionInfo& r = s.regions[size_t(region)];
  const TriMesh& P = patchMesh(s, region);
  std::vector<CutPath> paths;
  if (r.loops.size() < 2) return R::success(paths);
  // The root is the longest loop (an outer rim); each further loop joins at the end of the
  // shortest edge path from the loops already joined.
  size_t root = 0;
  for (size_t i = 1; i < r.loops.size(); ++i)
    if (s.params[size_t(r.loops[i])].length > s.params[size_t(r.loops[root])].length) root = i;
  std::vector<char> joined(r.loops.size(), 0);
  joined[root] = 1;
  for (size_t step = 1; step < r.loops.size(); ++step) {
    std::vector<int> sources;
    std::unordered_set<int> targets;
    for (size_t i = 0; i < r.loops.size(); ++i)
      for (int v : s.params[size_t(r.loops[i])].vertices)
        (joined[i] ? sources.push_back(r.patch_vertex.at(v)) : void(targets.insert(r.patch_vertex.at(v))));
    auto path = dijkstra(P, sources, targets, takenVertices(P, paths));
    if (path.size() < 2) return R::failure(r.name + ": no cut path joins its loops through the region's interior");
    CutPath c;
    c.start = vertexOriginal(s, region, path.front()), c.end = vertexOriginal(s, region, path.back());
    c.curve = curve_from_vertices(path, false);
    for (size_t i = 0; i < r.loops.size(); ++i) {
      const auto& at = s.params[size_t(r.loops[i])].at;
      if (joined[i] && at.count(c.start)) c.from = r.loops[i];
      if (!joined[i] && at.count(c.end)) c.to = r.loops[i], joined[i] = 1;
    }
    paths.push_back(std::move(c));
  }
  return R::success(std::move(paths));
}

namespace {

// Region r cut along `paths` into a disk, with its boundary places; error when the cut does
// not give one disk.
Result<RegionChart> cutRegion(const TriMesh& mesh, const RegionSet& s, int region, const std::vector<CutPath>& paths) {
  using R = Result<RegionChart>;
  const RegionInfo& r = s.regions[size_t(region)];
  const TriMesh& P = patchMesh(s, region);
  std::vector<SurfaceCurve> curves;
  for (const CutPath& p : paths) curves.push_back(p.curve);
  auto cut = cut_along(P, curves);
  if (!cut) return R::failure(r.name + ": cutting along its paths: " + cut.error);
  if (cut.value.patches.size() != 1) return R::failure(r.name + ": the cut paths do not open it into one disk");
  const Patch& D = cut.value.patches[0];
  const RefinedMesh& refined = cut.value.refined;
  RegionChart c;
  c.disk = std::make_unique<TriMesh>(D.mesh);
  // A point of the patch as a point of the original mesh.
  auto original = [&](const SurfacePoint& q) -> SurfacePoint {
    if (q.is_vertex()) return SurfacePoint::at_vertex(OpenMesh::VertexHandle(vertexOriginal(s, region, q.index)));
    if (q.is_edge()) {
      const auto h = P.halfedge_handle(OpenMesh::EdgeHandle(q.index), 0);
      const auto oh = mesh.find_halfedge(OpenMesh::VertexHandle(vertexOriginal(s, region, P.from_vertex_handle(h).idx())),
                                         OpenMesh::VertexHandle(vertexOriginal(s, region, P.to_vertex_handle(h).idx())));
      const auto e = mesh.edge_handle(oh);
      return SurfacePoint::on_edge(e, mesh.halfedge_handle(e, 0) == oh ? q.t : 1 - q.t);
    }
    const int of = faceOriginal(s, region, q.index);
    std::array<double, 3> b{0, 0, 0};
    const auto pc = face_corners(P, FaceHandle(q.index));
    const auto oc = face_corners(mesh, FaceHandle(of));
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        if (oc[size_t(j)].idx() == vertexOriginal(s, region, pc[size_t(k)].idx())) b[size_t(j)] = q.bary[size_t(k)];
    return SurfacePoint::in_face(FaceHandle(of), b);
  };
  for (size_t v = 0; v < D.mesh.n_vertices(); ++v) c.vertex_original.push_back(original(refined.vertex_origin[size_t(D.vertex_refined[v])]));
  c.disk_faces.assign(mesh.n_faces(), {});
  for (size_t f = 0; f < D.mesh.n_faces(); ++f) {
    const int of = faceOriginal(s, region, refined.face_origin[size_t(D.face_refined[f])]);
    c.face_original.push_back(of);
    c.disk_faces[size_t(of)].push_back(int(f));
    // Each corner of a disk face lies on the original face it came from.
    std::array<std::array<double, 3>, 3> cb;
    const auto dc = face_corners(*c.disk, FaceHandle(int(f)));
    for (int k = 0; k < 3; ++k)
      if (!barycentric_in_face(mesh, c.vertex_original[size_t(dc[size_t(k)].idx())], FaceHandle(of), cb[size_t(k)]))
        return R::failure(r.name + ": a piece of face " + std::to_string(of) + " lost its place in the cut");
    c.corner_bary.push_back(cb);
  }
  auto loops = boundary_loops(*c.disk);
  const long chi = long(c.disk->n_vertices()) - long(c.disk->n_edges()) + long(c.disk->n_faces());
  if (loops.size() != 1 || chi != 1) return R::failure(r.name + ": cut along its paths it is not a disk (genus > 0 is not handled)");
  c.boundary.assign(loops[0].rbegin(), loops[0].rend());  // boundary halfedges run clockwise
  // Path points by refined vertex (curve_vertices), with their fraction of the path's length.
  std::vector<std::unordered_map<int, int>> path_at(paths.size());
  std::vector<std::vector<double>> path_f(paths.size());
  for (size_t m = 0; m < paths.size(); ++m) {
    const auto& ids = refined.curve_vertices[m];
    double len = 0;
    for (size_t j = 0; j < ids.size(); ++j) {
      path_at[m][ids[j]] = int(j);
      if (j) len += (refined.mesh.point(VertexHandle(ids[j])) - refined.mesh.point(VertexHandle(ids[j - 1]))).norm();
      path_f[m].push_back(len);
    }
    for (double& f : path_f[m]) f = len > 0 ? f / len : 0;
  }
  auto pathEdge = [&](int a, int b, int& m, int& dir) {
    for (size_t k = 0; k < paths.size(); ++k) {
      auto ia = path_at[k].find(a), ib = path_at[k].find(b);
      if (ia == path_at[k].end() || ib == path_at[k].end()) continue;
      if (ib->second == ia->second + 1) return m = int(k), dir = 1, true;
      if (ia->second == ib->second + 1) return m = int(k), dir = -1, true;
    }
    return false;
  };
  const size_t n = c.boundary.size();
  c.place.resize(n);
  auto refinedOf = [&](size_t i) { return D.vertex_refined[size_t(c.boundary[i % n])]; };
  for (size_t i = 0; i < n; ++i) {
    const int o = refinedOf(i), next = refinedOf(i + 1), prev = refinedOf(i + n - 1);
    BoundaryPlace& p = c.place[i];
    int m = -1, dir = 0;
    if (pathEdge(o, next, m, dir) || pathEdge(prev, o, m, dir)) p.path = m, p.dir = dir, p.f = path_f[size_t(m)][size_t(path_at[size_t(m)][o])];
    const SurfacePoint& op = c.vertex_original[size_t(c.boundary[i])];
    for (int k = 0; k < int(r.loops.size()) && op.is_vertex(); ++k) {
      const LoopParam& L = s.params[size_t(r.loops[size_t(k)])];
      if (auto it = L.at.find(op.index); it != L.at.end()) {
        p.loop = r.loops[size_t(k)], p.s = L.s[size_t(it->second)], p.length = L.length;
        break;
      }
    }
    if (p.path < 0 && p.loop < 0) return R::failure(r.name + ": a boundary vertex of its disk lies on no loop and no cut path");
  }
  return R::success(std::move(c));
}

}  // namespace

Result<RegionChart> chartBetween(const TriMesh& mesh, const RegionSet& s, int region, const std::vector<CutPath>& ends) {
  using R = Result<RegionChart>;
  const RegionInfo& r = s.regions[size_t(region)];
  const TriMesh& P = patchMesh(s, region);
  auto patchVertex = [&](int v) {
    auto it = r.patch_vertex.find(v);
    return it == r.patch_vertex.end() ? -1 : it->second;
  };
  for (const CutPath& p : ends)
    if (patchVertex(p.start) < 0 || patchVertex(p.end) < 0) return R::failure(r.name + ": a cut path's end is not in the region");
  // Geodesics first: they do not zig-zag along the triangulation.
  std::vector<CutPath> paths = ends;
  bool interior = true;
  for (CutPath& p : paths) {
    const int a = patchVertex(p.start), b = patchVertex(p.end);
    p.curve = geodesicPath(P, a, b, dijkstra(P, {a}, {b}, {}));
    if (!(interior = throughInterior(P, p.curve))) break;
  }
  if (interior)
    if (auto c = cutRegion(mesh, s, region, paths)) return c;
  // Shortest edge paths, each avoiding the earlier ones.
  paths.clear();
  for (CutPath p : ends) {
    auto path = dijkstra(P, {patchVertex(p.start)}, {patchVertex(p.end)}, takenVertices(P, paths));
    if (path.size() < 2)
      return R::failure(r.name + ": no cut path from vertex " + std::to_string(p.start) + " to vertex " + std::to_string(p.end) +
                        " through the region's interior (the region is too coarse for the reference's cut)");
    p.curve = curve_from_vertices(path, false);
    paths.push_back(std::move(p));
  }
  return cutRegion(mesh, s, region, paths);
}

void tauByLength(RegionChart& c) {
  const size_t n = c.boundary.size();
  c.tau.assign(n, 0.0);
  double total = 0;
  std::vector<double> acc(n, 0.0);
  for (size_t i = 0; i < n; ++i) {
    acc[i] = total;
    total += (c.disk->point(VertexHandle(c.boundary[(i + 1) % n])) - c.disk->point(VertexHandle(c.boundary[i]))).norm();
  }
  for (size_t i = 0; i < n; ++i) c.tau[i] = total > 0 ? acc[i] / total : double(i) / double(n);
}

namespace {

// The boundary edge (i, i + 1) of chart c holding `where`, and the fraction t along it.
bool bracket(const RegionChart& c, const BoundaryPlace& where, size_t& at, double& t) {
  const size_t n = c.boundary.size();
  for (size_t i = 0; i < n; ++i) {
    const BoundaryPlace &a = c.place[i], &b = c.place[(i + 1) % n];
    double x0, x1, x;
    if (where.path >= 0) {
      if (a.path != where.path || b.path != where.path || a.dir != where.dir || b.dir != where.dir) continue;
      x0 = a.f, x1 = b.f, x = where.f;
    } else {
      if (a.loop != where.loop || b.loop != where.loop) continue;
      if (a.path >= 0 && a.path == b.path) continue;  // a path edge, not along the loop
      // Arc lengths wrap at the loop's length: an edge across the loop's start is short modulo it.
      x0 = 0, x1 = wrap(b.s - a.s, a.length), x = wrap(where.s - a.s, a.length);
    }
    if (!(std::abs(x1 - x0) > 0)) continue;
    const double u = (x - x0) / (x1 - x0);
    if (u < -1e-9 || u > 1 + 1e-9) continue;
    at = i, t = std::clamp(u, 0.0, 1.0);
    return true;
  }
  return false;
}

// The boundary edge (i, i + 1) nearest to q and the fraction t of the nearest point on it;
// returns the distance.
double nearestOnBoundary(const RegionChart& c, const Eigen::Vector2d& q, size_t& at, double& t) {
  const size_t n = c.boundary.size();
  double best = INFINITY;
  at = 0, t = 0;
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = c.uv[size_t(c.boundary[i])], b = c.uv[size_t(c.boundary[(i + 1) % n])];
    const double u = std::clamp((q - a).dot(b - a) / std::max((b - a).squaredNorm(), 1e-300), 0.0, 1.0);
    if (const double d = (a + u * (b - a) - q).norm(); d < best) best = d, at = i, t = u;
  }
  return best;
}

}  // namespace

double tauAt(const RegionChart& ref, const BoundaryPlace& where) {
  size_t i;
  double t;
  if (!bracket(ref, where, i, t)) return -1;
  const size_t n = ref.boundary.size();
  const double dtau = std::fmod(ref.tau[(i + 1) % n] - ref.tau[i] + 2.5, 1.0) - 0.5;
  return std::fmod(ref.tau[i] + t * dtau + 2.0, 1.0);
}

Eigen::Vector2d uvAt(const RegionChart& c, const BoundaryPlace& where) {
  size_t i;
  double t;
  if (!bracket(c, where, i, t)) return Eigen::Vector2d(NAN, NAN);
  return (1 - t) * c.uv[size_t(c.boundary[i])] + t * c.uv[size_t(c.boundary[(i + 1) % c.boundary.size()])];
}

std::vector<SurfacePoint> alongCut(const RegionChart& c, int path, int dir, double fa, double fb) {
  std::vector<SurfacePoint> out;
  auto at = [&](double f) {
    BoundaryPlace p;
    p.path = path, p.dir = dir, p.f = f;
    auto q = c.locator->locate(uvAt(c, p), 1e-9);
    if (q) out.push_back(q.value);
  };
  at(fa);
  std::vector<std::pair<double, int>> run;
  for (size_t i = 0; i < c.boundary.size(); ++i)
    if (c.place[i].path == path && c.place[i].dir == dir && (c.place[i].f - fa) * (c.place[i].f - fb) < 0)
      run.emplace_back(c.place[i].f, c.boundary[i]);
  std::sort(run.begin(), run.end());
  if (fb < fa) std::reverse(run.begin(), run.end());
  for (auto [f, v] : run) out.push_back(SurfacePoint::at_vertex(OpenMesh::VertexHandle(v)));
  at(fb);
  return out;
}

BoundaryPlace placeAt(const RegionChart& c, const Eigen::Vector2d& q) {
  // Only points on the boundary polygon's edges (uv units on the unit disk) have a place. A
  // point at a cut's end lies on a loop edge and a path edge: the path edge is taken, since it
  // tells on which side of the cut the point was seen (the end has a copy on each side).
  BoundaryPlace out;
  const size_t n = c.boundary.size();
  double best = 1e-9;
  bool best_path = false;
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = c.uv[size_t(c.boundary[i])], b = c.uv[size_t(c.boundary[(i + 1) % n])];
    const double t = std::clamp((q - a).dot(b - a) / std::max((b - a).squaredNorm(), 1e-300), 0.0, 1.0);
    const double d = (a + t * (b - a) - q).norm();
    const BoundaryPlace &pa = c.place[i], &pb = c.place[(i + 1) % n];
    const bool path = pa.path >= 0 && pa.path == pb.path && pa.dir == pb.dir;
    if (d > 1e-9 || (d > best && !(path && !best_path)) || (best_path && !path)) continue;
    if (path) {
      out = BoundaryPlace{};
      out.path = pa.path, out.dir = pa.dir, out.f = (1 - t) * pa.f + t * pb.f;
    } else if (pa.loop >= 0 && pa.loop == pb.loop) {
      out = BoundaryPlace{};
      out.loop = pa.loop, out.length = pa.length;
      out.s = std::fmod(pa.s + t * wrap(pb.s - pa.s, pa.length) + 2 * pa.length, pa.length);
    } else {
      continue;
    }
    best = d, best_path = path;
  }
  return out;
}

Result<bool> mapToCircle(RegionChart& c) {
  using R = Result<bool>;
  const size_t n = c.boundary.size();
  double turn = 0;
  for (size_t i = 0; i < n; ++i) {
    const double d = std::fmod(c.tau[(i + 1) % n] - c.tau[i] + 2.0, 1.0);
    if (!(d > 0) || d >= 0.5) return R::failure("its boundary correspondence runs backwards at boundary vertex " + std::to_string(i));
    turn += d;
  }
  if (std::abs(turn - 1) > 1e-6) return R::failure("its boundary correspondence winds " + std::to_string(turn) + " times round the circle");
  DirichletValues d;
  d.vertices = c.boundary;
  d.values.resize(Eigen::Index(n), 2);
  for (size_t i = 0; i < n; ++i) d.values.row(Eigen::Index(i)) << std::cos(2 * M_PI * c.tau[i]), std::sin(2 * M_PI * c.tau[i]);
  auto sol = solve_harmonic(*c.disk, d);
  if (!sol) return R::failure(sol.error);
  c.uv.resize(c.disk->n_vertices());
  for (size_t v = 0; v < c.disk->n_vertices(); ++v) c.uv[v] = sol.value.row(Eigen::Index(v)).transpose();
  c.flipped = flipped_faces(*c.disk, c.uv, false);
  c.locator = std::make_unique<UvLocator>(*c.disk, c.uv);
  return R::success(true);
}

namespace {

// The weights of disk triangle df's corners at the point with barycentrics x (first two) in its
// original face; false when the triangle is degenerate there.
bool pieceWeights(const RegionChart& c, int df, const Eigen::Vector2d& x, std::array<double, 3>& w) {
  const auto& cb = c.corner_bary[size_t(df)];
  Eigen::Matrix2d A;
  A << cb[1][0] - cb[0][0], cb[2][0] - cb[0][0], cb[1][1] - cb[0][1], cb[2][1] - cb[0][1];
  if (!(std::abs(A.determinant()) > 0)) return false;
  const Eigen::Vector2d w12 = A.inverse() * Eigen::Vector2d(x.x() - cb[0][0], x.y() - cb[0][1]);
  w = {1 - w12.x() - w12.y(), w12.x(), w12.y()};
  return true;
}

Eigen::Vector2d pieceUv(const RegionChart& c, int df, const std::array<double, 3>& w) {
  const auto dc = face_corners(*c.disk, FaceHandle(df));
  return w[0] * c.uv[size_t(dc[0].idx())] + w[1] * c.uv[size_t(dc[1].idx())] + w[2] * c.uv[size_t(dc[2].idx())];
}

}  // namespace

Eigen::Vector2d chartUv(const TriMesh& mesh, const RegionChart& c, const SurfacePoint& p, int face) {
  const Eigen::Vector2d nan(NAN, NAN);
  if (face < 0 || size_t(face) >= c.disk_faces.size() || c.disk_faces[size_t(face)].empty()) return nan;
  std::array<double, 3> b;
  if (!barycentric_in_face(mesh, p, FaceHandle(face), b)) return nan;
  // The piece of the face holding p (the cut may have split the face), by p's barycentrics.
  double best = -INFINITY;
  Eigen::Vector2d uv = nan;
  for (int df : c.disk_faces[size_t(face)]) {
    std::array<double, 3> w;
    if (!pieceWeights(c, df, Eigen::Vector2d(b[0], b[1]), w)) continue;
    const double lowest = std::min({w[0], w[1], w[2]});
    if (lowest <= best) continue;
    best = lowest;
    uv = pieceUv(c, df, w);
  }
  return uv;
}

std::vector<std::array<Eigen::Vector2d, 2>> chartSegments(const TriMesh& mesh, const RegionChart& c, const SurfacePoint& p,
                                                         const SurfacePoint& q, int face) {
  std::vector<std::array<Eigen::Vector2d, 2>> out;
  if (face < 0 || size_t(face) >= c.disk_faces.size()) return out;
  std::array<double, 3> bp, bq;
  if (!barycentric_in_face(mesh, p, FaceHandle(face), bp) || !barycentric_in_face(mesh, q, FaceHandle(face), bq)) return out;
  const Eigen::Vector2d a(bp[0], bp[1]), d = Eigen::Vector2d(bq[0], bq[1]) - a;
  auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); };
  struct Piece {
    double s0, s1;
    int df;
  };
  std::vector<Piece> pieces;
  for (int df : c.disk_faces[size_t(face)]) {
    const auto& cb = c.corner_bary[size_t(df)];
    std::array<Eigen::Vector2d, 3> t;
    for (int k = 0; k < 3; ++k) t[size_t(k)] = Eigen::Vector2d(cb[size_t(k)][0], cb[size_t(k)][1]);
    const double area = cross(t[1] - t[0], t[2] - t[0]);
    if (!(std::abs(area) > 0)) continue;
    // Clip the segment a + s d, s in [0, 1], to the triangle's three half-planes.
    double s0 = 0, s1 = 1;
    const double eps = 1e-12;
    for (int k = 0; k < 3 && s0 <= s1; ++k) {
      const Eigen::Vector2d e0 = t[size_t(k)], e1 = t[size_t((k + 1) % 3)];
      const double f0 = cross(e1 - e0, a - e0) / area, fd = cross(e1 - e0, d) / area;  // inside: f >= 0
      // Parallel to the side (within rounding: a segment along a mesh edge the cut follows);
      // barycentrics are of order 1, so 1e-12 is rounding, not geometry.
      if (std::abs(fd) < 1e-12) {
        if (f0 < -1e-9) s1 = -1;
        continue;
      }
      const double s = -f0 / fd;
      if (fd > 0) s0 = std::max(s0, s);
      else s1 = std::min(s1, s);
    }
    if (s1 - s0 > 1e-12) pieces.push_back({s0, s1, df});
  }
  std::sort(pieces.begin(), pieces.end(), [](const Piece& x, const Piece& y) { return x.s0 < y.s0; });
  // A segment that lies on a cut through its face (a layout arc along the cut's own line: a
  // straight chord of a flat face beside a straight geodesic cut) is clipped to the disk faces
  // on both sides of the cut, the same stretch twice. Either side is the same original curve:
  // the stretch is kept once, or the arc would run it twice and its next piece would start back
  // at the beginning. Overlaps below 1e-9 of the segment are the clipping's tolerance at a
  // crossing, not a shared stretch.
  std::vector<Piece> once;
  for (const Piece& piece : pieces) {
    if (!once.empty() && piece.s0 < once.back().s1 - 1e-9) {
      if (piece.s1 > once.back().s1 + 1e-9) once.push_back({once.back().s1, piece.s1, piece.df});
      continue;
    }
    once.push_back(piece);
  }
  pieces = std::move(once);
  for (const Piece& piece : pieces) {
    auto uvAtS = [&](double sp) {
      std::array<double, 3> w;
      pieceWeights(c, piece.df, a + sp * d, w);  // the piece was found non-degenerate above
      return pieceUv(c, piece.df, w);
    };
    out.push_back({uvAtS(piece.s0), uvAtS(piece.s1)});
  }
  return out;
}

SurfacePoint toOriginal(const TriMesh& mesh, const RegionChart& c, const SurfacePoint& p) {
  const FaceHandle df = incident_faces(*c.disk, p).front();
  std::array<double, 3> b{1, 0, 0};
  barycentric_in_face(*c.disk, p, df, b);
  const auto& cb = c.corner_bary[size_t(df.idx())];
  std::array<double, 3> ob{0, 0, 0};
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j) ob[size_t(j)] += b[size_t(k)] * cb[size_t(k)][size_t(j)];
  return from_barycentric(mesh, FaceHandle(c.face_original[size_t(df.idx())]), ob, 1e-9);
}

Eigen::Vector2d intoDisk(const RegionChart& c, const Eigen::Vector2d& q) {
  if (c.locator->locate(q, 1e-9)) return q;
  size_t i;
  double t;
  nearestOnBoundary(c, q, i, t);
  return (1 - t) * c.uv[size_t(c.boundary[i])] + t * c.uv[size_t(c.boundary[(i + 1) % c.boundary.size()])];
}

Result<SurfacePoint> chartPoint(const TriMesh& mesh, const RegionChart& c, const Eigen::Vector2d& q) {
  auto p = c.locator->locate(intoDisk(c, q), 1e-9);
  if (!p) return p;
  return Result<SurfacePoint>::success(toOriginal(mesh, c, p.value));
}

}  // namespace isoquad::transport
