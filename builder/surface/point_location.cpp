#include "surface/point_location.h"

#include <algorithm>
#include <cmath>

namespace isoquad {

using OpenMesh::EdgeHandle;
using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;

UvLocator::UvLocator(const TriMesh& mesh, std::vector<Eigen::Vector2d> uv) : mesh_(&mesh), uv_(std::move(uv)) {
  Eigen::Vector2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  for (const auto& p : uv_) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  if (uv_.empty() || uv_.size() != mesh.n_vertices() || !lo.allFinite() || !hi.allFinite()) {
    uv_.clear();
    return;
  }
  Eigen::Vector2d ext = (hi - lo).cwiseMax(1e-12);
  double per_cell = std::sqrt(ext.x() * ext.y() / std::max<size_t>(1, mesh.n_faces()));
  nx_ = std::clamp(int(ext.x() / per_cell), 1, 2048);
  ny_ = std::clamp(int(ext.y() / per_cell), 1, 2048);
  lo_ = lo;
  cell_ = Eigen::Vector2d(ext.x() / nx_, ext.y() / ny_);
  cells_.assign(size_t(nx_) * ny_, {});
  for (FaceHandle f : mesh.faces()) {
    auto c = face_corners(mesh, f);
    Eigen::Vector2d a = uv_[c[0].idx()], b = uv_[c[1].idx()], d = uv_[c[2].idx()];
    Eigen::Vector2d flo = a.cwiseMin(b).cwiseMin(d), fhi = a.cwiseMax(b).cwiseMax(d);
    int x0 = std::clamp(int((flo.x() - lo_.x()) / cell_.x()), 0, nx_ - 1);
    int x1 = std::clamp(int((fhi.x() - lo_.x()) / cell_.x()), 0, nx_ - 1);
    int y0 = std::clamp(int((flo.y() - lo_.y()) / cell_.y()), 0, ny_ - 1);
    int y1 = std::clamp(int((fhi.y() - lo_.y()) / cell_.y()), 0, ny_ - 1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) cells_[size_t(y) * nx_ + x].push_back(f.idx());
  }
}

std::vector<int> UvLocator::candidates(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) const {
  std::vector<int> out;
  if (uv_.empty()) return out;
  int x0 = std::clamp(int(std::floor((lo.x() - lo_.x()) / cell_.x())), 0, nx_ - 1);
  int x1 = std::clamp(int(std::floor((hi.x() - lo_.x()) / cell_.x())), 0, nx_ - 1);
  int y0 = std::clamp(int(std::floor((lo.y() - lo_.y()) / cell_.y())), 0, ny_ - 1);
  int y1 = std::clamp(int(std::floor((hi.y() - lo_.y()) / cell_.y())), 0, ny_ - 1);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) out.insert(out.end(), cells_[size_t(y) * nx_ + x].begin(), cells_[size_t(y) * nx_ + x].end());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Eigen::Vector2d UvLocator::image(const SurfacePoint& p) const {
  if (uv_.empty() || !is_valid(*mesh_, p)) return Eigen::Vector2d(NAN, NAN);
  switch (p.kind) {
    case SurfacePoint::Kind::Vertex:
      return uv_[p.index];
    case SurfacePoint::Kind::Edge: {
      HalfedgeHandle h = mesh_->halfedge_handle(EdgeHandle(p.index), 0);
      return (1 - p.t) * uv_[mesh_->from_vertex_handle(h).idx()] + p.t * uv_[mesh_->to_vertex_handle(h).idx()];
    }
    case SurfacePoint::Kind::Face: {
      auto c = face_corners(*mesh_, FaceHandle(p.index));
      return p.bary[0] * uv_[c[0].idx()] + p.bary[1] * uv_[c[1].idx()] + p.bary[2] * uv_[c[2].idx()];
    }
  }
  return Eigen::Vector2d::Zero();
}

Result<SurfacePoint> UvLocator::locate(const Eigen::Vector2d& q, double tol) const {
  using R = Result<SurfacePoint>;
  if (uv_.empty()) return R::failure("the map has no valid uv coordinates");
  if (!q.allFinite()) return R::failure("query point is not finite");
  int best = -1;
  std::array<double, 3> best_b{};
  double best_min = -INFINITY;
  // Of the triangles containing q (several when q is on an edge), keep the most interior one;
  // slightly outside within tol counts too, for points on the domain's border.
  for (int fi : candidates(q, q)) {
    auto c = face_corners(*mesh_, FaceHandle(fi));
    Eigen::Vector2d a = uv_[c[0].idx()], b = uv_[c[1].idx()], d = uv_[c[2].idx()];
    double area = (b - a).x() * (d - a).y() - (b - a).y() * (d - a).x();
    if (!(std::abs(area) > 0.0)) continue;
    auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); };
    std::array<double, 3> w{cross(b - q, d - q) / area, cross(d - q, a - q) / area, 0.0};
    w[2] = 1.0 - w[0] - w[1];
    double mn = std::min({w[0], w[1], w[2]});
    if (mn > best_min) best_min = mn, best = fi, best_b = w;
  }
  if (best < 0 || best_min < -tol) return R::failure("point (" + std::to_string(q.x()) + ", " + std::to_string(q.y()) +
                                                     ") lies outside the map's domain");
  return R::success(from_barycentric(*mesh_, FaceHandle(best), best_b, 1e-9));
}

namespace {

// The vertex that edge points a and b (on different edges) have in common, -1 when none.
int commonVertex(const TriMesh& mesh, const SurfacePoint& a, const SurfacePoint& b) {
  if (!a.is_edge() || !b.is_edge() || a.index == b.index) return -1;
  const HalfedgeHandle ha = mesh.halfedge_handle(EdgeHandle(a.index), 0), hb = mesh.halfedge_handle(EdgeHandle(b.index), 0);
  for (auto va : {mesh.from_vertex_handle(ha), mesh.to_vertex_handle(ha)})
    for (auto vb : {mesh.from_vertex_handle(hb), mesh.to_vertex_handle(hb)})
      if (va == vb) return va.idx();
  return -1;
}

// A segment that passes a vertex closer than the intersection tests resolve can cross the edges
// round it inconsistently (one edge's crossing inside its tolerance, the next one's outside, or
// an end located a hair inside an edge of that vertex), so two consecutive points lie on elements
// of the vertex that share no face. Such a pair is joined through the vertex when one of them is
// within kNearVertex of it (barycentric units: a millionth of an edge is rounding, a ten-thousandth
// still far below anything a layout draws); a neighbouring crossing that is that vertex within
// kNearVertex is then redundant and dropped where the curve stays connected without it.
void joinThroughNearVertices(const TriMesh& mesh, SurfaceCurve& c) {
  constexpr double kNearVertex = 1e-4;
  auto& p = c.points;
  for (size_t i = 0; i + 1 < p.size(); ++i) {
    if (common_face(mesh, p[i], p[i + 1]).is_valid()) continue;
    bool found = false;
    SurfacePoint via;
    for (const SurfacePoint& q : {p[i], p[i + 1]}) {
      const SurfacePoint v = canonical(mesh, q, kNearVertex);
      if (v.is_vertex() && common_face(mesh, p[i], v).is_valid() && common_face(mesh, v, p[i + 1]).is_valid()) {
        via = v, found = true;
        break;
      }
    }
    if (!found) continue;
    p.insert(p.begin() + long(i + 1), via);
    // Now p[i], via, p[i + 2]: an interior neighbour that is the vertex within kNearVertex goes.
    if (i + 3 < p.size() && same_point(mesh, canonical(mesh, p[i + 2], kNearVertex), via) && common_face(mesh, via, p[i + 3]).is_valid())
      p.erase(p.begin() + long(i + 2));
    if (i > 0 && same_point(mesh, canonical(mesh, p[i], kNearVertex), via) && common_face(mesh, p[i - 1], via).is_valid()) {
      p.erase(p.begin() + long(i));
      --i;
    }
  }
}

}  // namespace

Result<SurfaceCurve> UvLocator::inverse_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  using R = Result<SurfaceCurve>;
  auto pa = locate(a), pb = locate(b);
  if (!pa) return R::failure("segment start: " + pa.error);
  if (!pb) return R::failure("segment end: " + pb.error);
  struct Hit {
    double s;
    SurfacePoint p;
  };
  std::vector<Hit> hits;
  const Eigen::Vector2d d = b - a;
  std::vector<char> seen(mesh_->n_edges(), 0);
  for (int fi : candidates(a.cwiseMin(b), a.cwiseMax(b))) {
    for (HalfedgeHandle h : mesh_->fh_range(FaceHandle(fi))) {
      EdgeHandle e = mesh_->edge_handle(h);
      if (seen[e.idx()]) continue;
      seen[e.idx()] = 1;
      HalfedgeHandle h0 = mesh_->halfedge_handle(e, 0);
      Eigen::Vector2d p = uv_[mesh_->from_vertex_handle(h0).idx()], q = uv_[mesh_->to_vertex_handle(h0).idx()];
      Eigen::Vector2d r = q - p;
      double den = d.x() * r.y() - d.y() * r.x();
      if (std::abs(den) <= 1e-15 * d.norm() * r.norm()) continue;  // parallel: crossings come from the neighbours
      Eigen::Vector2d w = p - a;
      double s = (w.x() * r.y() - w.y() * r.x()) / den;
      double t = (w.x() * d.y() - w.y() * d.x()) / den;
      if (s <= 1e-12 || s >= 1 - 1e-12 || t < -1e-12 || t > 1 + 1e-12) continue;
      hits.push_back({s, canonical(*mesh_, SurfacePoint::on_edge(e, std::clamp(t, 0.0, 1.0)), 1e-9)});
    }
  }
  std::sort(hits.begin(), hits.end(), [](const Hit& x, const Hit& y) { return x.s < y.s; });
  SurfaceCurve curve;
  curve.points.push_back(pa.value);
  double last_s = 0.0;
  for (size_t i = 0; i < hits.size(); ++i) {
    // One crossing through a vertex shows up on every edge at that vertex: keep one, the vertex.
    size_t j = i;
    SurfacePoint pick = hits[i].p;
    while (j + 1 < hits.size() && hits[j + 1].s - hits[i].s <= 1e-9) {
      ++j;
      if (hits[j].p.is_vertex()) pick = hits[j].p;
    }
    // Crossings of two different edges at one place are that vertex even when rounding leaves
    // each a hair inside its edge (two edges meet only at a vertex): keeping one edge point
    // would drop the other, and the curve would jump over the face between them.
    if (!pick.is_vertex() && j > i)
      if (int v = commonVertex(*mesh_, hits[i].p, hits[j].p); v >= 0) pick = SurfacePoint::at_vertex(OpenMesh::VertexHandle(v));
    i = j;
    if (same_point(*mesh_, curve.points.back(), pick) || hits[i].s - last_s < 0) continue;
    curve.points.push_back(pick);
    last_s = hits[i].s;
  }
  if (!same_point(*mesh_, curve.points.back(), pb.value)) curve.points.push_back(pb.value);
  joinThroughNearVertices(*mesh_, curve);
  int broken = first_broken_segment(*mesh_, curve);
  if (broken >= 0) return R::failure("the segment leaves the map's domain (between crossings " + std::to_string(broken) +
                                     " and " + std::to_string(broken + 1) + ")");
  return R::success(std::move(curve));
}

}  // namespace isoquad
