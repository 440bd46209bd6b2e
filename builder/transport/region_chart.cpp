// A feature region cut into a disk along paths between its loops, mapped onto the unit circle.
#include "transport/region_chart.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <unordered_set>

#include "surface/cut.h"
#include "surface/harmonic.h"
#include "surface/square_map.h"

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

std::unordered_set<int> takenVertices(const RegionInfo& r, const std::vector<CutPath>& paths) {
  std::unordered_set<int> out;
  for (const CutPath& p : paths)
    for (int v : p.vertices) out.insert(r.patch_vertex.at(v));
  return out;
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

Result<std::vector<CutPath>> referenceCutPaths(const TriMesh& mesh, const RegionSet& s, int region) {
  using R = Result<std::vector<CutPath>>;
  (void)mesh;
  const RegionInfo& r = s.regions[size_t(region)];
  const TriMesh& P = patchMesh(s, region);
  std::vector<CutPath> paths;
  if (r.loops.size() < 2) return R::success(paths);
  // The root is the longest loop (an outer rim); each further loop joins by the shortest path
  // from the loops already joined.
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
    auto path = dijkstra(P, sources, targets, takenVertices(r, paths));
    if (path.size() < 2) return R::failure(r.name + ": no cut path joins its loops through the region's interior");
    CutPath c;
    for (int v : path) c.vertices.push_back(vertexOriginal(s, region, v));
    for (size_t i = 0; i < r.loops.size(); ++i) {
      const auto& at = s.params[size_t(r.loops[i])].at;
      if (joined[i] && at.count(c.vertices.front())) c.from = r.loops[i];
      if (!joined[i] && at.count(c.vertices.back())) c.to = r.loops[i], joined[i] = 1;
    }
    paths.push_back(std::move(c));
  }
  return R::success(paths);
}

Result<std::vector<int>> pathBetween(const TriMesh& mesh, const RegionSet& s, int region, int a, int b,
                                     const std::vector<CutPath>& taken) {
  using R = Result<std::vector<int>>;
  (void)mesh;
  const RegionInfo& r = s.regions[size_t(region)];
  auto ia = r.patch_vertex.find(a), ib = r.patch_vertex.find(b);
  if (ia == r.patch_vertex.end() || ib == r.patch_vertex.end()) return R::failure(r.name + ": a cut path's end is not in the region");
  auto path = dijkstra(patchMesh(s, region), {ia->second}, {ib->second}, takenVertices(r, taken));
  if (path.size() < 2)
    return R::failure(r.name + ": no cut path from vertex " + std::to_string(a) + " to vertex " + std::to_string(b) +
                      " through the region's interior (the region is too coarse for the reference's cut)");
  std::vector<int> out;
  for (int v : path) out.push_back(vertexOriginal(s, region, v));
  return R::success(out);
}

Result<RegionChart> cutRegion(const TriMesh& mesh, const RegionSet& s, int region, const std::vector<CutPath>& paths) {
  using R = Result<RegionChart>;
  const RegionInfo& r = s.regions[size_t(region)];
  const TriMesh& P = patchMesh(s, region);
  std::vector<SurfaceCurve> curves;
  for (const CutPath& p : paths) {
    std::vector<int> pv;
    for (int v : p.vertices) pv.push_back(r.patch_vertex.at(v));
    curves.push_back(curve_from_vertices(pv, false));
  }
  auto cut = cut_along(P, curves);
  if (!cut) return R::failure(r.name + ": cutting along its paths: " + cut.error);
  if (cut.value.patches.size() != 1 || cut.value.refined.mesh.n_faces() != P.n_faces())
    return R::failure(r.name + ": the cut paths do not open it into one disk");
  const Patch& D = cut.value.patches[0];
  RegionChart c;
  c.disk = std::make_unique<TriMesh>(D.mesh);
  for (size_t v = 0; v < D.mesh.n_vertices(); ++v) {
    const SurfacePoint& o = cut.value.refined.vertex_origin[size_t(D.vertex_refined[v])];
    if (!o.is_vertex()) return R::failure(r.name + ": a cut vertex is not a mesh vertex");
    c.vertex_original.push_back(vertexOriginal(s, region, o.index));
  }
  c.disk_face.assign(mesh.n_faces(), -1);
  for (size_t f = 0; f < D.mesh.n_faces(); ++f) {
    const int of = faceOriginal(s, region, cut.value.refined.face_origin[size_t(D.face_refined[f])]);
    c.face_original.push_back(of);
    c.disk_face[size_t(of)] = int(f);
    // The disk's face and the original face it came from have the same corners.
    auto dc = face_corners(*c.disk, FaceHandle(int(f)));
    auto oc = face_corners(mesh, FaceHandle(of));
    std::array<int, 3> a{c.vertex_original[size_t(dc[0].idx())], c.vertex_original[size_t(dc[1].idx())], c.vertex_original[size_t(dc[2].idx())]};
    std::array<int, 3> b{oc[0].idx(), oc[1].idx(), oc[2].idx()};
    std::sort(a.begin(), a.end()), std::sort(b.begin(), b.end());
    if (a != b) return R::failure(r.name + ": face " + std::to_string(of) + " lost its corners in the cut");
  }
  auto loops = boundary_loops(*c.disk);
  const long chi = long(c.disk->n_vertices()) - long(c.disk->n_edges()) + long(c.disk->n_faces());
  if (loops.size() != 1 || chi != 1) return R::failure(r.name + ": cut along its paths it is not a disk (genus > 0 is not handled)");
  c.boundary.assign(loops[0].rbegin(), loops[0].rend());  // boundary halfedges run clockwise
  // Path edges and loop edges of the boundary, by the original vertices.
  std::vector<std::unordered_map<int, int>> path_at(paths.size());
  std::vector<std::vector<double>> path_f(paths.size());
  for (size_t m = 0; m < paths.size(); ++m) {
    double len = 0;
    path_f[m].push_back(0);
    for (size_t j = 0; j < paths[m].vertices.size(); ++j) {
      path_at[m][paths[m].vertices[j]] = int(j);
      if (j) len += (mesh.point(VertexHandle(paths[m].vertices[j])) - mesh.point(VertexHandle(paths[m].vertices[j - 1]))).norm(),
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
  for (size_t i = 0; i < n; ++i) {
    const int o = c.vertex_original[size_t(c.boundary[i])];
    const int next = c.vertex_original[size_t(c.boundary[(i + 1) % n])];
    const int prev = c.vertex_original[size_t(c.boundary[(i + n - 1) % n])];
    BoundaryPlace& p = c.place[i];
    int m = -1, dir = 0;
    if (pathEdge(o, next, m, dir) || pathEdge(prev, o, m, dir)) p.path = m, p.dir = dir, p.f = path_f[size_t(m)][size_t(path_at[size_t(m)][o])];
    for (int k : r.loops)
      if (s.params[size_t(k)].at.count(o)) {
        p.loop = k;
        p.s = s.params[size_t(k)].s[size_t(s.params[size_t(k)].at.at(o))];
        p.length = s.params[size_t(k)].length;
        break;
      }
    if (p.path < 0 && p.loop < 0) return R::failure(r.name + ": a boundary vertex of its disk lies on no loop and no cut path");
  }
  return R::success(std::move(c));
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

BoundaryPlace placeAt(const RegionChart& c, const Eigen::Vector2d& q) {
  BoundaryPlace out;
  size_t i;
  double t;
  // Only points on the boundary polygon's edges (uv units on the unit disk) have a place.
  if (nearestOnBoundary(c, q, i, t) > 1e-9) return out;
  const BoundaryPlace &pa = c.place[i], &pb = c.place[(i + 1) % c.boundary.size()];
  if (pa.path >= 0 && pa.path == pb.path && pa.dir == pb.dir) {
    out.path = pa.path, out.dir = pa.dir, out.f = (1 - t) * pa.f + t * pb.f;
  } else if (pa.loop >= 0 && pa.loop == pb.loop) {
    out.loop = pa.loop, out.length = pa.length;
    out.s = std::fmod(pa.s + t * wrap(pb.s - pa.s, pa.length) + 2 * pa.length, pa.length);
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

Eigen::Vector2d chartUv(const TriMesh& mesh, const RegionChart& c, const SurfacePoint& p, int face) {
  const Eigen::Vector2d nan(NAN, NAN);
  if (face < 0 || size_t(face) >= c.disk_face.size() || c.disk_face[size_t(face)] < 0) return nan;
  std::array<double, 3> b;
  if (!barycentric_in_face(mesh, p, FaceHandle(face), b)) return nan;
  const auto oc = face_corners(mesh, FaceHandle(face));
  const auto dc = face_corners(*c.disk, FaceHandle(c.disk_face[size_t(face)]));
  Eigen::Vector2d uv = Eigen::Vector2d::Zero();
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      if (c.vertex_original[size_t(dc[size_t(j)].idx())] == oc[size_t(k)].idx()) uv += b[size_t(k)] * c.uv[size_t(dc[size_t(j)].idx())];
  return uv;
}

SurfacePoint toOriginal(const TriMesh& mesh, const RegionChart& c, const SurfacePoint& p) {
  const FaceHandle df = incident_faces(*c.disk, p).front();
  std::array<double, 3> b{1, 0, 0};
  barycentric_in_face(*c.disk, p, df, b);
  const int of = c.face_original[size_t(df.idx())];
  const auto oc = face_corners(mesh, FaceHandle(of));
  const auto dc = face_corners(*c.disk, df);
  std::array<double, 3> ob{0, 0, 0};
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      if (oc[size_t(j)].idx() == c.vertex_original[size_t(dc[size_t(k)].idx())]) ob[size_t(j)] = b[size_t(k)];
  return from_barycentric(mesh, FaceHandle(of), ob, 1e-9);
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
