#include "quads/grid_kink.h"

#include "quads/family_checks.h"
#include "quads/quad_topology.h"
#include "quads/quality.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace isoquad {
namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3 at(const QuadMesh& m, uint32_t v) {
  const auto& p = m.positions[v];
  return Vec3(p[0], p[1], p[2]);
}

// Unit normal of a quad (direction of the cross product of its diagonals), 0 if degenerate.
Vec3 quadNormal(const QuadMesh& m, const std::array<uint32_t, 4>& q) {
  Vec3 n = OpenMesh::cross(at(m, q[2]) - at(m, q[0]), at(m, q[3]) - at(m, q[1]));
  double len = n.norm();
  return len > 0 ? n / len : Vec3(0, 0, 0);
}

// Angle between the tangential parts of a and b (normal n, unit), in degrees.
double tangentTurn(Vec3 a, Vec3 b, const Vec3& n) {
  a -= OpenMesh::dot(a, n) * n;
  b -= OpenMesh::dot(b, n) * n;
  return std::atan2(OpenMesh::cross(a, b).norm(), OpenMesh::dot(a, b)) * 180.0 / kPi;
}

double nearestRank(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return 0;
  size_t k = size_t(std::ceil(p * double(sorted.size())));
  return sorted[std::clamp<size_t>(k, 1, sorted.size()) - 1];
}

}  // namespace

GridKinks gridKinks(const QuadMesh& mesh, const GridKinkOptions& options) {
  const size_t nv = mesh.positions.size();
  // Quads at each vertex, with the vertex's position in the quad.
  std::vector<std::vector<std::pair<uint32_t, int>>> around(nv);
  for (uint32_t q = 0; q < mesh.quads.size(); ++q)
    for (int k = 0; k < 4; ++k)
      if (mesh.quads[q][k] < nv) around[mesh.quads[q][k]].emplace_back(q, k);

  // Irregular vertices, valence-2 boundary corners exempt.
  const QuadTopology topo = analyzeQuadTopology(mesh);
  std::vector<uint32_t> corners;
  for (uint32_t v = 0; v < nv; ++v)
    if (topo.on_boundary[v] && topo.valence[v] == 2) corners.push_back(v);
  const IrregularVertices irr = irregularVertices(mesh, corners);
  std::vector<Vec3> irregular;
  for (uint32_t v : irr.interior) irregular.push_back(at(mesh, v));
  for (uint32_t v : irr.boundary) irregular.push_back(at(mesh, v));
  const double radius = options.irregular_radius * meanEdgeLength(mesh);
  const double crease_cos = std::cos(options.crease_deg * kPi / 180.0);

  GridKinks r;
  for (uint32_t v = 0; v < nv; ++v) {
    const auto& fan = around[v];
    if (fan.size() != 4) continue;
    // Order the fan: the quad after q shares the edge (v, next of v in q), walked the other way.
    std::array<uint32_t, 4> ring{};  // neighbours in cyclic order
    std::array<bool, 4> used{};
    size_t cur = 0;
    bool closed = true;
    for (int step = 0; step < 4 && closed; ++step) {
      used[cur] = true;
      ring[step] = mesh.quads[fan[cur].first][(fan[cur].second + 1) % 4];
      int found = -1, matches = 0;
      for (size_t j = 0; j < 4; ++j)
        if (mesh.quads[fan[j].first][(fan[j].second + 3) % 4] == ring[step]) found = int(j), ++matches;
      closed = matches == 1 && (step < 3 ? !used[size_t(found)] : found == 0);
      if (closed) cur = size_t(found);
    }
    if (!closed) {
      ++r.skipped_open_fan;
      continue;
    }
    std::array<Vec3, 4> normals;
    Vec3 n(0, 0, 0);
    bool crease = false;
    for (int j = 0; j < 4; ++j) normals[j] = quadNormal(mesh, mesh.quads[fan[j].first]), n += normals[j];
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) crease |= OpenMesh::dot(normals[i], normals[j]) < crease_cos;
    if (crease || !(n.norm() > 0)) {
      ++r.skipped_crease;
      continue;
    }
    n.normalize();
    const Vec3 p = at(mesh, v);
    bool near = false;
    for (const Vec3& s : irregular) near |= (s - p).norm() < radius;
    if (near) {
      ++r.skipped_irregular;
      continue;
    }
    r.vertices.push_back(v);
    for (int line = 0; line < 2; ++line)
      r.angles_deg.push_back(tangentTurn(p - at(mesh, ring[line]), at(mesh, ring[line + 2]) - p, n));
  }
  if (!r.angles_deg.empty()) {
    auto it = std::max_element(r.angles_deg.begin(), r.angles_deg.end());
    r.max = *it;
    r.max_vertex = r.vertices[size_t(it - r.angles_deg.begin()) / 2];
    std::vector<double> sorted = r.angles_deg;
    std::sort(sorted.begin(), sorted.end());
    r.p50 = nearestRank(sorted, 0.50);
    r.p99 = nearestRank(sorted, 0.99);
  }
  return r;
}

}  // namespace isoquad
