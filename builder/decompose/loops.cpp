// Boundary loops, closed sharp curves and corner loops, and their matching across a family.
#include "decompose/loops.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <string>

#include "surface/harmonic.h"

namespace isoquad {

namespace {

using OpenMesh::VertexHandle;

void measure(const TriMesh& mesh, MeshLoop& loop) {
  const LoopShape shape = loopShape(mesh, loop.vertices);
  loop.length = shape.length;
  loop.centroid = shape.centroid;
}

// Kind for matching: 0 boundary loop, 1 closed sharp curve, 2 corner loop.
int kindOf(const MeshLoop& l) { return isCornerLoop(l) ? 2 : l.sharp ? 1 : 0; }

const char* kindName(int k) { return k == 2 ? " corner loops" : k == 1 ? " closed sharp curves" : " boundary loops"; }

// The rims through the open sharp curves: from every unvisited side (halfedge with a face) of
// an open curve's edge, walk the region on its left: at the end vertex rotate through the
// region's faces to the next feature or boundary edge. A rim is closed when the walk returns.
Result<std::vector<MeshLoop>> cornerLoops(const TriMesh& mesh, const FeatureGraph& features) {
  using R = Result<std::vector<MeshLoop>>;
  using OpenMesh::HalfedgeHandle;
  std::vector<int> curve_of_edge(mesh.n_edges(), -1);
  for (size_t c = 0; c < features.curves.size(); ++c) {
    const FeatureCurve& fc = features.curves[c];
    const size_t n = fc.vertices.size(), edges = fc.closed ? n : n - 1;
    for (size_t i = 0; i < edges; ++i) {
      auto h = mesh.find_halfedge(VertexHandle(fc.vertices[i]), VertexHandle(fc.vertices[(i + 1) % n]));
      if (h.is_valid()) curve_of_edge[size_t(mesh.edge_handle(h).idx())] = int(c);
    }
  }
  auto wall = [&](HalfedgeHandle h) { return mesh.is_boundary(mesh.edge_handle(h)) || curve_of_edge[size_t(mesh.edge_handle(h).idx())] >= 0; };
  const std::set<int> corner_set(features.corners.begin(), features.corners.end());
  std::vector<char> visited(mesh.n_halfedges(), 0);
  std::vector<MeshLoop> out;
  for (const FeatureCurve& fc : features.curves) {
    if (fc.closed || fc.boundary) continue;
    for (size_t i = 0; i + 1 < fc.vertices.size(); ++i) {
      auto e = mesh.edge_handle(mesh.find_halfedge(VertexHandle(fc.vertices[i]), VertexHandle(fc.vertices[i + 1])));
      for (int side = 0; side < 2; ++side) {
        const HalfedgeHandle start = mesh.halfedge_handle(e, side);
        if (visited[size_t(start.idx())] || !mesh.face_handle(start).is_valid()) continue;
        MeshLoop l;
        l.sharp = true;
        std::set<int> edges_seen;
        bool boundary = false;
        HalfedgeHandle h = start;
        do {
          visited[size_t(h.idx())] = 1;
          const int v = mesh.from_vertex_handle(h).idx();
          if (!edges_seen.insert(mesh.edge_handle(h).idx()).second)
          {
            const Vec3& p = mesh.point(VertexHandle(v));
            char at[96];
            std::snprintf(at, sizeof at, "(%.4g, %.4g, %.4g)", p[0], p[1], p[2]);
            return R::failure("an open sharp curve runs inside a face with the face on both of its sides (the rim through vertex " +
                              std::to_string(v) + " at " + at + " runs along both): no layout template for it");
          }
          boundary = boundary || mesh.is_boundary(mesh.edge_handle(h));
          l.vertices.push_back(v);
          HalfedgeHandle next = mesh.next_halfedge_handle(h);
          for (size_t turns = 0; !wall(next) && turns < mesh.n_halfedges(); ++turns)
            next = mesh.next_halfedge_handle(mesh.opposite_halfedge_handle(next));
          h = next;
        } while (h != start && l.vertices.size() <= mesh.n_halfedges());
        if (boundary)
          return R::failure("the rim through open sharp curves at vertex " + std::to_string(l.vertices.front()) +
                            " also runs along the mesh boundary: no layout template for a face bounded by both");
        std::set<int> seen;
        for (int v : l.vertices) {
          if (!seen.insert(v).second)
            return R::failure("the rim of a face passes vertex " + std::to_string(v) + " twice (a face touching itself): no layout template for it");
          if (corner_set.count(v)) l.corners.push_back(v);
        }
        // Start at the corner of lowest id (a fixed rule; an instance is rotated to the reference's order).
        if (!l.corners.empty()) {
          const int first = *std::min_element(l.corners.begin(), l.corners.end());
          std::rotate(l.vertices.begin(), std::find(l.vertices.begin(), l.vertices.end(), first), l.vertices.end());
          std::rotate(l.corners.begin(), std::find(l.corners.begin(), l.corners.end(), first), l.corners.end());
        }
        for (int c : l.corners) l.corner_points.push_back(mesh.point(VertexHandle(c)));
        measure(mesh, l);
        out.push_back(std::move(l));
      }
    }
  }
  return R::success(std::move(out));
}

// Rotates corner loop `l` so that corner k is the one nearest the reference's corner k.
std::string alignCorners(MeshLoop& l, const MeshLoop& ref, size_t id) {
  const size_t n = l.corners.size();
  const std::string name = "corner loop " + std::to_string(id);
  if (n != ref.corner_points.size())
    return name + " has " + std::to_string(n) + " corners, the reference's has " + std::to_string(ref.corner_points.size());
  auto nearest = [&](const Vec3& q) {
    size_t best = 0;
    for (size_t k = 1; k < n; ++k)
      if ((l.corner_points[k] - q).norm() < (l.corner_points[best] - q).norm()) best = k;
    return best;
  };
  const size_t first = nearest(ref.corner_points[0]);
  for (size_t k = 1; k < n; ++k)
    if (nearest(ref.corner_points[k]) != (first + k) % n)
      return name + ": its corner nearest the reference's corner " + std::to_string(k) + " is not the " + std::to_string(k) +
             "-th after the one nearest corner 0 (corners swapped or the rim runs the other way)";
  std::rotate(l.corners.begin(), l.corners.begin() + long(first), l.corners.end());
  std::rotate(l.corner_points.begin(), l.corner_points.begin() + long(first), l.corner_points.end());
  std::rotate(l.vertices.begin(), std::find(l.vertices.begin(), l.vertices.end(), l.corners[0]), l.vertices.end());
  return "";
}

}  // namespace

LoopShape closedPolylineShape(const std::vector<Vec3>& points) {
  LoopShape s;
  Vec3 sum(0, 0, 0);
  for (size_t i = 0; i < points.size(); ++i) {
    const Vec3& a = points[i];
    const Vec3& b = points[(i + 1) % points.size()];
    const double l = (b - a).norm();
    sum += 0.5 * l * (a + b);
    s.length += l;
  }
  s.centroid = s.length > 0 ? Vec3(sum / s.length) : sum;
  return s;
}

LoopShape loopShape(const TriMesh& mesh, const std::vector<int>& loop) {
  std::vector<Vec3> p;
  p.reserve(loop.size());
  for (int v : loop) p.push_back(mesh.point(OpenMesh::VertexHandle(v)));
  return closedPolylineShape(p);
}

Result<std::vector<MeshLoop>> meshLoops(const TriMesh& mesh, const FeatureGraph& features) {
  using R = Result<std::vector<MeshLoop>>;
  std::vector<MeshLoop> out;
  for (auto& vs : boundary_loops(mesh)) {
    MeshLoop l;
    l.vertices = std::move(vs);
    measure(mesh, l);
    out.push_back(std::move(l));
  }
  for (const FeatureCurve& c : features.curves) {
    if (c.boundary || !c.closed) continue;
    MeshLoop l;
    l.sharp = true;
    l.vertices = c.vertices;
    measure(mesh, l);
    out.push_back(std::move(l));
  }
  auto corner = cornerLoops(mesh, features);
  if (!corner) return R::failure(corner.error);
  for (auto& l : corner.value) out.push_back(std::move(l));
  return R::success(std::move(out));
}

Result<std::vector<MeshLoop>> matchLoops(std::vector<MeshLoop> loops, const std::vector<MeshLoop>& reference) {
  using R = Result<std::vector<MeshLoop>>;
  auto count = [](const std::vector<MeshLoop>& v, int kind) {
    size_t n = 0;
    for (auto& l : v) n += kindOf(l) == kind;
    return n;
  };
  for (int kind : {0, 1, 2})
    if (count(loops, kind) != count(reference, kind))
      return R::failure(std::string("feature graph differs from the reference: ") + std::to_string(count(loops, kind)) +
                        kindName(kind) + ", reference has " + std::to_string(count(reference, kind)));
  std::vector<Vec3> c, rc;
  std::vector<double> len, rlen;
  std::vector<int> kind, rkind;
  for (auto& l : loops) c.push_back(l.centroid), len.push_back(l.length), kind.push_back(kindOf(l));
  for (auto& l : reference) rc.push_back(l.centroid), rlen.push_back(l.length), rkind.push_back(kindOf(l));
  auto m = matchByCentroidAndLength(c, len, rc, rlen, kind, rkind);
  if (!m) return R::failure("cannot match the loops to the reference's: " + m.error);
  std::vector<MeshLoop> out(reference.size());
  for (size_t r = 0; r < reference.size(); ++r) {
    out[r] = loops[size_t(m.value[r])];
    if (isCornerLoop(out[r]))
      if (auto e = alignCorners(out[r], reference[r], r); !e.empty()) return R::failure(e);
  }
  return R::success(std::move(out));
}

namespace {

// The assignment (rows to distinct columns, n x n) of least total cost (Hungarian method,
// Kuhn-Munkres with potentials, O(n^3)); cost infinity: not allowed. Empty when none is finite.
std::vector<int> leastCostAssignment(const std::vector<std::vector<double>>& cost) {
  const size_t n = cost.size();
  const double big = 1e300;
  std::vector<double> u(n + 1, 0), v(n + 1, 0);
  std::vector<size_t> p(n + 1, 0), way(n + 1, 0);  // p[j]: the row assigned to column j (1-based, 0: none)
  for (size_t i = 1; i <= n; ++i) {
    p[0] = i;
    size_t j0 = 0;
    std::vector<double> minv(n + 1, INFINITY);
    std::vector<char> used(n + 1, 0);
    do {
      used[j0] = 1;
      const size_t i0 = p[j0];
      double delta = INFINITY;
      size_t j1 = 0;
      for (size_t j = 1; j <= n; ++j) {
        if (used[j]) continue;
        const double c = std::min(cost[i0 - 1][j - 1], big);
        if (const double cur = c - u[i0] - v[j]; cur < minv[j]) minv[j] = cur, way[j] = j0;
        if (minv[j] < delta) delta = minv[j], j1 = j;
      }
      for (size_t j = 0; j <= n; ++j)
        if (used[j]) u[p[j]] += delta, v[j] -= delta;
        else minv[j] -= delta;
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const size_t j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0);
  }
  std::vector<int> row_col(n, -1);
  for (size_t j = 1; j <= n; ++j)
    if (p[j]) {
      if (!(cost[p[j] - 1][j - 1] < INFINITY)) return {};
      row_col[p[j] - 1] = int(j - 1);
    }
  return row_col;
}

}  // namespace

Result<std::vector<int>> matchByCentroidAndLength(const std::vector<Vec3>& centroids, const std::vector<double>& lengths,
                                                  const std::vector<Vec3>& ref_centroids,
                                                  const std::vector<double>& ref_lengths, const std::vector<int>& kinds,
                                                  const std::vector<int>& ref_kinds) {
  using R = Result<std::vector<int>>;
  auto cost = [&](size_t r, size_t i) -> double {
    if (!kinds.empty() && kinds[i] != ref_kinds[r]) return INFINITY;
    return (centroids[i] - ref_centroids[r]).norm() + std::abs(lengths[i] - ref_lengths[r]) / (2 * M_PI);
  };
  std::vector<int> out(ref_centroids.size(), -1), taken(centroids.size(), -1);
  std::string conflict;
  for (size_t r = 0; r < ref_centroids.size() && conflict.empty(); ++r) {
    double best = std::numeric_limits<double>::infinity();
    int bi = -1;
    for (size_t i = 0; i < centroids.size(); ++i)
      if (const double d = cost(r, i); d < best) best = d, bi = int(i);
    if (bi < 0) return R::failure("no candidate for reference loop " + std::to_string(r));
    if (taken[size_t(bi)] >= 0) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "loop %d (centroid %.4g %.4g %.4g, length %.4g) is the nearest to both reference loops %d and %zu",
                    bi, centroids[size_t(bi)][0], centroids[size_t(bi)][1], centroids[size_t(bi)][2], lengths[size_t(bi)],
                    taken[size_t(bi)], r);
      conflict = buf;
      break;
    }
    taken[size_t(bi)] = int(r);
    out[r] = bi;
  }
  if (conflict.empty()) return R::success(std::move(out));
  // Two reference loops nearest to one candidate (coaxial rims that shift along their axis
  // between instances): the one-to-one matching of least total cost, when it is plausible — no
  // loop moved or changed size by more than its own radius (length / 2 pi), beyond which a
  // candidate is no longer the same loop displaced. Where every loop has its own nearest
  // candidate, that is the least-cost matching too, so the result is the same as above.
  if (centroids.size() != ref_centroids.size()) return R::failure(conflict);
  std::vector<std::vector<double>> c(ref_centroids.size(), std::vector<double>(centroids.size()));
  for (size_t r = 0; r < c.size(); ++r)
    for (size_t i = 0; i < centroids.size(); ++i) c[r][i] = cost(r, i);
  const std::vector<int> m = leastCostAssignment(c);
  if (m.empty()) return R::failure(conflict);
  for (size_t r = 0; r < m.size(); ++r)
    if (c[r][size_t(m[r])] > ref_lengths[r] / (2 * M_PI)) return R::failure(conflict);
  return R::success(m);
}

SurfaceCurve loopCurve(const MeshLoop& loop) {
  SurfaceCurve c;
  c.closed = true;
  for (int v : loop.vertices) c.points.push_back(SurfacePoint::at_vertex(OpenMesh::VertexHandle(v)));
  return c;
}

double loopPosition(const TriMesh& m, const std::unordered_map<int, int>& at, size_t n, const SurfacePoint& p) {
  if (p.is_vertex()) {
    auto it = at.find(p.index);
    return it == at.end() ? -1 : it->second;
  }
  if (!p.is_edge()) return -1;
  auto h = m.halfedge_handle(OpenMesh::EdgeHandle(p.index), 0);
  auto a = at.find(m.from_vertex_handle(h).idx()), b = at.find(m.to_vertex_handle(h).idx());
  if (a == at.end() || b == at.end()) return -1;
  if (size_t(b->second) == (a->second + 1) % n) return a->second + p.t;
  if (size_t(a->second) == (b->second + 1) % n) return b->second + (1 - p.t);
  return -1;
}

std::vector<int> loopPiece(const std::vector<int>& loop, int a, int b) {
  const size_t n = loop.size();
  size_t i = size_t(std::find(loop.begin(), loop.end(), a) - loop.begin());
  std::vector<int> side{loop[i]};
  do i = (i + 1) % n, side.push_back(loop[i]);
  while (loop[i] != b);
  return side;
}

}  // namespace isoquad
