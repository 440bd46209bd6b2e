#include "decompose/cuboid/curvature_level.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "mesh/angle_defects.h"

namespace isoquad {

Result<CurvatureLevel> curvatureHubLevel(const TriMesh& pant, const std::vector<double>& f3,
                                         const CurvatureLevelOptions& o) {
  using R = Result<CurvatureLevel>;
  if (f3.size() != pant.n_vertices()) return R::failure("curvature level: f3 has " + std::to_string(f3.size()) +
                                                        " values for " + std::to_string(pant.n_vertices()) + " vertices");
  const std::vector<double> K = angleDefects(pant);
  auto sum = [&](double c) {
    double s = 0;
    for (size_t v = 0; v < K.size(); ++v) {
      const double d = (f3[v] - c) / o.band;
      if (K[v] != 0 && std::abs(d) < 6) s += K[v] * std::exp(-0.5 * d * d);
    }
    return s;
  };
  // A grid finer than the kernel, then a parabola through the best point and its neighbours.
  const int n = std::max(2, int(std::ceil((o.hi - o.lo) / (o.band / 4))));
  const double step = (o.hi - o.lo) / n;
  std::vector<double> S(size_t(n) + 1);
  size_t best = 0;
  for (size_t i = 0; i <= size_t(n); ++i) {
    S[i] = sum(o.lo + step * double(i));
    if (S[i] < S[best]) best = i;
  }
  CurvatureLevel out{o.lo + step * double(best), S[best]};
  if (best > 0 && best < size_t(n)) {
    const double a = S[best - 1], b = S[best], c = S[best + 1], den = a - 2 * b + c;
    if (den > 0) out.level += step * 0.5 * (a - c) / den;
    out.curvature = sum(out.level);
  }
  if (!(out.curvature < -o.min_curvature)) {
    char msg[200];
    std::snprintf(msg, sizeof msg, "no band of concentrated negative Gaussian curvature (most negative band sum %.3f at f3 = %.3f, "
                  "needed below %.3f): use the fixed hub-square level", out.curvature, out.level, -o.min_curvature);
    return R::failure(msg);
  }
  return R::success(out);
}

}  // namespace isoquad
