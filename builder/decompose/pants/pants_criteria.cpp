#include "decompose/pants/pants_criteria.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace isoquad {
namespace {

Eigen::Vector3d toE(const Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

Vec3 mirrored(const Vec3& x, const MirrorPlane& p) { return x - 2.0 * ((x - p.point) | p.normal) * p.normal; }

// Distance from x to the triangle abc (closest point by the Voronoi regions of its vertices,
// edges and face; Ericson, Real-Time Collision Detection 5.1.5).
double triangleDistance(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = x - a;
  const double d1 = ab | ap, d2 = ac | ap;
  if (d1 <= 0 && d2 <= 0) return (x - a).norm();
  const Vec3 bp = x - b;
  const double d3 = ab | bp, d4 = ac | bp;
  if (d3 >= 0 && d4 <= d3) return (x - b).norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (x - (a + (d1 / (d1 - d3)) * ab)).norm();
  const Vec3 cp = x - c;
  const double d5 = ab | cp, d6 = ac | cp;
  if (d6 >= 0 && d5 <= d6) return (x - c).norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (x - (a + (d2 / (d2 - d6)) * ac)).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return (x - (b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b))).norm();
  const double den = 1.0 / (va + vb + vc);
  return (x - (a + ab * (vb * den) + ac * (vc * den))).norm();
}

// Distances to the surface through a uniform grid of cells `cell` wide holding the triangles
// that overlap them (27 cells searched; farther points count as `cell`: a plane that far off
// is no symmetry anyway).
class TriangleGrid {
 public:
  TriangleGrid(const TriMesh& m, double cell) : cell_(cell) {
    for (auto f : m.faces()) {
      std::array<Vec3, 3> t;
      int k = 0;
      for (auto v : m.fv_range(f)) t[size_t(k++)] = m.point(v);
      Vec3 lo = t[0], hi = t[0];
      for (const Vec3& p : t) lo.minimize(p), hi.maximize(p);
      const auto l = coords(lo), h = coords(hi);
      for (long long i = l[0]; i <= h[0]; ++i)
        for (long long j = l[1]; j <= h[1]; ++j)
          for (long long q = l[2]; q <= h[2]; ++q) cells_[pack({i, j, q})].push_back(tris_.size());
      tris_.push_back(t);
    }
  }
  double distance(const Vec3& x) const {
    double best = cell_;
    const auto c = coords(x);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = cells_.find(pack({c[0] + dx, c[1] + dy, c[2] + dz}));
          if (it == cells_.end()) continue;
          for (size_t t : it->second) best = std::min(best, triangleDistance(x, tris_[t][0], tris_[t][1], tris_[t][2]));
        }
    return best;
  }

 private:
  std::array<long long, 3> coords(const Vec3& x) const {
    return {(long long)std::floor(x[0] / cell_), (long long)std::floor(x[1] / cell_), (long long)std::floor(x[2] / cell_)};
  }
  static long long pack(const std::array<long long, 3>& c) { return (c[0] * 73856093LL) ^ (c[1] * 19349663LL) ^ (c[2] * 83492791LL); }
  double cell_;
  std::vector<std::array<Vec3, 3>> tris_;
  std::unordered_map<long long, std::vector<size_t>> cells_;
};

}  // namespace

std::vector<Vec3> resampleClosed(const std::vector<Vec3>& closed, double spacing) {
  const size_t n = closed.size();
  if (n < 3) return closed;
  std::vector<double> at(n + 1, 0.0);
  for (size_t i = 0; i < n; ++i) at[i + 1] = at[i] + (closed[(i + 1) % n] - closed[i]).norm();
  const double L = at[n];
  if (!(L > 0)) return closed;
  const size_t k = std::max<size_t>(8, spacing > 0 ? size_t(std::lround(L / spacing)) : 0);
  std::vector<Vec3> out;
  size_t seg = 0;
  for (size_t j = 0; j < k; ++j) {
    const double s = L * double(j) / double(k);
    while (seg + 1 < n && at[seg + 1] < s) ++seg;
    const double len = at[seg + 1] - at[seg], t = len > 0 ? (s - at[seg]) / len : 0.0;
    out.push_back(closed[seg] + t * (closed[(seg + 1) % n] - closed[seg]));
  }
  return out;
}

double totalTurning(const std::vector<Vec3>& closed, double spacing) {
  // Finely resampled, smoothed three times by a moving average one `spacing` wide (an edge
  // path's zig-zag, period two edges, is averaged out; bends longer than that stay), then the
  // turning summed over every kPer-th point, i.e. at `spacing` (a residual wiggle turns at
  // every fine point, not at every coarse one).
  constexpr size_t kPer = 8;
  std::vector<Vec3> p = resampleClosed(closed, spacing / double(kPer));
  const size_t n = p.size();
  for (int pass = 0; pass < 3 && n > kPer; ++pass) {
    std::vector<Vec3> q(n, Vec3(0, 0, 0));
    for (size_t i = 0; i < n; ++i) {
      for (size_t k = 0; k < kPer; ++k) q[i] += p[(i + n + k - kPer / 2) % n];
      q[i] /= double(kPer);
    }
    p.swap(q);
  }
  std::vector<Vec3> c;
  for (size_t i = 0; i < n; i += (n >= 8 * kPer ? kPer : 1)) c.push_back(p[i]);
  double sum = 0;
  const size_t m = c.size();
  for (size_t i = 0; i < m; ++i) {
    const Vec3 a = c[i] - c[(i + m - 1) % m], b = c[(i + 1) % m] - c[i];
    const double na = a.norm(), nb = b.norm();
    if (na > 0 && nb > 0) sum += std::acos(std::clamp((a | b) / (na * nb), -1.0, 1.0));
  }
  return sum;
}

std::vector<MirrorPlane> mirrorPlanes(const TriMesh& mesh, double tolerance) {
  std::vector<MirrorPlane> out;
  if (mesh.n_faces() == 0) return out;
  // Area centroid and second moment of the surface (face centroids weighted by area).
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  double area = 0;
  for (auto f : mesh.faces()) {
    const double a = mesh.calc_face_area(f);
    c += a * toE(mesh.calc_face_centroid(f));
    area += a;
  }
  if (!(area > 0)) return out;
  c /= area;
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  for (auto f : mesh.faces()) {
    const Eigen::Vector3d d = toE(mesh.calc_face_centroid(f)) - c;
    S += mesh.calc_face_area(f) * d * d.transpose();
  }
  const double h = meanEdgeLength(mesh);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(S);
  std::vector<Eigen::Vector3d> normals{Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
  for (int k = 0; k < 3; ++k) normals.push_back(eig.eigenvectors().col(k).normalized());
  const TriangleGrid grid(mesh, 2.0 * h);
  const size_t step = std::max<size_t>(1, mesh.n_vertices() / 4000);  // a sample of vertices is enough
  for (const Eigen::Vector3d& n : normals) {
    bool seen = false;
    for (const MirrorPlane& p : out) seen |= std::abs(n.dot(toE(p.normal))) > std::cos(M_PI / 180.0);
    if (seen) continue;
    MirrorPlane p{Vec3(c[0], c[1], c[2]), Vec3(n[0], n[1], n[2]), 0.0};
    double sum = 0;
    size_t count = 0;
    for (size_t v = 0; v < mesh.n_vertices(); v += step, ++count) sum += grid.distance(mirrored(mesh.point(OpenMesh::VertexHandle(int(v))), p));
    p.error = sum / double(count) / h;
    if (p.error < tolerance) out.push_back(p);
  }
  return out;
}

double mirrorAsymmetry(const std::vector<Vec3>& closed, const MirrorPlane& plane, double spacing) {
  const std::vector<Vec3> p = resampleClosed(closed, spacing);
  double sum = 0;
  for (const Vec3& x : p) {
    const Vec3 y = mirrored(x, plane);
    double best = std::numeric_limits<double>::infinity();
    for (const Vec3& q : p) best = std::min(best, (q - y).norm());
    sum += best;
  }
  return p.empty() ? 0.0 : sum / double(p.size());
}

}  // namespace isoquad
