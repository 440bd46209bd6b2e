// Symmetric Dirichlet energy of the region maps, on the instance's triangles.
#include "transport/map_energy.h"

#include <cmath>

#include <Eigen/Dense>

namespace isoquad::transport {

using OpenMesh::FaceHandle;
using OpenMesh::VertexHandle;

namespace {

// The triangle's edge vectors in an orthonormal frame of its own plane (columns).
bool frame(const Vec3& a, const Vec3& b, const Vec3& c, Eigen::Matrix2d& out) {
  const Vec3 e1 = b - a, e2 = c - a;
  const double l = e1.norm();
  const Vec3 n = OpenMesh::cross(e1, e2);
  if (!(l > 0) || !(n.norm() > 0)) return false;
  const Vec3 x = e1 / l, y = OpenMesh::cross(n / n.norm(), x);
  out << l, OpenMesh::dot(e2, x), 0, OpenMesh::dot(e2, y);
  return true;
}

}  // namespace

double regionEnergy(const RegionChart& ref, const RegionChart& inst, double* area_out) {
  std::vector<Vec3> image(inst.disk->n_vertices());
  for (size_t v = 0; v < inst.disk->n_vertices(); ++v) {
    auto p = ref.locator->locate(intoDisk(ref, inst.uv[v]), 1e-9);
    if (!p) return INFINITY;
    image[v] = position(*ref.disk, p.value);
  }
  double e = 0, area = 0;
  for (FaceHandle f : inst.disk->faces()) {
    const auto c = face_corners(*inst.disk, f);
    Eigen::Matrix2d X, Y;
    if (!frame(inst.disk->point(c[0]), inst.disk->point(c[1]), inst.disk->point(c[2]), X)) continue;
    if (!frame(image[size_t(c[0].idx())], image[size_t(c[1].idx())], image[size_t(c[2].idx())], Y)) return INFINITY;
    const Eigen::Matrix2d J = Y * X.inverse();
    const double a = 0.5 * std::abs(X.determinant());
    e += a * (J.squaredNorm() + J.inverse().squaredNorm());
    area += a;
  }
  if (area_out) *area_out = area;
  return area > 0 ? e / area : INFINITY;
}

double mapEnergy(const std::vector<RegionChart>& ref, const std::vector<RegionChart>& inst) {
  double e = 0, area = 0;
  for (size_t r = 0; r < ref.size(); ++r) {
    double a = 0;
    const double er = regionEnergy(ref[r], inst[r], &a);
    if (!std::isfinite(er)) return INFINITY;
    e += er * a, area += a;
  }
  return area > 0 ? e / area : INFINITY;
}

}  // namespace isoquad::transport
