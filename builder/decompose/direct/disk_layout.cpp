// The O-grid of a disk: rim nodes by the recorded frame, inner nodes and arcs in the circle map.
#include "decompose/direct/disk_layout.h"

#include "decompose/cuboid/loop_nodes.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include <Eigen/Eigenvalues>

#include "surface/point_location.h"
#include "surface/square_map.h"

namespace isoquad {

namespace {

using OpenMesh::VertexHandle;

Vec3 loopCentroid(const TriMesh& m, const std::vector<int>& loop) {
  Vec3 c(0, 0, 0);
  double total = 0;
  for (size_t i = 0; i < loop.size(); ++i) {
    const Vec3 a = m.point(VertexHandle(loop[i])), b = m.point(VertexHandle(loop[(i + 1) % loop.size()]));
    const double l = (b - a).norm();
    c += 0.5 * l * (a + b), total += l;
  }
  return total > 0 ? Vec3(c / total) : c;
}

// Unit normal of the loop's plane: its area vector (so it follows the loop's direction); zero
// when the loop spans no area: the area vector below 1e-12 of the sum of its terms' largest
// possible sizes (|a - c| |b - c| per edge), i.e. round-off at the loop's own size.
Vec3 loopNormal(const TriMesh& m, const std::vector<int>& loop, const Vec3& c) {
  Vec3 n(0, 0, 0);
  double bound = 0;
  for (size_t i = 0; i < loop.size(); ++i) {
    const Vec3 a = m.point(VertexHandle(loop[i])) - c, b = m.point(VertexHandle(loop[(i + 1) % loop.size()])) - c;
    n += a % b;
    bound += a.norm() * b.norm();
  }
  return n.norm() <= 1e-12 * bound ? Vec3(0, 0, 0) : Vec3(n.normalized());
}

// The vertex farthest from the loop's plane, and that distance over the loop's mean radius.
std::pair<int, double> deepestVertex(const TriMesh& m, const std::vector<int>& loop) {
  const Vec3 c = loopCentroid(m, loop), n = loopNormal(m, loop, c);
  double radius = 0;
  for (int v : loop) radius += (m.point(VertexHandle(v)) - c).norm() / double(loop.size());
  int best = -1;
  double depth = 0;
  for (auto v : m.vertices())
    if (std::abs((m.point(v) - c) | n) > depth) depth = std::abs((m.point(v) - c) | n), best = v.idx();
  return {best, radius > 0 ? depth / radius : 0};
}

// The uv image of the deepest point at sub-triangle precision: the stationary point of a
// quadratic fitted (least squares) to the depth over the deepest vertex's two rings, kept
// when it lies within them (else the vertex's own image). A vertex alone would quantise the
// apex to the input's edge length, larger than the quads' on the sample families.
Eigen::Vector2d deepestImage(const TriMesh& m, const std::vector<Eigen::Vector2d>& uv, const std::vector<int>& loop, int deepest) {
  const Vec3 c = loopCentroid(m, loop), n = loopNormal(m, loop, c);
  const Eigen::Vector2d z = uv[size_t(deepest)];
  std::vector<int> ring{deepest};
  for (int pass = 0; pass < 2; ++pass)
    for (size_t i = 0, e = ring.size(); i < e; ++i)
      for (auto w : m.vv_range(VertexHandle(ring[i])))
        if (std::find(ring.begin(), ring.end(), w.idx()) == ring.end()) ring.push_back(w.idx());
  if (ring.size() < 8) return z;
  Eigen::MatrixXd A(ring.size(), 6);
  Eigen::VectorXd b(ring.size());
  double reach = 0;
  for (size_t i = 0; i < ring.size(); ++i) {
    const Eigen::Vector2d d = uv[size_t(ring[i])] - z;
    A.row(Eigen::Index(i)) << 1, d.x(), d.y(), d.x() * d.x(), d.x() * d.y(), d.y() * d.y();
    b[Eigen::Index(i)] = std::abs((m.point(VertexHandle(ring[i])) - c) | n);
    reach = std::max(reach, d.norm());
  }
  const Eigen::VectorXd q = A.colPivHouseholderQr().solve(b);
  Eigen::Matrix2d H;
  H << 2 * q[3], q[4], q[4], 2 * q[5];
  if (std::abs(H.determinant()) < 1e-300) return z;
  const Eigen::Vector2d step = H.fullPivLu().solve(-Eigen::Vector2d(q[1], q[2]));
  return step.allFinite() && step.norm() < 0.5 * reach ? Eigen::Vector2d(z + step) : z;
}

// The uv map composed with the Moebius automorphism of the unit disk taking z0 to 0 (the
// boundary stays on the circle); error when that flips triangles.
Result<bool> recentre(const TriMesh& m, PlanarMap& map, const Eigen::Vector2d& z0) {
  const std::complex<double> a(z0.x(), z0.y());
  for (auto& p : map.uv) {
    const std::complex<double> z(p.x(), p.y()), w = (z - a) / (1.0 - std::conj(a) * z);
    p = Eigen::Vector2d(w.real(), w.imag());
  }
  map.flipped = flipped_faces(m, map.uv, map.reversed);
  if (!map.flipped.empty())
    return Result<bool>::failure("recentring the circle map on the deepest point flips " + std::to_string(map.flipped.size()) + " triangles");
  return Result<bool>::success(true);
}

// The point at parameter s from loop vertex a towards loop vertex b (an edge of the mesh).
SurfacePoint onLoopEdge(const TriMesh& m, int a, int b, double s) {
  if (s <= 1e-9) return SurfacePoint::at_vertex(VertexHandle(a));
  if (s >= 1 - 1e-9) return SurfacePoint::at_vertex(VertexHandle(b));
  auto h = m.find_halfedge(VertexHandle(a), VertexHandle(b));
  auto e = m.edge_handle(h);
  const bool forward = m.from_vertex_handle(m.halfedge_handle(e, 0)).idx() == a;
  return SurfacePoint::on_edge(e, forward ? s : 1 - s);
}

// Longest principal direction of the loop's vertices; the sign makes its largest component
// positive so the reference's choice does not depend on the vertex order.
Vec3 principalAxis(const TriMesh& m, const std::vector<int>& loop) {
  const Vec3 c = loopCentroid(m, loop);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int v : loop) {
    const Vec3 d = m.point(VertexHandle(v)) - c;
    const Eigen::Vector3d e(d[0], d[1], d[2]);
    cov += e * e.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  Eigen::Vector3d a = es.eigenvectors().col(2);
  Eigen::Index big;
  a.cwiseAbs().maxCoeff(&big);
  if (a[big] < 0) a = -a;
  return Vec3(a[0], a[1], a[2]);
}

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

bool insideConvex(const std::array<Eigen::Vector2d, 4>& q, const Eigen::Vector2d& p, double orientation) {
  for (int k = 0; k < 4; ++k)
    if (orientation * cross2(q[(k + 1) % 4] - q[k], p - q[k]) < 0) return false;
  return true;
}

// Radius at which the central patch covers about a fifth of the surface area: the five
// patches then have similar areas. Faces count by their uv centroid (bisection on a step
// function, fine at the mesh's resolution).
double equalAreaRadius(const TriMesh& m, const std::vector<Eigen::Vector2d>& uv, const std::array<Eigen::Vector2d, 4>& dirs,
                       double orientation) {
  std::vector<std::pair<Eigen::Vector2d, double>> faces;
  double total = 0;
  for (auto f : m.faces()) {
    auto c = face_corners(m, f);
    const Vec3 a = m.point(c[0]), b = m.point(c[1]), d = m.point(c[2]);
    const double area = 0.5 * ((b - a) % (d - a)).norm();
    faces.emplace_back((uv[c[0].idx()] + uv[c[1].idx()] + uv[c[2].idx()]) / 3.0, area);
    total += area;
  }
  double lo = 0.15, hi = 0.85;
  for (int it = 0; it < 40; ++it) {
    const double s = 0.5 * (lo + hi);
    std::array<Eigen::Vector2d, 4> q;
    for (int k = 0; k < 4; ++k) q[k] = s * dirs[k];
    double in = 0;
    for (auto& [c, a] : faces) in += insideConvex(q, c, orientation) ? a : 0;
    (in < 0.2 * total ? lo : hi) = s;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

Result<std::array<SurfacePoint, 4>> loopFrameNodes(const TriMesh& mesh, const std::vector<int>& loop, const Vec3& axis) {
  using R = Result<std::array<SurfacePoint, 4>>;
  const std::string name = "the disk's rim";
  auto frame = loopFrame(mesh, loop, name);
  if (!frame) return R::failure(frame.error);
  const Vec3 n = frame.value.normal;
  Vec3 a = axis - (axis | n) * n;
  if (a.norm() < 0.2 * axis.norm() || a.norm() == 0)
    return R::failure("the recorded node direction is nearly normal to the loop (the loop turned by more than about 80 degrees)");
  a.normalize();
  const Vec3 b = n % a;
  auto nodes = loopNodesFromDirections(mesh, loop, {a, b, -a, -b}, name);
  if (!nodes) return R::failure(nodes.error);
  return R::success({nodes.value[0], nodes.value[1], nodes.value[2], nodes.value[3]});
}

Result<std::array<int, 4>> rimCorners(const TriMesh& mesh, const std::vector<int>& loop, const std::vector<int>& corners,
                                      const std::vector<Vec3>& recorded) {
  using R = Result<std::array<int, 4>>;
  std::vector<size_t> at;  // positions along the loop
  for (size_t i = 0; i < loop.size(); ++i)
    if (std::find(corners.begin(), corners.end(), loop[i]) != corners.end()) at.push_back(i);
  if (at.size() != 4) return R::failure(std::to_string(at.size()) + " corners on the rim: a one-patch disk needs 4");
  size_t first = 0;
  if (!recorded.empty()) {
    if (recorded.size() != 4) return R::failure("the reference recorded " + std::to_string(recorded.size()) + " rim corners, not 4");
    auto nearest = [&](const Vec3& q) {
      size_t best = 0;
      for (size_t k = 1; k < 4; ++k)
        if ((mesh.point(VertexHandle(loop[at[k]])) - q).norm() < (mesh.point(VertexHandle(loop[at[best]])) - q).norm()) best = k;
      return best;
    };
    first = nearest(recorded[0]);
    for (size_t k = 1; k < 4; ++k)
      if (nearest(recorded[k]) != (first + k) % 4)
        return R::failure("rim corner " + std::to_string(k) + " is not nearest the reference's corner " + std::to_string(k) +
                          " in the same order round the rim");
  }
  std::array<int, 4> out;
  for (size_t k = 0; k < 4; ++k) out[k] = loop[at[(first + k) % 4]];
  return R::success(out);
}

Result<OGrid> oGridLayout(const TriMesh& disk, const std::vector<int>& loop, const std::optional<DiskFrame>& recorded) {
  using R = Result<OGrid>;
  if (loop.empty()) return R::failure("the disk has no boundary loop");
  auto map = map_to_circle(disk, loop.front());
  if (!map) return R::failure("circle map: " + map.error);
  if (!map.value.flipped.empty())
    return R::failure("circle map: " + std::to_string(map.value.flipped.size()) + " triangles flip");
  OGrid g;
  g.frame.axis = recorded ? recorded->axis : principalAxis(disk, loop);
  auto [deepest, depth] = deepestVertex(disk, loop);
  g.frame.centre_deepest = recorded ? recorded->centre_deepest : depth > 0.25;
  if (g.frame.centre_deepest) {
    const Eigen::Vector2d z0 = deepestImage(disk, map.value.uv, loop, deepest);
    if (z0.norm() > 0.8) return R::failure("the deepest point maps next to the circle's rim (|uv| = " + std::to_string(z0.norm()) + ")");
    if (auto r = recentre(disk, map.value, z0); !r) return R::failure(r.error);
  }
  auto rim = loopFrameNodes(disk, loop, g.frame.axis);
  if (!rim) return R::failure("rim nodes: " + rim.error);
  g.rim = rim.value;
  UvLocator loc(disk, map.value.uv);
  std::array<Eigen::Vector2d, 4> at, dir;
  double turn = 0;
  for (int k = 0; k < 4; ++k) at[k] = loc.image(g.rim[k]), dir[k] = at[k].normalized();
  for (int k = 0; k < 4; ++k) {
    const double gap = std::atan2(cross2(dir[k], dir[(k + 1) % 4]), dir[k].dot(dir[(k + 1) % 4]));
    if (k && gap * turn <= 0) return R::failure("the rim nodes do not go round the circle map in order");
    if (std::abs(gap) > 0.9 * M_PI)
      return R::failure("two rim nodes are " + std::to_string(int(std::abs(gap) * 180 / M_PI)) +
                        " degrees apart in the circle map: the central patch would not be convex");
    turn += gap;
  }
  const double orientation = turn > 0 ? 1 : -1;
  g.frame.inner = recorded ? recorded->inner : equalAreaRadius(disk, map.value.uv, dir, orientation);
  if (!(g.frame.inner > 0.05 && g.frame.inner < 0.95))
    return R::failure("inner radius " + std::to_string(g.frame.inner) + " outside (0.05, 0.95)");
  std::array<Eigen::Vector2d, 4> in;
  for (int k = 0; k < 4; ++k) {
    in[k] = g.frame.inner * dir[k];
    auto p = loc.locate(in[k]);
    if (!p) return R::failure("inner node " + std::to_string(k) + ": " + p.error);
    g.inner[k] = canonical(disk, p.value);
  }
  for (int k = 0; k < 4; ++k) {
    auto side = loc.inverse_segment(in[k], in[(k + 1) % 4]);
    if (!side) return R::failure("central patch side " + std::to_string(k) + ": " + side.error);
    auto spoke = loc.inverse_segment(in[k], at[k]);
    if (!spoke) return R::failure("spoke " + std::to_string(k) + ": " + spoke.error);
    g.sides[k] = std::move(side.value);
    g.sides[k].points.front() = g.inner[k], g.sides[k].points.back() = g.inner[(k + 1) % 4];
    g.spokes[k] = std::move(spoke.value);
    g.spokes[k].points.front() = g.inner[k], g.spokes[k].points.back() = g.rim[k];
  }
  return R::success(std::move(g));
}

}  // namespace isoquad
