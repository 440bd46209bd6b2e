#pragma once
// The analytic benchmark family of the ROM benchmarks (bench/rom): a smooth sheet on a
// (g+1) x (g+1) grid whose waves the D parameters move non-linearly; generated in memory.
#include <cmath>
#include <random>

#include <Eigen/Dense>

#include "rom/snapshots.h"

namespace isoquad::bench {

using rom::Snapshots;

// A smooth D-parameter sheet on a (g+1) x (g+1) grid: waves whose phase and frequency the
// parameters move, so each parameter changes the shape non-linearly.
inline Eigen::VectorXd sheet(const Eigen::VectorXd& p, int g) {
  const Eigen::Index D = p.size();
  Eigen::VectorXd x(3 * (g + 1) * (g + 1));
  Eigen::Index k = 0;
  for (int j = 0; j <= g; ++j)
    for (int i = 0; i <= g; ++i) {
      const double u = double(i) / g, v = double(j) / g;
      double z = 0;
      for (Eigen::Index d = 0; d < D; ++d)
        z += 0.1 / double(d + 1) * std::sin(M_PI * double(d + 1) * u + 2 * p(d)) *
             std::cos(M_PI * v * (1 + p((d + 1) % D)));
      x(k++) = u * (1 + 0.2 * p(0));
      x(k++) = v * (1 + 0.1 * p(1) * p(1));
      x(k++) = z;
    }
  return x;
}

struct Family {
  Eigen::MatrixXd params;
  Snapshots snapshots;
};

// Returns n snapshots at parameters uniform in [0,1]^D drawn with `seed`.
inline Family makeFamily(int n, int D, int g, unsigned seed = 7) {
  Family f;
  std::mt19937 rng(seed);
  f.params.resize(n, D);
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < D; ++d) f.params(i, d) = double(rng()) / 4294967296.0;
  f.snapshots.matrix.resize(3 * (g + 1) * (g + 1), n);
  for (int i = 0; i < n; ++i) f.snapshots.matrix.col(i) = sheet(f.params.row(i).transpose(), g);
  for (int j = 0; j < g; ++j)
    for (int i = 0; i < g; ++i) {
      auto id = [&](int a, int b) { return uint32_t(b * (g + 1) + a); };
      f.snapshots.topology.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  f.snapshots.topology.positions.resize(size_t((g + 1) * (g + 1)));
  return f;
}

}  // namespace isoquad::bench
