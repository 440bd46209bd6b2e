#include "support/shapes.h"

#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>
#include <vector>

namespace isoquad::test {
namespace {

using Cell = std::array<int, 3>;

// Shares one vertex per lattice point, so neighbouring quads are stitched by construction.
class LatticeMesh {
 public:
  explicit LatticeMesh(std::function<Vec3(const Cell&)> place) : place_(std::move(place)) {}
  TriMesh::VertexHandle vertex(const Cell& c) {
    auto it = index_.find(c);
    if (it != index_.end()) return it->second;
    auto vh = mesh_.add_vertex(place_(c));
    index_.emplace(c, vh);
    return vh;
  }
  void quad(const Cell& a, const Cell& b, const Cell& c, const Cell& d) {
    auto va = vertex(a), vb = vertex(b), vc = vertex(c), vd = vertex(d);
    addTriangle(va, vb, vc);
    addTriangle(va, vc, vd);
  }
  TriMesh take() { return std::move(mesh_); }

 private:
  void addTriangle(TriMesh::VertexHandle a, TriMesh::VertexHandle b, TriMesh::VertexHandle c) {
    // A fixture that fails to stitch is a bug in this file; fail loudly, never a wrong mesh.
    if (!mesh_.add_face(a, b, c).is_valid()) throw std::logic_error("shapes: face rejected");
  }
  std::function<Vec3(const Cell&)> place_;
  std::map<Cell, TriMesh::VertexHandle> index_;
  TriMesh mesh_;
};

// Emits the outward boundary faces of a set of unit voxels; `keep(axis, sign, voxel)` may
// drop faces (to open holes).
TriMesh voxelSurface(const std::set<Cell>& voxels, std::function<Vec3(const Cell&)> place,
                     std::function<bool(int, int, const Cell&)> keep = nullptr) {
  LatticeMesh lm(std::move(place));
  for (const Cell& v : voxels) {
    for (int axis = 0; axis < 3; ++axis) {
      for (int sign : {-1, 1}) {
        Cell nb = v;
        nb[axis] += sign;
        if (voxels.count(nb)) continue;
        if (keep && !keep(axis, sign, v)) continue;
        int u = (axis + 1) % 3, w = (axis + 2) % 3;
        Cell p0 = v;
        if (sign > 0) p0[axis] += 1;
        Cell p1 = p0, p2 = p0, p3 = p0;
        p1[u] += 1;
        p2[u] += 1;
        p2[w] += 1;
        p3[w] += 1;
        // e_u x e_w = e_axis, so this order faces +axis; reverse it for -axis.
        if (sign > 0) lm.quad(p0, p1, p2, p3); else lm.quad(p0, p3, p2, p1);
      }
    }
  }
  return lm.take();
}

Vec3 scaled(const Cell& c, double s) { return Vec3(c[0] * s, c[1] * s, c[2] * s); }

// A grid of nu x nv quads on a parametric surface, periodic in u (and in v if `closed_v`).
TriMesh parametricGrid(int nu, int nv, bool closed_v, std::function<Vec3(double, double)> at) {
  const int rows = closed_v ? nv : nv + 1;
  LatticeMesh lm([&](const Cell& c) {
    return at(2.0 * M_PI * c[0] / nu, closed_v ? 2.0 * M_PI * c[1] / nv : double(c[1]) / nv);
  });
  auto wrap = [&](int i, int j) { return Cell{i % nu, closed_v ? j % rows : j, 0}; };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j)
      lm.quad(wrap(i, j), wrap(i + 1, j), wrap(i + 1, j + 1), wrap(i, j + 1));
  return lm.take();
}

}  // namespace

std::vector<int> cubeCorners(const TriMesh& cube) {
  std::vector<int> out;
  for (auto v : cube.vertices()) {
    bool corner = true;
    for (int k = 0; k < 3; ++k) corner &= std::abs(cube.point(v)[k]) < 1e-12 || std::abs(cube.point(v)[k] - 1) < 1e-12;
    if (corner) out.push_back(v.idx());
  }
  return out;
}

TriMesh makeCube(int n) {
  std::set<Cell> voxels;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) voxels.insert({i, j, k});
  return voxelSurface(voxels, [n](const Cell& c) { return scaled(c, 1.0 / n); });
}

TriMesh makeTorus(int nu, int nv) {
  const double R = 1.0, r = 0.35;
  return parametricGrid(nu, nv, true, [&](double u, double v) {
    return Vec3((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
                r * std::sin(v));
  });
}

TriMesh makePants(int n) {
  if (n < 4) n = 4;
  n += n % 2;
  std::set<Cell> voxels;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) voxels.insert({i, j, k});
  // Equal-angle cube-to-sphere projection: cells stay close to square on the sphere.
  auto place = [n](const Cell& c) {
    Vec3 p;
    for (int a = 0; a < 3; ++a) p[a] = std::tan((2.0 * c[a] / n - 1.0) * M_PI / 4.0);
    return p.normalized();
  };
  // One hole on each positive side: the central (n/2)^2 block of cells.
  auto keep = [n](int axis, int sign, const Cell& v) {
    if (sign < 0) return true;
    int u = v[(axis + 1) % 3], w = v[(axis + 2) % 3];
    bool inside = u >= n / 4 && u < n - n / 4 && w >= n / 4 && w < n - n / 4;
    return !inside;
  };
  return voxelSurface(voxels, place, keep);
}

TriMesh makeGenus2Plate(int n) {
  std::set<Cell> voxels;
  for (int i = 0; i < 5 * n; ++i)
    for (int j = 0; j < 3 * n; ++j) {
      bool hole = j >= n && j < 2 * n && ((i >= n && i < 2 * n) || (i >= 3 * n && i < 4 * n));
      if (hole) continue;
      for (int k = 0; k < n; ++k) voxels.insert({i, j, k});
    }
  return voxelSurface(voxels, [n](const Cell& c) { return scaled(c, 1.0 / n); });
}

TriMesh makeVoxelSolid(const std::set<Cell>& voxels, double cell) {
  return voxelSurface(voxels, [cell](const Cell& c) { return scaled(c, cell); });
}

TriMesh makeTube(int nu, int nv, double height, const std::function<double(double)>& radius) {
  return parametricGrid(nu, nv, false, [&](double u, double t) {
    const double r = radius(t);
    return Vec3(r * std::cos(u), r * std::sin(u), height * t);
  });
}

TriMesh makeCylinder(int nu, int nv) { return makeTube(nu, nv, 2.0, [](double) { return 1.0; }); }

TriMesh makeDisk(int nu, int rings) {
  LatticeMesh lm([&](const Cell& c) {
    double r = double(c[1]) / rings, a = 2.0 * M_PI * c[0] / nu;
    return Vec3(r * std::cos(a), r * std::sin(a), 0.0);
  });
  auto at = [&](int i, int ring) { return Cell{i % nu, ring, 0}; };
  for (int i = 0; i < nu; ++i)
    for (int ring = 1; ring < rings; ++ring)
      lm.quad(at(i, ring), at(i, ring + 1), at(i + 1, ring + 1), at(i + 1, ring));
  // The centre fan: degenerate "quads" would repeat the centre, so add triangles directly.
  TriMesh m = lm.take();
  auto centre = m.add_vertex(Vec3(0, 0, 0));
  std::vector<TriMesh::VertexHandle> ring1(nu);
  for (auto vh : m.vertices()) {
    Vec3 p = m.point(vh);
    if (std::abs(p.norm() - 1.0 / rings) < 1e-9) {
      int i = int(std::lround(std::atan2(p[1], p[0]) / (2.0 * M_PI) * nu + nu)) % nu;
      ring1[i] = vh;
    }
  }
  for (int i = 0; i < nu; ++i)
    if (!m.add_face(centre, ring1[i], ring1[(i + 1) % nu]).is_valid())
      throw std::logic_error("shapes: disk fan face rejected");
  return m;
}

TriMesh stretched(TriMesh mesh) {
  for (auto v : mesh.vertices()) {
    const Vec3 p = mesh.point(v);
    mesh.set_point(v, Vec3(1.1 * p[0], 0.95 * p[1], p[2] + 0.05 * p[0]));
  }
  return mesh;
}

TriMesh makePentagon(int rings) {
  TriMesh m;
  std::vector<std::vector<TriMesh::VertexHandle>> ring(size_t(rings) + 1);
  ring[0].push_back(m.add_vertex(Vec3(0, 0, 0)));
  auto corner = [](int c) { return Vec3(std::cos(2 * M_PI * c / 5 + M_PI / 2), std::sin(2 * M_PI * c / 5 + M_PI / 2), 0); };
  for (int k = 1; k <= rings; ++k)
    for (int i = 0; i < 5 * k; ++i) {
      const int c = i / k;
      const double t = double(i % k) / k;
      ring[size_t(k)].push_back(m.add_vertex((corner(c) * (1 - t) + corner(c + 1) * t) * (double(k) / rings)));
    }
  for (int k = 1; k <= rings; ++k) {
    const auto& in = ring[size_t(k) - 1];
    const auto& out = ring[size_t(k)];
    for (int c = 0; c < 5; ++c)
      for (int j = 0; j < k; ++j) {  // side c: outer j, j+1; inner j (and j-1)
        const auto o0 = out[size_t(c * k + j)], o1 = out[size_t((c * k + j + 1) % (5 * k))];
        const auto i0 = in[size_t(k == 1 ? 0 : (c * (k - 1) + j) % (5 * (k - 1)))];
        m.add_face(o0, o1, i0);
        if (j + 1 < k) m.add_face(i0, o1, in[size_t((c * (k - 1) + j + 1) % (5 * (k - 1)))]);
      }
  }
  return m;
}

}  // namespace isoquad::test
