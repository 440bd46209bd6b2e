#include "decompose/general/region_cells.h"

#include <cmath>
#include <map>
#include <set>

#include "decompose/general/cell_triangulation.h"
#include "decompose/general/plane_segments.h"
#include "surface/harmonic.h"
#include "surface/square_map.h"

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

// `c` (consecutive points share a face of `m`) split at half its 3D length: the two halves,
// sharing the midpoint.
std::pair<SurfaceCurve, SurfaceCurve> splitAtMiddle(const TriMesh& m, const SurfaceCurve& c) {
  const auto pts = positions(m, c);
  const double total = polylineLength(pts);
  double s = 0;
  for (size_t i = 0; i + 1 < c.points.size(); ++i) {
    const double l = (pts[i + 1] - pts[i]).norm();
    if (s + l >= total / 2 && l > 0) {
      const double t = (total / 2 - s) / l;
      FaceHandle f = common_face(m, c.points[i], c.points[i + 1]);
      std::array<double, 3> a, b;
      if (!f.is_valid() || !barycentric_in_face(m, c.points[i], f, a) || !barycentric_in_face(m, c.points[i + 1], f, b)) break;
      SurfacePoint mid = from_barycentric(m, f, {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])});
      SurfaceCurve h1, h2;
      h1.points.assign(c.points.begin(), c.points.begin() + long(i) + 1);
      h2.points.assign(c.points.begin() + long(i) + 1, c.points.end());
      if (!same_point(m, h1.points.back(), mid)) h1.points.push_back(mid);
      else h1.points.back() = mid;
      if (!same_point(m, h2.points.front(), mid)) h2.points.insert(h2.points.begin(), mid);
      else h2.points.front() = mid;
      return {h1, h2};
    }
    s += l;
  }
  const size_t i = c.points.size() / 2;
  SurfaceCurve h1, h2;
  h1.points.assign(c.points.begin(), c.points.begin() + long(i) + 1);
  h2.points.assign(c.points.begin() + long(i), c.points.end());
  return {h1, h2};
}

// The segment a-b of a map pulled back; when b lies on the boundary inside an edge, rounding
// can put it a hair outside: then it ends a little short of b, inside.
// Also turned about a (its end moved short of b and sideways, by up to a hundredth of its
// length) when the walk fails along a line of mesh vertices or across a sliver the cut made.
Result<SurfaceCurve> segmentTo(const UvLocator& locator, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  auto c = locator.inverse_segment(a, b);
  const Eigen::Vector2d side(a.y() - b.y(), b.x() - a.x());
  for (double f : {1e-9, 1e-7, 1e-5, 1e-3, 1e-2})  // short of b by f, sideways by at most f / 10 (b may be a corner of the domain)
    for (double off : {0.0, 0.1, -0.1, 0.01, -0.01})
      if (!c) c = locator.inverse_segment(a, b + f * (a - b) + off * f * side);  // from a itself: the cell centre's node
  return c;
}

// Whether polygon vertices a and b (n: the hub) are neighbours round an n-gon.
bool isSideOf(int a, int b, int n) { return a < n && b < n && (b == (a + 1) % n || a == (b + 1) % n); }

// The uv at the point of closed polyline `loop` (mesh vertices, with uv) nearest to x.
Eigen::Vector2d uvOnLoop(const TriMesh& m, const std::vector<int>& loop, const std::vector<Eigen::Vector2d>& uv, const Vec3& x) {
  double bd = INFINITY;
  Eigen::Vector2d best = uv[size_t(loop[0])];
  for (size_t i = 0; i < loop.size(); ++i) {
    const int a = loop[i], b = loop[(i + 1) % loop.size()];
    const Vec3 pa = m.point(VertexHandle(a)), d = m.point(VertexHandle(b)) - pa;
    const double t = d.sqrnorm() > 0 ? std::clamp(((x - pa) | d) / d.sqrnorm(), 0.0, 1.0) : 0.0;
    if (double e = (pa + d * t - x).norm(); e < bd) bd = e, best = uv[size_t(a)] + t * (uv[size_t(b)] - uv[size_t(a)]);
  }
  return best;
}

}  // namespace

Result<RegionCells> subdivideRegion(const RegionDisk& d, const EdgePathArcs& arcs, LayoutSink& sink, const std::string& where,
                                    bool score_patches) {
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
  auto hub = d.locator->locate(Eigen::Vector2d(0.7071e-4, 0.3183e-4));
  if (!hub) return R::failure(where + ": its disk's centre: " + hub.error);
  const Vec3 hub_point = position(disk, hub.value);

  // Chords between polygon vertices (and the hub, index n), made once: straight in the
  // region's plane when it is flat and the segment stays inside the disk, else straight in
  // the circle chart (always inside: the chart is convex).
  std::map<std::pair<int, int>, SurfaceCurve> chords;
  std::string chord_error;
  // A segment of a map from polygon vertex (or hub) a to b: nudged off both ends, so that the
  // walk starts and ends on the right copy of a cut (in the plane, whose copies overlap), and,
  // when the walk fails along a line of mesh vertices (a CAD grid, a symmetric fan), moved off
  // it sideways by a millionth of its length; the exact end points put back.
  const Eigen::Vector2d hub_uv(0.7071e-4, 0.3183e-4);  // the chart's centre, off a line of vertices
  auto endPoint = [&](int k) { return k == n ? hub.value : SurfacePoint::at_vertex(VertexHandle(vertexOf(k))); };
  auto draw = [&](const UvLocator& loc, const std::vector<Eigen::Vector2d>& uv, int a, int b) -> Result<SurfaceCurve> {
    const Eigen::Vector2d pa = a == n ? hub_uv : uv[size_t(vertexOf(a))], pb = b == n ? hub_uv : uv[size_t(vertexOf(b))];
    const Eigen::Vector2d side(pa.y() - pb.y(), pb.x() - pa.x());
    Result<SurfaceCurve> c = Result<SurfaceCurve>::failure("not drawn");
    for (double off : {0.0, 1e-6, -1e-6})
      if (!c) c = loc.inverse_segment(pa + 1e-6 * (pb - pa) + off * side, pb + 1e-6 * (pa - pb) + off * side);
    if (!c) return c;
    // The nudged ends are replaced by the exact ones (kept beside them, two arcs leaving one
    // node would cut a sliver off between their nudged points, and the patch beyond it would
    // miss the node as a corner).
    auto& pts = c.value.points;
    if (pts.size() > 1 && common_face(disk, endPoint(a), pts[1]).is_valid()) pts.front() = endPoint(a);
    else if (!same_point(disk, pts.front(), endPoint(a))) pts.insert(pts.begin(), endPoint(a));
    else pts.front() = endPoint(a);
    if (pts.size() > 1 && common_face(disk, endPoint(b), pts[pts.size() - 2]).is_valid()) pts.back() = endPoint(b);
    else if (!same_point(disk, pts.back(), endPoint(b))) pts.push_back(endPoint(b));
    else pts.back() = endPoint(b);
    if (first_broken_segment(disk, c.value) >= 0) return Result<SurfaceCurve>::failure("a chord leaves its end's faces");
    return c;
  };
  auto chord = [&](int a, int b) -> const SurfaceCurve* {
    auto key = std::minmax(a, b);
    auto it = chords.find(key);
    if (it == chords.end()) {
      // Straight in the plane of a flat region (the walk fails where it would leave the region),
      // else, and for the hub's spokes, straight in the circle chart.
      const bool plane = d.planar && key.second != n;
      auto c = plane ? draw(*d.plane_locator, d.plane_uv, key.first, key.second) : draw(*d.locator, d.uv, key.first, key.second);
      // A chord between the two copies' ends of a cut path (the same two nodes as a side of the
      // polygon) runs along that cut in the plane, where both copies lie on one line: it would
      // double the cut's arc (in the chart it is a curve of its own).
      if (c && plane && key.second < n) {
        const std::pair<int, int> ends = std::pair<int, int>(std::minmax(d.input_vertex[size_t(vertexOf(key.first))], d.input_vertex[size_t(vertexOf(key.second))]));
        for (int k = 0; k < n && c; ++k)
          if (std::pair<int, int>(std::minmax(d.input_vertex[size_t(vertexOf(k))], d.input_vertex[size_t(vertexOf((k + 1) % n))])) == ends)
            c = Result<SurfaceCurve>::failure("it joins the ends of a side");
      }
      // In the plane a chord may run through a third node (nodes in a line): it would pass a
      // node without ending there, so it is not drawn (in the chart the nodes lie on the circle).
      if (c && plane) {
        const Eigen::Vector2d pa = d.plane_uv[size_t(vertexOf(key.first))], pb = d.plane_uv[size_t(vertexOf(key.second))];
        const double len = (pb - pa).norm();
        for (int k = 0; k < n && c; ++k) {
          if (k == key.first || k == key.second) continue;
          const Eigen::Vector2d q = d.plane_uv[size_t(vertexOf(k))];
          if ((q - pa).norm() < 1e-6 * len || (q - pb).norm() < 1e-6 * len) continue;  // a cut end's other copy
          const double t = std::clamp((q - pa).dot(pb - pa) / (len * len), 0.0, 1.0);
          if ((pa + t * (pb - pa) - q).norm() < 1e-6 * len) c = Result<SurfaceCurve>::failure("it runs through another node");
        }
      }
      if (!c) {
        chord_error = c.error;
        chords.emplace(key, SurfaceCurve{});
        return nullptr;
      }
      it = chords.emplace(key, std::move(c.value)).first;
    }
    return it->second.points.empty() ? nullptr : &it->second;
  };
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
  auto origin = [&](int k) { return k == n ? hub_point : point(vertexOf(k)); };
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
    if (a.norm() == 0 || b.norm() == 0) return 2 * M_PI;  // a chord that cannot be drawn: never chosen
    double t = std::atan2(nrm | (a % b), a | b);
    return t < 0 ? t + 2 * M_PI : t;
  };
  // The midpoint of the cell side between polygon vertices (or the hub) a and b (half way
  // along its loop piece, cut path or chord) and the points one mean edge length either side of
  // it along the side (its tangent there, at the scale of the quads beside it), ordered from the
  // lower index to the higher; false when the chord is not drawn.
  double mean_edge = 0;
  for (auto e : disk.edges()) mean_edge += disk.calc_edge_length(e) / double(disk.n_edges());
  const int m1 = n + 1;
  struct SideMid {
    Vec3 towards_first, mid, towards_second;
  };
  std::vector<SideMid> mid_at(size_t(m1) * size_t(m1));
  std::vector<char> mid_state(size_t(m1) * size_t(m1), 0);  // 0 unknown, 1 known, 2 none
  auto midOf = [&](int a, int b, SideMid& out_mid) {
    auto key = std::minmax(a, b);
    const size_t i = size_t(key.first) * size_t(m1) + size_t(key.second);
    if (!mid_state[i]) {
      mid_state[i] = 2;
      std::vector<Vec3> pts;
      if (isSideOf(a, b, n)) {
        const int sk = b == (a + 1) % n ? a : b;
        for (int v : side[size_t(sk)]) pts.push_back(point(v));
        if (sk != key.first) std::reverse(pts.begin(), pts.end());
      } else if (const SurfaceCurve* c = chord(key.first, key.second)) {
        pts = positions(disk, *c);
      }
      if (pts.size() >= 2) {
        const double len = polylineLength(pts), step = std::min(0.25 * len, mean_edge);
        mid_at[i] = {alongPolyline(pts, 0.5 * len - step), alongPolyline(pts, 0.5 * len), alongPolyline(pts, 0.5 * len + step)};
        mid_state[i] = 1;
      }
    }
    out_mid = mid_at[i];
    if (a > b) std::swap(out_mid.towards_first, out_mid.towards_second);  // towards a first
    return mid_state[i] == 1;
  };
  // The corners the subdivision makes besides the cell's own: at each side's midpoint, where the
  // spoke from the cell's centre (the mean of the midpoints) meets the side, and at the centre,
  // between consecutive spokes. A spoke that meets its side at a grazing angle, or a centre
  // outside the cell, gives a patch a corner near 180 degrees or beyond, and its map folds.
  // Read with straight secants and spokes (the patch's own scale, not one edge length) in the
  // tangent plane at the point (the corners' normals averaged).
  auto patchScore = [&](const std::vector<int>& cell) {
    const size_t k = cell.size();
    std::vector<SideMid> M(k);
    std::vector<Vec3> N(k);
    Vec3 C(0, 0, 0), NC(0, 0, 0);
    for (size_t j = 0; j < k; ++j) {
      N[j] = normal(cell[j]), NC += N[j];
      if (!midOf(cell[j], cell[(j + 1) % k], M[j])) return -1.0;
      C += M[j].mid / double(k);
    }
    auto interior = [](const Vec3& at, const Vec3& next, const Vec3& prev, Vec3 nrm) {
      nrm.normalize();
      Vec3 a = next - at, b = prev - at;
      a -= nrm * (a | nrm), b -= nrm * (b | nrm);
      if (a.norm() == 0 || b.norm() == 0) return 2 * M_PI;
      const double t = std::atan2(nrm | (a % b), a | b);
      return t < 0 ? t + 2 * M_PI : t;
    };
    double w = 1;
    for (size_t j = 0; j < k; ++j) {
      // The patch at corner j + 1: X[j+1], M[j+1], C, M[j], counter-clockwise (side j runs from
      // corner j to corner j + 1, its midpoint's towards_second towards corner j + 1).
      const size_t j1 = (j + 1) % k;
      const Vec3 nm0 = N[j] + N[j1], nm1 = N[j1] + N[(j + 2) % k];
      w = std::min(w, cornerScore(interior(M[j1].mid, C, M[j1].towards_first, nm1)));
      w = std::min(w, cornerScore(interior(C, M[j].mid, M[j1].mid, NC)));
      w = std::min(w, cornerScore(interior(M[j].mid, M[j].towards_second, C, nm0)));
    }
    return w;
  };
  Triangulation tri = chooseTriangulation(n, angle, score_patches ? PatchScore(patchScore) : PatchScore());
  if (tri.worst <= -1) return R::failure(where + ": no partition of its " + std::to_string(n) + "-node polygon into triangles and quadrilaterals has every cell" + std::string(score_patches ? " and patch" : "") + " corner below 180 degrees" +
                                         (chord_error.empty() ? "" : " (" + chord_error + ")"));

  // The chosen chords split at their midpoints (3D half length), as disk curves and as arcs.
  const int hub_node = tri.hub ? sink.addNode(d.toInput(hub.value), false) : -1;
  auto nodeOf = [&](int k) { return k == n ? hub_node : sink.nodeAt(d.input_vertex[size_t(vertexOf(k))]); };
  auto isSide = [&](int a, int b) { return isSideOf(a, b, n); };
  std::map<std::pair<int, int>, int> chord_mid;  // chord -> its midpoint node
  std::map<std::pair<int, int>, std::array<int, 2>> chord_halves;  // chord -> its halves in `halves`
  std::vector<SurfaceCurve> halves;
  for (const auto& cell : tri.cells)
    for (size_t j = 0; j < cell.size(); ++j) {
      const int a = cell[j], b = cell[(j + 1) % cell.size()];
      auto key = std::minmax(a, b);
      if (isSide(a, b) || chord_mid.count(key)) continue;
      const SurfaceCurve* c = chord(key.first, key.second);
      if (!c) return R::failure(where + ": a chord of its disk: " + chord_error);
      auto [h1, h2] = splitAtMiddle(disk, *c);
      const int m = sink.addNode(d.toInput(h1.points.back()), false);
      chord_mid[key] = m;
      sink.addArc(d.toInput(h1), nodeOf(key.first), m, false);
      sink.addArc(d.toInput(h2), m, nodeOf(key.second), false);
      chord_halves[key] = {int(halves.size()), int(halves.size()) + 1};
      halves.push_back(std::move(h1)), halves.push_back(std::move(h2));
    }

  // Else the cell is a piece of the disk cut along the chords, mapped onto the circle on its own:
  // its centre is the mean of its sides' midpoints there, its spokes straight to them.
  auto cells = cut_along(disk, halves);
  if (!cells) return R::failure(where + ": cutting its disk into cells: " + cells.error);
  const CutMesh& C = cells.value;
  std::map<int, int> refined_of_disk;  // disk vertex -> refined vertex
  for (size_t r = 0; r < C.refined.vertex_origin.size(); ++r)
    if (C.refined.vertex_origin[r].is_vertex()) refined_of_disk[C.refined.vertex_origin[r].index] = int(r);
  const int hub_refined = tri.hub && !chord_halves.empty() ? C.refined.curve_vertices[size_t(chord_halves.begin()->second[1])].back() : -1;
  auto refinedOf = [&](int k) { return k == n ? hub_refined : refined_of_disk[vertexOf(k)]; };
  // Cut piece -> the refined vertices round it.
  std::vector<std::set<int>> piece_refined(C.patches.size());
  for (size_t p = 0; p < C.patches.size(); ++p)
    for (int r : C.patches[p].vertex_refined) piece_refined[p].insert(r);
  RegionCells out;
  out.cells = tri.cells.size(), out.hub = tri.hub, out.worst_sin = tri.worst;
  // First in the region's own map: the circle chart, where a cell whose chords are straight is
  // convex (so are its spokes from the mean of its midpoints), or the plane of a flat region,
  // where the spokes are checked against the cell's sides.
  auto regionSpokes = [&](const std::vector<int>& cell) -> bool {
    const size_t k = cell.size();
    const bool plane = d.planar && std::find(cell.begin(), cell.end(), n) == cell.end();
    const UvLocator& loc = plane ? *d.plane_locator : *d.locator;
    const std::vector<Eigen::Vector2d>& uv = plane ? d.plane_uv : d.uv;
    std::vector<std::vector<Eigen::Vector2d>> sides;  // the cell's sides in the map
    std::vector<std::pair<int, Eigen::Vector2d>> mids;
    for (size_t j = 0; j < k; ++j) {
      const int a = cell[j], b = cell[(j + 1) % k];
      auto key = std::minmax(a, b);
      std::vector<Eigen::Vector2d> poly;
      if (isSide(a, b)) {
        const int sk = b == (a + 1) % n ? a : b;
        const std::vector<int>& open = side[size_t(sk)];
        for (int v : open) poly.push_back(uv[size_t(v)]);
        const EdgePathArc& e = arcs.arcs()[size_t(side_arc[size_t(sk)])];
        const Vec3 x = position(*d.input, sink.node(e.mid));
        double bd = INFINITY;
        Eigen::Vector2d best = poly.front();
        for (size_t i = 0; i + 1 < open.size(); ++i) {
          const Vec3 pa = point(open[i]), dd = point(open[i + 1]) - pa;
          const double t = dd.sqrnorm() > 0 ? std::clamp(((x - pa) | dd) / dd.sqrnorm(), 0.0, 1.0) : 0.0;
          if (double err = (pa + dd * t - x).norm(); err < bd) bd = err, best = poly[i] + t * (poly[i + 1] - poly[i]);
        }
        mids.push_back({e.mid, best});
      } else {
        for (const SurfacePoint& q : chords[key].points) poly.push_back(loc.image(q));
        const int r = chord_halves[key][0];
        mids.push_back({chord_mid[key], loc.image(halves[size_t(r)].points.back())});
      }
      sides.push_back(std::move(poly));
    }
    Eigen::Vector2d c_uv(0, 0);
    for (auto& m : mids) c_uv += m.second / double(k);
    auto centre = loc.locate(c_uv);
    if (!centre) return false;
    std::vector<SurfaceCurve> spokes;
    for (auto& m : mids) {
      auto spoke = segmentTo(loc, c_uv, m.second);
      if (!spoke) return false;
      if (plane)
        for (const auto& poly : sides)
          for (size_t i = 0; i + 1 < poly.size(); ++i)
            if (segmentsCross(c_uv, m.second, poly[i], poly[i + 1])) return false;
      spokes.push_back(std::move(spoke.value));
    }
    const int cn = sink.addNode(d.toInput(centre.value), false);
    for (size_t j = 0; j < k; ++j) sink.addArc(d.toInput(spokes[j]), cn, mids[j].first, false);
    return true;
  };
  for (const auto& cell : tri.cells) {
    if (regionSpokes(cell)) continue;
    const size_t k = cell.size();
    int piece = -1;
    for (size_t p = 0; p < C.patches.size() && piece < 0; ++p) {
      bool all = true;
      for (int v : cell) all = all && piece_refined[p].count(refinedOf(v));
      for (size_t j = 0; j < k && all; ++j) {  // and its chords' midpoints (two cells can share all corners)
        auto key = std::minmax(cell[j], cell[(j + 1) % k]);
        if (auto it = chord_halves.find(key); it != chord_halves.end())
          all = piece_refined[p].count(C.refined.curve_vertices[size_t(it->second[0])].back()) > 0;
      }
      if (all) piece = int(p);
    }
    if (piece < 0) return R::failure(where + ": a cell of its disk is no piece of the disk cut along its chords");
    const TriMesh& cm = C.patches[size_t(piece)].mesh;
    std::vector<int> loop = boundary_loops(cm).front();
    auto map = map_to_circle(cm, loop.front());
    if (!map) return R::failure(where + ": mapping a cell onto the circle: " + map.error);
    if (!map.value.flipped.empty()) return R::failure(where + ": " + std::to_string(map.value.flipped.size()) + " triangles flip in a cell's map");
    UvLocator loc(cm, map.value.uv);
    std::vector<std::pair<int, Eigen::Vector2d>> mids;  // per side: midpoint node, its uv in the cell's map
    for (size_t j = 0; j < k; ++j) {
      const int a = cell[j], b = cell[(j + 1) % k];
      auto key = std::minmax(a, b);
      if (isSide(a, b)) {
        const EdgePathArc& e = arcs.arcs()[size_t(side_arc[size_t(b == (a + 1) % n ? a : b)])];
        mids.push_back({e.mid, uvOnLoop(cm, loop, map.value.uv, position(*d.input, sink.node(e.mid)))});
      } else {
        const int r = C.refined.curve_vertices[size_t(chord_halves[key][0])].back();
        const auto& vr = C.patches[size_t(piece)].vertex_refined;
        const long v = std::find(vr.begin(), vr.end(), r) - vr.begin();
        mids.push_back({chord_mid[key], map.value.uv[size_t(v)]});
      }
    }
    // The centre: the mean of the midpoints in the cell's map, else (a spoke's walk failing on
    // a sliver triangle) the map's centre or a point between.
    Eigen::Vector2d mean(0, 0);
    for (auto& m : mids) mean += m.second / double(k);
    std::string error;
    bool drawn = false;
    const Eigen::Vector2d jog(0.7071e-4, 0.3183e-4);  // off a line of mesh vertices through the centre
    for (const Eigen::Vector2d& c_uv : {Eigen::Vector2d(mean + jog), Eigen::Vector2d(jog), Eigen::Vector2d(mean / 2 + jog)}) {
      auto centre = loc.locate(c_uv);
      if (!centre) {
        error = centre.error;
        continue;
      }
      std::vector<SurfaceCurve> spokes;
      for (auto& m : mids) {
        auto spoke = segmentTo(loc, c_uv, m.second);
        if (!spoke) break;
        spokes.push_back(std::move(spoke.value));
      }
      if (spokes.size() < mids.size()) {
        error = "a spoke leaves the cell's map";
        continue;
      }
      auto toInput = [&](const SurfaceCurve& c) { return d.toInput(to_original(disk, C, piece, c)); };
      const int cn = sink.addNode(d.toInput(to_original(disk, C, piece, centre.value)), false);
      for (size_t j = 0; j < k; ++j) sink.addArc(toInput(spokes[j]), cn, mids[j].first, false);
      drawn = true;
      break;
    }
    if (!drawn) return R::failure(where + ": a cell's centre and spokes: " + error);
  }
  return R::success(out);
}

}  // namespace isoquad::general
