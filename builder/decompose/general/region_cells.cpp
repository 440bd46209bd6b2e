#include "decompose/general/region_cells.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "decompose/general/cell_triangulation.h"

namespace isoquad::general {

namespace {

using OpenMesh::FaceHandle;
using OpenMesh::VertexHandle;

// The point at 3D distance `want` along polyline `pts` from its start (its end when shorter).
Vec3 alongPolyline(const std::vector<Vec3>& pts, double want) {
  double s = 0;
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    const double l = (pts[i + 1] - pts[i]).norm();
    if (s + l >= want && l > 0) return pts[i] + (pts[i + 1] - pts[i]) * ((want - s) / l);
    s += l;
  }
  return pts.back();
}

double polylineLength(const std::vector<Vec3>& pts) {
  double total = 0;
  for (size_t i = 0; i + 1 < pts.size(); ++i) total += (pts[i + 1] - pts[i]).norm();
  return total;
}

// The point of `c` (consecutive points share a face of `m`) at half its 3D length.
SurfacePoint curveMidpoint(const TriMesh& m, const SurfaceCurve& c) {
  const auto pts = positions(m, c);
  double total = 0;
  for (size_t i = 0; i + 1 < pts.size(); ++i) total += (pts[i + 1] - pts[i]).norm();
  double s = 0;
  for (size_t i = 0; i + 1 < c.points.size(); ++i) {
    const double l = (pts[i + 1] - pts[i]).norm();
    if (s + l >= total / 2 && l > 0) {
      const double t = (total / 2 - s) / l;
      FaceHandle f = common_face(m, c.points[i], c.points[i + 1]);
      std::array<double, 3> a, b;
      if (!f.is_valid() || !barycentric_in_face(m, c.points[i], f, a) || !barycentric_in_face(m, c.points[i + 1], f, b)) break;
      return from_barycentric(m, f, {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])});
    }
    s += l;
  }
  return c.points[c.points.size() / 2];
}

// The segment a-b of the disk pulled back; when b lies on the disk's boundary inside an edge,
// rounding can put it a hair outside: then it ends a little short of b, inside (the arc's node
// is attached to its end by the sink).
Result<SurfaceCurve> segmentTo(const UvLocator& locator, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  auto c = locator.inverse_segment(a, b);
  for (double f : {1e-9, 1e-7, 1e-5})
    if (!c) c = locator.inverse_segment(a, b + f * (a - b));
  return c;
}

}  // namespace

Result<RegionCells> subdivideRegion(const RegionDisk& d, const EdgePathArcs& arcs, LayoutSink& sink, const std::string& where) {
  using R = Result<RegionCells>;
  const TriMesh& disk = d.disk();
  // The polygon: boundary positions at nodes, and the disk vertices of each side.
  std::vector<size_t> at;
  for (size_t i = 0; i < d.boundary.size(); ++i) {
    const int iv = d.input_vertex[size_t(d.boundary[i])];
    if (iv >= 0 && sink.nodeAt(iv) >= 0) at.push_back(i);
  }
  const int n = int(at.size());
  if (n < 3) return R::failure(where + ": " + std::to_string(n) + " nodes round its disk, the general construction needs 3");
  std::vector<std::vector<int>> side(static_cast<size_t>(n));  // disk vertices from polygon vertex k to k + 1
  std::vector<int> side_arc(static_cast<size_t>(n), -1);
  for (int k = 0; k < n; ++k) {
    for (size_t i = at[size_t(k)];; i = (i + 1) % d.boundary.size()) {
      side[size_t(k)].push_back(d.boundary[i]);
      if (i == at[size_t((k + 1) % n)]) break;
    }
    std::vector<int> in;
    for (int v : side[size_t(k)]) in.push_back(d.input_vertex[size_t(v)]);
    side_arc[size_t(k)] = arcs.find(in);
    if (side_arc[size_t(k)] < 0) return R::failure(where + ": a side of its disk between two nodes is no loop piece or cut path");
  }
  auto point = [&](int v) { return disk.point(VertexHandle(v)); };
  auto vertexOf = [&](int k) { return d.boundary[at[size_t(k)]]; };
  const Eigen::Vector2d hub_uv(0, 0);
  auto uvOf = [&](int k) { return k == n ? hub_uv : d.uv[size_t(vertexOf(k))]; };

  // Segments straight in the disk between polygon vertices (and the hub), made once.
  std::map<std::pair<int, int>, SurfaceCurve> chords;
  std::string chord_error;
  auto chord = [&](int a, int b) -> const SurfaceCurve* {
    auto key = std::minmax(a, b);
    auto it = chords.find(key);
    if (it == chords.end()) {
      auto c = d.locator->inverse_segment(uvOf(key.first), uvOf(key.second));
      if (!c) {
        chord_error = c.error;
        return nullptr;
      }
      it = chords.emplace(key, std::move(c.value)).first;
    }
    return &it->second;
  };
  auto nodeOf0 = [&](int k) { return sink.nodeAt(d.input_vertex[size_t(vertexOf(k))]); };
  auto hub = d.locator->locate(hub_uv);
  if (!hub) return R::failure(where + ": its disk's centre: " + hub.error);
  // The surface normal at polygon vertex k (the faces round its disk vertex), or at the hub.
  auto normal = [&](int k) {
    Vec3 nrm(0, 0, 0);
    if (k == n) {
      for (FaceHandle f : incident_faces(disk, hub.value)) nrm += disk.calc_face_normal(f);
    } else {
      for (FaceHandle f : disk.vf_range(VertexHandle(vertexOf(k)))) nrm += disk.calc_face_normal(f);
    }
    return nrm.normalized();
  };
  auto origin = [&](int k) { return k == n ? position(disk, hub.value) : point(vertexOf(k)); };
  // The mean length of the disk's edges at polygon vertex k (at the hub: of its face's edges).
  auto localEdge = [&](int k) {
    double sum = 0;
    int count = 0;
    if (k == n) {
      for (FaceHandle f : incident_faces(disk, hub.value))
        for (auto h : disk.fh_range(f)) sum += disk.calc_edge_length(h), ++count;
    } else {
      for (auto h : disk.voh_range(VertexHandle(vertexOf(k)))) sum += disk.calc_edge_length(h), ++count;
    }
    return count ? sum / count : 0.0;
  };
  // The direction in which the cell side from `a` towards `b` leaves a: its tangent, read one
  // local edge length along it (at most a quarter of the side), so that a node on a smooth loop
  // shows its straight angle and a node on a concave loop an angle above 180 degrees.
  auto direction = [&](int a, int b) -> Vec3 {
    std::vector<Vec3> pts;
    if (a < n && b < n && b == (a + 1) % n) {
      for (int v : side[size_t(a)]) pts.push_back(point(v));
    } else if (a < n && b < n && a == (b + 1) % n) {
      for (auto it = side[size_t(b)].rbegin(); it != side[size_t(b)].rend(); ++it) pts.push_back(point(*it));
    } else {
      const SurfaceCurve* c = chord(a, b);
      if (!c) return Vec3(0, 0, 0);
      pts = positions(disk, *c);
      if (a > b) std::reverse(pts.begin(), pts.end());
    }
    return alongPolyline(pts, std::min(0.25 * polylineLength(pts), localEdge(a))) - origin(a);
  };
  auto angle = [&](int at_k, int next, int prev) {
    const Vec3 nrm = normal(at_k);
    Vec3 a = direction(at_k, next), b = direction(at_k, prev);
    a -= nrm * (a | nrm), b -= nrm * (b | nrm);
    if (a.norm() == 0 || b.norm() == 0) return 2 * M_PI;  // a segment that fails: never chosen
    double t = std::atan2(nrm | (a % b), a | b);
    return t < 0 ? t + 2 * M_PI : t;
  };
  Triangulation tri = chooseTriangulation(n, angle);
  if (std::getenv("ISOQUAD_GENERAL_DEBUG")) {
    std::fprintf(stderr, "%s: n=%d hub=%d worst=%g\n", where.c_str(), n, int(tri.hub), tri.worst);
    for (int i = 0; i < n; ++i) {
      std::fprintf(stderr, "  v%d node %d side-angle %.1f:", i, nodeOf0(i), angle(i, (i + 1) % n, (i + n - 1) % n) * 180 / M_PI);
      for (int j = 0; j < n; ++j) if (j != i && j != (i+1)%n && j != (i+n-1)%n) std::fprintf(stderr, " [%d: %.0f,%.0f]", j, angle(i, (i + 1) % n, j) * 180 / M_PI, angle(i, j, (i + n - 1) % n) * 180 / M_PI);
      std::fprintf(stderr, "\n");
    }
  }
  if (tri.worst <= -1) return R::failure(where + ": no triangulation of its " + std::to_string(n) + "-node polygon has every cell corner below 180 degrees" +
                                         (chord_error.empty() ? "" : " (" + chord_error + ")"));

  // Midpoint of each cell side: shared loop pieces and cut paths already have theirs; chords
  // and hub spokes get theirs here (3D half length), with their two halves.
  std::map<std::pair<int, int>, std::pair<int, Eigen::Vector2d>> mid;  // (a < b) -> (node, uv)
  const int hub_node = tri.hub ? sink.addNode(d.toInput(hub.value), false) : -1;
  auto nodeOf = [&](int k) { return k == n ? hub_node : sink.nodeAt(d.input_vertex[size_t(vertexOf(k))]); };
  auto sideMid = [&](int a, int b) -> Result<std::pair<int, Eigen::Vector2d>> {
    using M = Result<std::pair<int, Eigen::Vector2d>>;
    auto key = std::minmax(a, b);
    if (auto it = mid.find(key); it != mid.end()) return M::success(it->second);
    std::pair<int, Eigen::Vector2d> m;
    const bool boundary_side = a < n && b < n && (b == (a + 1) % n || a == (b + 1) % n);
    if (boundary_side) {
      const int k = b == (a + 1) % n ? a : b;
      const EdgePathArc& e = arcs.arcs()[size_t(side_arc[size_t(k)])];
      const int va = e.vertices[e.mid_segment], vb = e.vertices[std::min(e.mid_segment + 1, e.vertices.size() - 1)];
      const auto& s = side[size_t(k)];
      bool found = false;
      for (size_t i = 0; i < s.size() && !found; ++i) {
        if (d.input_vertex[size_t(s[i])] != va) continue;
        if (e.mid_t == 0) {
          m = {e.mid, d.uv[size_t(s[i])]}, found = true;
          break;
        }
        for (int j : {int(i) - 1, int(i) + 1})
          if (j >= 0 && j < int(s.size()) && d.input_vertex[size_t(s[size_t(j)])] == vb)
            m = {e.mid, d.uv[size_t(s[i])] + e.mid_t * (d.uv[size_t(s[size_t(j)])] - d.uv[size_t(s[i])])}, found = true;
      }
      if (!found) return M::failure(where + ": a side's midpoint is not on its disk's boundary");
    } else {
      const SurfaceCurve* c = chord(key.first, key.second);
      if (!c) return M::failure(where + ": a chord of its disk: " + chord_error);
      const SurfacePoint p = curveMidpoint(disk, *c);
      const Eigen::Vector2d q = d.locator->image(p);
      m = {sink.addNode(d.toInput(p), false), q};
      const int ends[2][2] = {{nodeOf(key.first), m.first}, {m.first, nodeOf(key.second)}};
      const Eigen::Vector2d uvs[2][2] = {{uvOf(key.first), q}, {q, uvOf(key.second)}};
      for (int h = 0; h < 2; ++h) {
        auto half = d.locator->inverse_segment(uvs[h][0], uvs[h][1]);
        if (!half) return M::failure(where + ": half a chord of its disk: " + half.error);
        sink.addArc(d.toInput(half.value), ends[h][0], ends[h][1], false);
      }
    }
    mid[key] = m;
    return M::success(m);
  };
  RegionCells out;
  out.cells = tri.cells.size(), out.hub = tri.hub;
  double worst = INFINITY;
  for (const auto& cell : tri.cells) {
    const size_t k = cell.size();
    Eigen::Vector2d c_uv(0, 0);
    for (size_t j = 0; j < k; ++j) {
      worst = std::min(worst, cornerScore(angle(cell[j], cell[(j + 1) % k], cell[(j + k - 1) % k])));
      c_uv += uvOf(cell[j]) / double(k);
    }
    auto centre = d.locator->locate(c_uv);
    if (!centre) return R::failure(where + ": a cell centre: " + centre.error);
    const int cn = sink.addNode(d.toInput(centre.value), false);
    for (size_t j = 0; j < k; ++j) {
      auto m = sideMid(cell[j], cell[(j + 1) % k]);
      if (!m) return R::failure(m.error);
      auto spoke = segmentTo(*d.locator, c_uv, m.value.second);
      if (!spoke) return R::failure(where + ": a spoke of a cell: " + spoke.error);
      sink.addArc(d.toInput(spoke.value), cn, m.value.first, false);
    }
  }
  out.worst_sin = worst;
  return R::success(out);
}

}  // namespace isoquad::general
