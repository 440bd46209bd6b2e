// Loop frames and nodes at recorded world directions around a loop's centroid.
#include "decompose/cuboid/loop_nodes.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace isoquad {

namespace {

Eigen::Vector3d E(const Vec3& p) { return {p[0], p[1], p[2]}; }
Vec3 V(const Eigen::Vector3d& p) { return Vec3(p.x(), p.y(), p.z()); }

// Angle in [0, 2 pi).
double wrapPositive(double a) {
  a = std::fmod(a, 2 * M_PI);
  return a < 0 ? a + 2 * M_PI : a;
}

}  // namespace

Result<LoopFrame> loopFrame(const TriMesh& mesh, const std::vector<int>& loop, const std::string& name) {
  using R = Result<LoopFrame>;
  const size_t n = loop.size();
  if (n < 3) return R::failure(name + ": a loop needs at least 3 vertices (has " + std::to_string(n) + ")");
  auto at = [&](size_t i) { return E(mesh.point(OpenMesh::VertexHandle(loop[i % n]))); };
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double total = 0;
  for (size_t i = 0; i < n; ++i) {
    const double l = (at(i + 1) - at(i)).norm();
    sum += 0.5 * l * (at(i) + at(i + 1));
    total += l;
  }
  if (!(total > 0)) return R::failure(name + ": the loop has zero length");
  const Eigen::Vector3d c = sum / total;
  // Second moment of the polyline itself (not of its vertices), so uneven sampling does not tilt the plane.
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  Eigen::Vector3d area = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d a = at(i) - c, b = at(i + 1) - c;
    const double l = (b - a).norm();
    cov += l * ((a * a.transpose() + b * b.transpose()) / 3.0 + (a * b.transpose() + b * a.transpose()) / 6.0);
    area += 0.5 * a.cross(b);
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  Eigen::Vector3d normal = es.eigenvectors().col(0);
  if (!(area.norm() > 1e-12 * total * total))
    return R::failure(name + ": the loop encloses no area in its best-fit plane (no orientation)");
  if (normal.dot(area) < 0) normal = -normal;
  LoopFrame f;
  f.centroid = V(c);
  f.normal = V(normal.normalized());
  return R::success(f);
}

Result<Vec3> loopDirection(const LoopFrame& frame, const Vec3& p, const std::string& name) {
  Vec3 d = p - frame.centroid;
  d -= frame.normal * d.dot(frame.normal);
  if (!(d.norm() > 1e-12 * (p - frame.centroid).norm()) || d.norm() == 0)
    return Result<Vec3>::failure(name + ": the point lies on the loop's axis (no direction around the centroid)");
  return Result<Vec3>::success(d.normalized());
}

std::vector<Vec3> loopAxisDirections(const LoopFrame& frame) {
  const Vec3 axes[3] = {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  int best = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(axes[k].dot(frame.normal)) < std::abs(axes[best].dot(frame.normal)) - 1e-9) best = k;
  Vec3 e1 = axes[best] - frame.normal * axes[best].dot(frame.normal);
  e1.normalize();
  const Vec3 e2 = frame.normal.cross(e1).normalized();
  return {e1, e2, -e1, -e2};
}

Result<std::vector<SurfacePoint>> loopNodesFromDirections(const TriMesh& mesh, const std::vector<int>& loop,
                                                          const std::vector<Vec3>& directions, const std::string& name) {
  using R = Result<std::vector<SurfacePoint>>;
  auto frame = loopFrame(mesh, loop, name);
  if (!frame) return R::failure(frame.error);
  const Vec3 c = frame.value.centroid, nrm = frame.value.normal;
  const Vec3 e1 = loopAxisDirections(frame.value)[0], e2 = nrm.cross(e1);
  const size_t n = loop.size();
  std::vector<Eigen::Vector2d> q(n);  // loop vertices in the plane, centroid at the origin
  std::vector<double> theta(n);
  for (size_t i = 0; i < n; ++i) {
    const Vec3 d = mesh.point(OpenMesh::VertexHandle(loop[i])) - c;
    q[i] = Eigen::Vector2d(d.dot(e1), d.dot(e2));
    if (q[i].norm() == 0) return R::failure(name + ": loop vertex " + std::to_string(loop[i]) + " lies on the loop's axis");
    theta[i] = std::atan2(q[i].y(), q[i].x());
  }
  // Star-shaped around the centroid <=> every edge turns the angle forward (the normal is oriented so the loop runs counter-clockwise).
  std::vector<double> step(n);
  double turned = 0;
  for (size_t i = 0; i < n; ++i) {
    step[i] = std::remainder(theta[(i + 1) % n] - theta[i], 2 * M_PI);
    if (!(step[i] > 0))
      return R::failure(name + ": the loop is not star-shaped around its centroid in its best-fit plane (the angle turns back at vertex " +
                        std::to_string(loop[(i + 1) % n]) + "): no unique loop point per direction");
    turned += step[i];
  }
  if (std::abs(turned - 2 * M_PI) > 1e-6)
    return R::failure(name + ": the loop winds " + std::to_string(turned / (2 * M_PI)) + " times around its centroid, not once");
  std::vector<SurfacePoint> out;
  for (size_t k = 0; k < directions.size(); ++k) {
    Vec3 d = directions[k] - nrm * directions[k].dot(nrm);
    if (!(d.norm() > 1e-3 * directions[k].norm()))
      return R::failure(name + ": recorded direction " + std::to_string(k) + " is (nearly) normal to the loop's plane");
    const Eigen::Vector2d r(d.dot(e1), d.dot(e2));
    const double phi = std::atan2(r.y(), r.x());
    // The edge whose angular interval holds phi; phi a round-off below a vertex's angle (a
    // direction through a vertex: the axis points of CAD circles) counts as on that vertex.
    auto holds = [&](size_t i) {
      const double a = wrapPositive(phi - theta[i]);
      return a < step[i] || a > 2 * M_PI - 1e-9;
    };
    size_t i = 0;
    while (i < n && !holds(i)) ++i;
    if (i == n) return R::failure(name + ": direction " + std::to_string(k) + " falls between the loop's edges (round-off)");
    const Eigen::Vector2d a = q[i], b = q[(i + 1) % n];
    auto cross = [](const Eigen::Vector2d& x, const Eigen::Vector2d& y) { return x.x() * y.y() - x.y() * y.x(); };
    const double den = cross(b - a, r);
    double t = den != 0 ? -cross(a, r) / den : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    auto h = mesh.find_halfedge(OpenMesh::VertexHandle(loop[i]), OpenMesh::VertexHandle(loop[(i + 1) % n]));
    if (!h.is_valid())
      return R::failure(name + ": loop vertices " + std::to_string(loop[i]) + " and " + std::to_string(loop[(i + 1) % n]) +
                        " are consecutive but share no edge");
    const auto e = mesh.edge_handle(h);
    const bool forward = mesh.halfedge_handle(e, 0) == h;
    out.push_back(canonical(mesh, SurfacePoint::on_edge(e, forward ? t : 1 - t)));
  }
  return R::success(std::move(out));
}

}  // namespace isoquad
