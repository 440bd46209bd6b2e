#include "transport/arc_fairing.h"

#include "surface/curve_intersection.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <Eigen/Dense>

namespace isoquad::transport {

namespace {

// Faces within `rings` vertex rings of the faces that hold p.
std::vector<OpenMesh::FaceHandle> faceRings(const TriMesh& mesh, const SurfacePoint& p, int rings) {
  std::vector<OpenMesh::FaceHandle> faces = incident_faces(mesh, p);
  std::set<int> seen;
  for (auto f : faces) seen.insert(f.idx());
  for (int r = 0; r < rings; ++r) {
    const size_t n = faces.size();
    for (size_t i = 0; i < n; ++i)
      for (auto v : mesh.fv_range(faces[i]))
        for (auto g : mesh.vf_range(v))
          if (seen.insert(g.idx()).second) faces.push_back(g);
  }
  return faces;
}

// True when the polyline does not cross or touch itself (segments that share an end aside).
// The disk map is bijective, so a run is simple on the surface when its uv polyline is.
bool isSimple(const std::vector<Eigen::Vector2d>& p) {
  auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); };
  auto meet = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
    const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a), d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
    return d1 * d2 <= 0 && d3 * d4 <= 0;
  };
  for (size_t i = 0; i + 1 < p.size(); ++i)
    for (size_t j = i + 2; j + 1 < p.size(); ++j)
      if (meet(p[i], p[i + 1], p[j], p[j + 1])) return false;
  return true;
}

bool onBoundary(const TriMesh& mesh, const SurfacePoint& p) {
  if (p.is_vertex()) return mesh.is_boundary(OpenMesh::VertexHandle(p.index));
  if (p.is_edge()) return mesh.is_boundary(OpenMesh::EdgeHandle(p.index));
  return false;
}

}  // namespace

namespace {

// The faired run's uv polyline (`fairedRun` without the trace): the run's own images where
// fairing does not apply.
std::vector<Eigen::Vector2d> fairedUv(const RegionChart& c, const RegionChart& ref, const std::vector<SurfacePoint>& run, double sigma) {
  const TriMesh& disk = *c.disk;
  const size_t n = run.size();
  std::vector<Eigen::Vector2d> uv(n);
  for (size_t i = 0; i < n; ++i) uv[i] = c.locator->image(run[i]);
  if (n < 3 || !(sigma > 0)) return uv;
  std::vector<Vec3> x(n);
  std::vector<double> s(n, 0.0);
  for (size_t i = 0; i < n; ++i) {
    x[i] = position(disk, run[i]);
    if (i) s[i] = s[i - 1] + (x[i] - x[i - 1]).norm();
  }
  const double L = s[n - 1];
  if (!(L > 0)) return uv;
  // Reference points; the boundary of the instance's disk lies a hair off the reference's
  // chords, so a point outside the reference's disk is taken at its nearest boundary point.
  Eigen::MatrixXd M(n, 4), X(n, 3);
  for (size_t i = 0; i < n; ++i) {
    auto r = ref.locator->locate(intoDisk(ref, uv[i]), 1e-9);
    if (!r) return uv;
    const Vec3 p = position(*ref.disk, r.value);
    M.row(long(i)) << p[0], p[1], p[2], 1.0;
    X.row(long(i)) << x[i][0], x[i][1], x[i][2];
  }
  // The affine part: the projection of the run's points onto the span of [reference point, 1]
  // (unique even when the run is straight or planar and the affine map itself is not).
  Eigen::RowVector4d centre = M.colwise().mean();
  centre[3] = 0;
  Eigen::MatrixXd Mc = M.rowwise() - centre;
  const double extent = Mc.leftCols(3).cwiseAbs().maxCoeff();
  if (extent > 0) Mc.leftCols(3) /= extent;
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(Mc);
  cod.setThreshold(1e-9);
  const Eigen::MatrixXd fit = Mc * cod.solve(X);
  for (size_t i = 0; i < n; ++i) x[i] -= Vec3(fit(long(i), 0), fit(long(i), 1), fit(long(i), 2));
  // The run and its point reflections through both ends (s -> -s, 2L - s): a Gaussian average
  // against them keeps each end in place and the arc's direction there.
  struct Sample { double s; Vec3 x; double w; };
  std::vector<Sample> ext;
  ext.reserve(3 * n);
  for (size_t i = 0; i < n; ++i) {
    // Each point weighs the arc length it stands for (points are unevenly spaced: they sit at
    // the edges of the instance's triangles).
    const double ds = 0.5 * ((i + 1 < n ? s[i + 1] : s[i]) - (i ? s[i - 1] : s[i]));
    ext.push_back({s[i], x[i], ds});
    ext.push_back({-s[i], 2.0 * x[0] - x[i], ds});
    ext.push_back({2 * L - s[i], 2.0 * x[n - 1] - x[i], ds});
  }
  std::sort(ext.begin(), ext.end(), [](const Sample& a, const Sample& b) { return a.s < b.s; });
  const double reach = 3 * sigma;
  std::vector<Eigen::Vector2d> faired = uv;
  size_t lo = 0;
  for (size_t i = 1; i + 1 < n; ++i) {
    while (lo < ext.size() && ext[lo].s < s[i] - reach) ++lo;
    Vec3 sum(0, 0, 0);
    double wsum = 0;
    for (size_t j = lo; j < ext.size() && ext[j].s <= s[i] + reach; ++j) {
      const double d = (ext[j].s - s[i]) / sigma;
      const double w = ext[j].w * std::exp(-0.5 * d * d);
      sum += w * ext[j].x, wsum += w;
    }
    if (!(wsum > 0)) continue;
    const Vec3 y = sum / wsum + Vec3(fit(long(i), 0), fit(long(i), 1), fit(long(i), 2));
    const SurfacePoint q = nearest_in_faces(disk, y, faceRings(disk, run[i], 2));
    // A point put onto the disk's boundary (a loop, a cut side) would make the arc touch it
    // there, a junction the cut would read as a node: it stays where it was.
    if (q.index < 0 || onBoundary(disk, q)) continue;
    const Eigen::Vector2d u = c.locator->image(q);
    if (u.allFinite()) faired[i] = u;
  }
  // A run that would cross itself (a point put back behind its neighbour) stays as it was.
  return isSimple(faired) ? faired : uv;
}

}  // namespace

std::vector<SurfacePoint> fairedRun(const RegionChart& c, const RegionChart& ref, const std::vector<SurfacePoint>& run, double sigma) {
  const std::vector<Eigen::Vector2d> uv = fairedUv(c, ref, run, sigma);
  std::vector<SurfacePoint> traced;
  for (size_t i = 0; i + 1 < uv.size(); ++i) {
    if ((uv[i + 1] - uv[i]).norm() < 1e-12) continue;
    auto seg = c.locator->inverse_segment(uv[i], uv[i + 1]);
    // Every faired point was put back on a disk face, so the trace stays in the disk; should it
    // not, the run stays as transported.
    if (!seg) return run;
    for (const SurfacePoint& q : seg.value.points)
      if (traced.empty() || !same_point(*c.disk, traced.back(), q, 1e-9)) traced.push_back(q);
  }
  if (traced.size() < 2) return run;
  traced.front() = run.front(), traced.back() = run.back();
  return traced;
}

size_t keepApart(const TriMesh& mesh, std::vector<CurveArc>& arcs, std::vector<SurfaceCurve>& as_transported) {
  if (std::all_of(as_transported.begin(), as_transported.end(), [](const SurfaceCurve& c) { return c.points.empty(); })) return 0;
  auto facesOf = [&](const SurfaceCurve& c) {
    std::set<int> f;
    for (const SurfacePoint& p : c.points)
      for (auto h : incident_faces(mesh, p)) f.insert(h.idx());
    return f;
  };
  auto atEnd = [&](const SurfaceCurve& c, const SurfacePoint& p) {
    return same_point(mesh, p, c.points.front(), 1e-7) || same_point(mesh, p, c.points.back(), 1e-7);
  };
  size_t put_back = 0;
  for (bool changed = true; changed;) {
    changed = false;
    std::map<int, std::vector<size_t>> by_face;
    for (size_t a = 0; a < arcs.size(); ++a)
      for (int f : facesOf(arcs[a].curve)) by_face[f].push_back(a);
    std::set<std::pair<size_t, size_t>> pairs;
    for (const auto& [f, list] : by_face)
      for (size_t i = 0; i < list.size(); ++i)
        for (size_t j = i + 1; j < list.size(); ++j)
          if (!as_transported[list[i]].points.empty() || !as_transported[list[j]].points.empty()) pairs.insert({list[i], list[j]});
    std::set<size_t> revert;
    for (auto [a, b] : pairs) {
      if (revert.count(a) || revert.count(b)) continue;
      const SurfaceCurve &ca = arcs[a].curve, &cb = arcs[b].curve;
      for (const CurveCrossing& x : intersect_curves(mesh, ca, cb))
        if (!atEnd(ca, x.point) || !atEnd(cb, x.point)) {
          if (!as_transported[a].points.empty()) revert.insert(a);
          if (!as_transported[b].points.empty()) revert.insert(b);
          break;
        }
    }
    for (size_t a : revert) {
      arcs[a].curve = std::move(as_transported[a]);
      as_transported[a].points.clear();
      ++put_back, changed = true;
    }
  }
  return put_back;
}

}  // namespace isoquad::transport
