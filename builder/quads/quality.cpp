#include "quads/quality.h"

#include "quads/quad_topology.h"

#include <algorithm>
#include <cmath>

namespace isoquad {
namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3 unitNormal(const std::array<Vec3, 4>& q) {
  Vec3 n = OpenMesh::cross(q[2] - q[0], q[3] - q[1]);
  double len = n.norm();
  return len > 0 ? n / len : Vec3(0, 0, 0);
}

std::array<Vec3, 4> corners(const QuadMesh& m, const std::array<uint32_t, 4>& q) {
  std::array<Vec3, 4> c;
  for (int k = 0; k < 4; ++k) {
    const auto& p = m.positions[q[k]];
    c[k] = Vec3(p[0], p[1], p[2]);
  }
  return c;
}

}  // namespace

double quadScaledJacobian(const std::array<Vec3, 4>& q) {
  const Vec3 n = unitNormal(q);
  double sj = 1.0;
  for (int k = 0; k < 4; ++k) {
    Vec3 e1 = q[(k + 1) % 4] - q[k], e2 = q[(k + 3) % 4] - q[k];
    double l = e1.norm() * e2.norm();
    if (!(l > 0)) return 0.0;
    sj = std::min(sj, OpenMesh::dot(OpenMesh::cross(e1, e2), n) / l);
  }
  return sj;
}

std::array<double, 4> quadCornerAngles(const std::array<Vec3, 4>& q) {
  const Vec3 n = unitNormal(q);
  std::array<double, 4> out{};
  for (int k = 0; k < 4; ++k) {
    Vec3 e1 = q[(k + 1) % 4] - q[k], e2 = q[(k + 3) % 4] - q[k];
    double a = std::atan2(OpenMesh::dot(OpenMesh::cross(e1, e2), n), OpenMesh::dot(e1, e2));
    if (a < 0) a += 2 * kPi;
    out[k] = a * 180.0 / kPi;
  }
  return out;
}

ElementQuality elementQuality(const QuadMesh& mesh) {
  ElementQuality r;
  r.quads = mesh.quads.size();
  r.triangles = mesh.triangles.size();
  if (r.quads + r.triangles > 0) r.pure_quad_ratio = double(r.quads) / double(r.quads + r.triangles);
  if (r.quads == 0) return r;
  r.sj_min = 1.0;
  double sj_sum = 0, dev_sum = 0;
  for (const auto& q : mesh.quads) {
    std::array<Vec3, 4> c = corners(mesh, q);
    double sj = quadScaledJacobian(c);
    r.sj_min = std::min(r.sj_min, sj);
    sj_sum += sj;
    if (sj <= 0) ++r.inverted;
    for (double a : quadCornerAngles(c)) {
      double dev = std::abs(a - 90.0);
      r.angle_dev_max = std::max(r.angle_dev_max, dev);
      dev_sum += dev;
    }
  }
  r.sj_mean = sj_sum / double(r.quads);
  r.angle_dev_mean = dev_sum / double(4 * r.quads);
  return r;
}

IrregularVertices irregularVertices(const QuadMesh& mesh,
                                    const std::vector<uint32_t>& boundary_corners) {
  const QuadTopology t = analyzeQuadTopology(mesh);
  std::vector<uint8_t> exempt(mesh.positions.size(), 0);
  for (uint32_t v : boundary_corners)
    if (v < exempt.size()) exempt[v] = 1;
  IrregularVertices r;
  for (uint32_t v = 0; v < mesh.positions.size(); ++v) {
    if (t.valence[v] == 0) continue;  // not referenced by any face
    if (t.on_boundary[v]) {
      if (t.valence[v] != 3 && !(exempt[v] && t.valence[v] == 2)) r.boundary.push_back(v);
    } else if (t.valence[v] != 4) {
      r.interior.push_back(v);
    }
  }
  return r;
}

std::vector<uint32_t> layoutBoundaryCorners(const QuadLayout& layout) {
  std::vector<uint32_t> out;
  for (size_t n = 0; n < layout.nodes.size(); ++n)
    if (layout.nodes[n].on_boundary && layout.nodes[n].valence == 2)
      out.push_back(static_cast<uint32_t>(n));
  return out;
}

}  // namespace isoquad
