// Boundary loops and closed sharp curves, and their matching across a family.
#include "decompose/loops.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "surface/harmonic.h"

namespace isoquad {

namespace {

void measure(const TriMesh& mesh, MeshLoop& loop) {
  Vec3 sum(0, 0, 0);
  double total = 0;
  const size_t n = loop.vertices.size();
  for (size_t i = 0; i < n; ++i) {
    Vec3 a = mesh.point(OpenMesh::VertexHandle(loop.vertices[i]));
    Vec3 b = mesh.point(OpenMesh::VertexHandle(loop.vertices[(i + 1) % n]));
    double l = (b - a).norm();
    sum += 0.5 * l * (a + b);
    total += l;
  }
  loop.length = total;
  loop.centroid = total > 0 ? sum / total : sum;
}

}  // namespace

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
    if (c.boundary) continue;
    if (!c.closed)
      return R::failure("the sharp-feature graph has an open curve (corners at vertices " +
                        std::to_string(c.vertices.front()) + " and " + std::to_string(c.vertices.back()) +
                        "): only closed sharp curves have a layout template so far");
    MeshLoop l;
    l.sharp = true;
    l.vertices = c.vertices;
    measure(mesh, l);
    out.push_back(std::move(l));
  }
  return R::success(std::move(out));
}

Result<std::vector<MeshLoop>> matchLoops(std::vector<MeshLoop> loops, const std::vector<MeshLoop>& reference) {
  using R = Result<std::vector<MeshLoop>>;
  auto count = [](const std::vector<MeshLoop>& v, bool sharp) {
    size_t n = 0;
    for (auto& l : v) n += l.sharp == sharp;
    return n;
  };
  for (bool sharp : {false, true})
    if (count(loops, sharp) != count(reference, sharp))
      return R::failure(std::string("feature graph differs from the reference: ") + std::to_string(count(loops, sharp)) +
                        (sharp ? " closed sharp curves" : " boundary loops") + ", reference has " +
                        std::to_string(count(reference, sharp)));
  std::vector<Vec3> c, rc;
  std::vector<double> len, rlen;
  std::vector<int> kind, rkind;
  for (auto& l : loops) c.push_back(l.centroid), len.push_back(l.length), kind.push_back(l.sharp);
  for (auto& l : reference) rc.push_back(l.centroid), rlen.push_back(l.length), rkind.push_back(l.sharp);
  auto m = matchByCentroidAndLength(c, len, rc, rlen, kind, rkind);
  if (!m) return R::failure("cannot match the loops to the reference's: " + m.error);
  std::vector<MeshLoop> out(reference.size());
  for (size_t r = 0; r < reference.size(); ++r) out[r] = loops[size_t(m.value[r])];
  return R::success(std::move(out));
}

Result<std::vector<int>> matchByCentroidAndLength(const std::vector<Vec3>& centroids, const std::vector<double>& lengths,
                                                  const std::vector<Vec3>& ref_centroids,
                                                  const std::vector<double>& ref_lengths, const std::vector<int>& kinds,
                                                  const std::vector<int>& ref_kinds) {
  using R = Result<std::vector<int>>;
  std::vector<int> out(ref_centroids.size(), -1), taken(centroids.size(), -1);
  for (size_t r = 0; r < ref_centroids.size(); ++r) {
    double best = std::numeric_limits<double>::infinity();
    int bi = -1;
    for (size_t i = 0; i < centroids.size(); ++i) {
      if (!kinds.empty() && kinds[i] != ref_kinds[r]) continue;
      const double d = (centroids[i] - ref_centroids[r]).norm() + std::abs(lengths[i] - ref_lengths[r]) / (2 * M_PI);
      if (d < best) best = d, bi = int(i);
    }
    if (bi < 0) return R::failure("no candidate for reference loop " + std::to_string(r));
    if (taken[size_t(bi)] >= 0) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "loop %d (centroid %.4g %.4g %.4g, length %.4g) is the nearest to both reference loops %d and %zu",
                    bi, centroids[size_t(bi)][0], centroids[size_t(bi)][1], centroids[size_t(bi)][2], lengths[size_t(bi)],
                    taken[size_t(bi)], r);
      return R::failure(buf);
    }
    taken[size_t(bi)] = int(r);
    out[r] = bi;
  }
  return R::success(std::move(out));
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

}  // namespace isoquad
