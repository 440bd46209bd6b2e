#include "support/shapes_genus.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "support/shapes.h"

namespace isoquad::test {

TriMesh makeHoledSlab(int holes, int n) {
  std::set<std::array<int, 3>> voxels;
  for (int i = 0; i < (2 * holes + 1) * n; ++i)
    for (int j = 0; j < 3 * n; ++j) {
      bool hole = j >= n && j < 2 * n && (i / n) % 2 == 1;
      if (hole) continue;
      for (int k = 0; k < n; ++k) voxels.insert({i, j, k});
    }
  return makeVoxelSolid(voxels, 1.0 / n);
}

namespace {

// A smooth implicit genus-h surface around the holed slab's bar centre lines (z = 0.5): the
// frame x in {0.5, 2h + 0.5}, y in {0.5, 2.5} and the bars x = 2.5, 4.5, ... between the holes;
// a convolution surface (Gaussians summed along the lines, level at distance ~0.45 from a
// straight bar), smooth at the junctions. value() returns F (negative outside) and its gradient.
struct Bars {
  std::vector<Vec3> q;
  double s = 0.6, w = 0, level = 0;
  explicit Bars(int holes) {
    const double h = 0.05, x1 = 2.0 * holes + 0.5;
    auto line = [&](Vec3 a, Vec3 b) {
      const int k = int(std::lround((b - a).norm() / h));
      for (int i = 0; i < k; ++i) q.push_back(a + (b - a) * (double(i) / k));
    };
    const Vec3 c00(0.5, 0.5, 0.5), c10(x1, 0.5, 0.5), c11(x1, 2.5, 0.5), c01(0.5, 2.5, 0.5);
    line(c00, c10), line(c10, c11), line(c11, c01), line(c01, c00);
    for (int b = 1; b < holes; ++b) line(Vec3(0.5 + 2.0 * b, 0.5 + h, 0.5), Vec3(0.5 + 2.0 * b, 2.5, 0.5));
    w = h / (std::sqrt(M_PI) * s);  // a straight bar's sum is exp(-d^2 / s^2)
    level = std::exp(-0.45 * 0.45 / (s * s));
  }
  double value(const Vec3& p, Vec3& grad) const {
    double f = 0;
    grad = Vec3(0, 0, 0);
    for (const Vec3& c : q) {
      const Vec3 d = p - c;
      const double e = w * std::exp(-d.sqrnorm() / (s * s));
      f += e, grad += (-2.0 / (s * s)) * e * d;
    }
    return f - level;
  }
};

}  // namespace

TriMesh makeSmoothHoledSlab(int holes, int n, int rounds) {
  TriMesh m = makeHoledSlab(holes, n);
  // Taubin's lambda|mu rounds (uniform weights, no shrinking) round the rims off, but keep a
  // cone at every voxel corner whatever the resolution (valence-3 vertices); so each round
  // ends with Newton steps onto the implicit surface, which irons the cones out, the smoothing
  // steps between acting as a tangential relaxation of the triangles.
  const Bars bars(holes);
  std::vector<Vec3> next(m.n_vertices());
  auto smooth = [&](double f) {
    for (auto v : m.vertices()) {
      Vec3 mean(0, 0, 0);
      int k = 0;
      for (auto w : m.vv_range(v)) mean += m.point(w), ++k;
      next[size_t(v.idx())] = m.point(v) + f * (mean / double(k) - m.point(v));
    }
    for (auto v : m.vertices()) m.set_point(v, next[size_t(v.idx())]);
  };
  for (int r = 0; r < rounds; ++r) smooth(0.6307), smooth(-0.6732);
  for (int r = 0; r < rounds; ++r) {
    smooth(0.5);
    for (auto v : m.vertices()) {
      Vec3 p = m.point(v), g;
      for (int it = 0; it < 20; ++it) {
        const double f = bars.value(p, g);
        if (std::abs(f) < 1e-12 || g.sqrnorm() == 0) break;
        Vec3 step = (f / g.sqrnorm()) * g;
        if (step.norm() > 0.05) step *= 0.05 / step.norm();  // the field is flat near the bars' centre lines
        p -= step;
      }
      m.set_point(v, p);
    }
  }
  return m;
}

TriMesh makePunchedTorus(int nu, int nv) {
  TriMesh m = makeTorus(nu, nv);
  // The outer equator is where the tube's angle v is 0: points with z = 0 at radius > 1.
  // Remove the two faces of the quad just above it at u in the first cell.
  int removed = 0;
  for (auto f : m.faces()) {
    Vec3 c(0, 0, 0);
    for (auto v : m.fv_range(f)) c += m.point(v) / 3.0;
    double u = std::atan2(c[1], c[0]);
    if (u > 0 && u < 2 * M_PI / nu && c[2] > 0 && c[2] < 0.35 * std::sin(2 * M_PI / nv) &&
        std::hypot(c[0], c[1]) > 1.0) {
      m.delete_face(f, true);
      ++removed;
    }
  }
  if (removed != 2) throw std::logic_error("shapes: punched torus removed " + std::to_string(removed) + " faces");
  m.garbage_collection();
  return m;
}

}  // namespace isoquad::test
