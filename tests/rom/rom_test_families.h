#pragma once
// Analytic isotopological quad families for the ROM tests, generated in code.
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "quads/quad_mesh.h"
#include "rom/snapshots.h"
#include "util/progress.h"

namespace isoquad::rom::fam {

// Side of a cylinder of radius r and height h as an nu x nv quad grid (closed around).
// Positions are linear in (r, h): the centred family has rank 2 and linear coefficients.
inline QuadMesh cylinder(double r, double h, int nu = 12, int nv = 5) {
  QuadMesh m;
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double t = 2 * M_PI * i / nu;
      m.positions.push_back({r * std::cos(t), r * std::sin(t), h * j / nv});
    }
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      auto id = [&](int a, int b) { return uint32_t(b * nu + (a % nu)); };
      m.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

// A smooth, non-linear family of 3 parameters on an n x n grid: a Gaussian bump of height
// p0 at x position p1 on a sheet stretched by p2, with a bend growing with p0 * p2.
inline QuadMesh bumpSheet(const Eigen::Vector3d& p, int n = 10) {
  QuadMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double u = double(i) / n, v = double(j) / n;
      const double x = u * (1 + 0.5 * p(2));
      const double z = p(0) * std::exp(-((u - p(1)) * (u - p(1)) + (v - 0.5) * (v - 0.5)) / (2 * 0.25 * 0.25)) +
                       0.2 * p(0) * p(2) * u * u;
      m.positions.push_back({x, v + 0.1 * std::sin(M_PI * p(1) * u), z});
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      auto id = [&](int a, int b) { return uint32_t(b * (n + 1) + a); };
      m.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

// Returns `count` deterministic pseudo-random points in the box [lo, hi].
inline Eigen::MatrixXd randomPoints(int count, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, unsigned seed) {
  std::mt19937 rng(seed);
  Eigen::MatrixXd P(count, lo.size());
  for (int i = 0; i < count; ++i)
    for (Eigen::Index d = 0; d < lo.size(); ++d) P(i, d) = lo(d) + (hi(d) - lo(d)) * (double(rng()) / 4294967296.0);
  return P;
}

// Returns the snapshots of meshes made by `make` at each row of `params`.
template <typename Make>
Snapshots snapshotsOf(const Eigen::MatrixXd& params, Make make) {
  Progress quiet;
  return collectSnapshots(
      size_t(params.rows()), [&](size_t i) { return make(Eigen::VectorXd(params.row(Eigen::Index(i)).transpose())); },
      [](size_t i) { return "instance " + std::to_string(i); }, quiet);
}

// Returns the 3N interleaved coordinates of `m`.
inline Eigen::VectorXd flatPositions(const QuadMesh& m) {
  Eigen::VectorXd x(Eigen::Index(3 * m.positions.size()));
  for (size_t v = 0; v < m.positions.size(); ++v)
    for (int k = 0; k < 3; ++k) x(Eigen::Index(3 * v + size_t(k))) = m.positions[v][size_t(k)];
  return x;
}

}  // namespace isoquad::rom::fam
