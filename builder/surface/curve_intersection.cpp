#include "surface/curve_intersection.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace isoquad {

using OpenMesh::FaceHandle;

namespace {

constexpr double kEps = 1e-10;

struct Segment {
  size_t index;
  SurfacePoint p, q;
};

std::vector<Segment> segments(const SurfaceCurve& c) {
  std::vector<Segment> out;
  size_t n = c.points.size();
  size_t segs = c.closed ? n : (n == 0 ? 0 : n - 1);
  for (size_t i = 0; i < segs; ++i) out.push_back({i, c.points[i], c.points[(i + 1) % n]});
  return out;
}

// Faces holding a whole segment (two when it runs along an interior edge).
std::vector<FaceHandle> segment_faces(const TriMesh& m, const Segment& s) {
  std::vector<FaceHandle> out;
  std::array<double, 3> tmp;
  for (FaceHandle f : incident_faces(m, s.p))
    if (barycentric_in_face(m, s.q, f, tmp)) out.push_back(f);
  return out;
}

}  // namespace

std::vector<CurveCrossing> intersect_curves(const TriMesh& mesh, const SurfaceCurve& a, const SurfaceCurve& b) {
  std::vector<Segment> sa = segments(a), sb = segments(b);
  std::map<int, std::vector<size_t>> by_face;  // face -> segments of a inside it
  for (size_t i = 0; i < sa.size(); ++i)
    for (FaceHandle f : segment_faces(mesh, sa[i])) by_face[f.idx()].push_back(i);

  std::vector<CurveCrossing> out;
  auto add = [&](FaceHandle f, const std::array<double, 3>& bary, double pa, double pb) {
    SurfacePoint p = from_barycentric(mesh, f, bary, 1e-9);
    for (const CurveCrossing& c : out)
      if (same_point(mesh, c.point, p, 1e-9)) return;
    out.push_back({p, pa, pb});
  };
  for (const Segment& s : sb) {
    for (FaceHandle f : segment_faces(mesh, s)) {
      auto it = by_face.find(f.idx());
      if (it == by_face.end()) continue;
      // Barycentrics (b1, b2) are affine coordinates of the face: intersections are preserved.
      std::array<double, 3> q0, q1;
      barycentric_in_face(mesh, s.p, f, q0);
      barycentric_in_face(mesh, s.q, f, q1);
      for (size_t ia : it->second) {
        std::array<double, 3> p0, p1;
        barycentric_in_face(mesh, sa[ia].p, f, p0);
        barycentric_in_face(mesh, sa[ia].q, f, p1);
        double dx = p1[1] - p0[1], dy = p1[2] - p0[2], ex = q1[1] - q0[1], ey = q1[2] - q0[2];
        double wx = q0[1] - p0[1], wy = q0[2] - p0[2];
        double den = dx * ey - dy * ex;
        auto lerp = [](const std::array<double, 3>& x, const std::array<double, 3>& y, double t) {
          return std::array<double, 3>{x[0] + t * (y[0] - x[0]), x[1] + t * (y[1] - x[1]), x[2] + t * (y[2] - x[2])};
        };
        if (std::abs(den) > kEps * (std::abs(dx) + std::abs(dy)) * (std::abs(ex) + std::abs(ey))) {
          double t = (wx * ey - wy * ex) / den, u = (wx * dy - wy * dx) / den;
          if (t < -kEps || t > 1 + kEps || u < -kEps || u > 1 + kEps) continue;
          t = std::clamp(t, 0.0, 1.0);
          u = std::clamp(u, 0.0, 1.0);
          add(f, lerp(p0, p1, t), double(sa[ia].index) + t, double(s.index) + u);
          continue;
        }
        // Parallel: if collinear, every end point lying on the other segment is a meeting point.
        double dd = dx * dx + dy * dy, ee = ex * ex + ey * ey;
        if (dd <= 0 || ee <= 0) continue;
        if (std::abs(wx * dy - wy * dx) > kEps * std::sqrt(dd)) continue;
        for (double t : {((q0[1] - p0[1]) * dx + (q0[2] - p0[2]) * dy) / dd,
                         ((q1[1] - p0[1]) * dx + (q1[2] - p0[2]) * dy) / dd})
          if (t >= -kEps && t <= 1 + kEps) {
            t = std::clamp(t, 0.0, 1.0);
            auto pt = lerp(p0, p1, t);
            double u = ((pt[1] - q0[1]) * ex + (pt[2] - q0[2]) * ey) / ee;
            add(f, pt, double(sa[ia].index) + t, double(s.index) + std::clamp(u, 0.0, 1.0));
          }
        for (double u : {((p0[1] - q0[1]) * ex + (p0[2] - q0[2]) * ey) / ee,
                         ((p1[1] - q0[1]) * ex + (p1[2] - q0[2]) * ey) / ee})
          if (u >= -kEps && u <= 1 + kEps) {
            u = std::clamp(u, 0.0, 1.0);
            auto pt = lerp(q0, q1, u);
            double t = ((pt[1] - p0[1]) * dx + (pt[2] - p0[2]) * dy) / dd;
            add(f, pt, double(sa[ia].index) + std::clamp(t, 0.0, 1.0), double(s.index) + u);
          }
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const CurveCrossing& x, const CurveCrossing& y) { return x.param_a < y.param_a; });
  return out;
}

SurfaceCurve insert_points(const TriMesh& mesh, const SurfaceCurve& c, std::vector<std::pair<double, SurfacePoint>> at) {
  std::sort(at.begin(), at.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  SurfaceCurve out;
  out.closed = c.closed;
  auto push = [&](const SurfacePoint& p) {
    if (out.points.empty() || !same_point(mesh, out.points.back(), p)) out.points.push_back(p);
  };
  size_t k = 0;
  for (size_t i = 0; i < c.points.size(); ++i) {
    push(c.points[i]);
    while (k < at.size() && at[k].first < double(i + 1)) push(at[k++].second);
  }
  while (k < at.size()) push(at[k++].second);
  if (out.closed && out.points.size() > 1 && same_point(mesh, out.points.front(), out.points.back())) out.points.pop_back();
  return out;
}

std::pair<SurfaceCurve, SurfaceCurve> with_crossings(const TriMesh& mesh, const SurfaceCurve& a, const SurfaceCurve& b) {
  std::vector<std::pair<double, SurfacePoint>> in_a, in_b;
  for (const CurveCrossing& x : intersect_curves(mesh, a, b)) {
    in_a.emplace_back(x.param_a, x.point);
    in_b.emplace_back(x.param_b, x.point);
  }
  return {insert_points(mesh, a, std::move(in_a)), insert_points(mesh, b, std::move(in_b))};
}

}  // namespace isoquad
