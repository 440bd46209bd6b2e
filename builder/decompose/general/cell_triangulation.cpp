#include "decompose/general/cell_triangulation.h"

#include <cmath>
#include <limits>
#include <utility>

namespace isoquad::general {

// Below 2 degrees a cell corner is a sliver between two curves that run together (a chord
// along a straight loop side through the node between its ends), not a corner of a patch.
double cornerScore(double angle) {
  const double sliver = 2 * M_PI / 180;
  return angle > sliver && angle < M_PI - sliver ? std::sin(angle) : -1.0;
}

namespace {

// A patch corner of angle a makes the quad in that corner a scaled Jacobian of about sin(a) (its
// two sides follow the patch's sides there): below this no quad mesh of the patch reaches the
// quality the layout is for (the target: scaled Jacobian min >= 0.3), however the
// patch is meshed.
constexpr double kMinCornerSin = 0.3;

// A partition's score: first the cells with a corner below kMinCornerSin (fewer is better), then
// the sum over its cells of log(the cell's worst corner) — every cell counts, a corner near 0 or
// 180 degrees weighs without bound — then the worst corner.
struct Score {
  double worst = INFINITY, logsum = 0;
  int cells = 0, poor = 0, impossible = 0;  // impossible: cells with a corner no patch can make (score -1)
  bool better(const Score& o) const {
    if (impossible != o.impossible) return impossible < o.impossible;
    if (poor != o.poor) return poor < o.poor;
    if (logsum != o.logsum) return logsum > o.logsum;
    return worst > o.worst;
  }
};

Score combine(const Score& x, const Score& y) {
  return {std::min(x.worst, y.worst), x.logsum + y.logsum, x.cells + y.cells, x.poor + y.poor, x.impossible + y.impossible};
}

Score cellScore(const CornerAngle& angle, const PatchScore& patches, const std::vector<int>& c) {
  double w = INFINITY;
  for (size_t j = 0; j < c.size(); ++j) w = std::min(w, cornerScore(angle(c[j], c[(j + 1) % c.size()], c[(j + c.size() - 1) % c.size()])));
  if (patches && w > -1) w = std::min(w, patches(c));
  return {w, w > 0 ? std::log(w) : -INFINITY, 1, w < kMinCornerSin ? 1 : 0, w <= -1 ? 1 : 0};
}

}  // namespace

Triangulation chooseTriangulation(int n, const CornerAngle& angle, const PatchScore& patches) {
  // Angles are asked many times: cached per (at, next, prev) over the polygon and the hub.
  const int m = n + 1;
  std::vector<double> cache(size_t(m) * size_t(m) * size_t(m), NAN);
  CornerAngle cached = [&](int a, int b, int c) {
    double& x = cache[(size_t(a) * size_t(m) + size_t(b)) * size_t(m) + size_t(c)];
    if (std::isnan(x)) x = angle(a, b, c);
    return x;
  };
  // best[i][j]: the best partition of the sub-polygon i..j (chord i-j closing it); its last
  // cell is i, k, j (triangle) or i, k, l, j (quadrilateral).
  const Score none;
  std::vector<std::vector<Score>> best(size_t(n), std::vector<Score>(size_t(n), none));
  std::vector<std::vector<std::pair<int, int>>> apex(size_t(n), std::vector<std::pair<int, int>>(size_t(n), {-1, -1}));
  for (int len = 2; len < n; ++len)
    for (int i = 0; i + len < n; ++i) {
      const int j = i + len;
      Score b{-INFINITY, -INFINITY, 1, 0, std::numeric_limits<int>::max() / 4};
      for (int k = i + 1; k < j; ++k) {
        Score s = combine(combine(best[size_t(i)][size_t(k)], best[size_t(k)][size_t(j)]), cellScore(cached, patches, {i, k, j}));
        if (s.better(b)) b = s, apex[size_t(i)][size_t(j)] = {k, -1};
        for (int l = k + 1; l < j; ++l) {
          Score q = combine(combine(best[size_t(i)][size_t(k)], best[size_t(k)][size_t(l)]),
                            combine(best[size_t(l)][size_t(j)], cellScore(cached, patches, {i, k, l, j})));
          if (q.better(b)) b = q, apex[size_t(i)][size_t(j)] = {k, l};
        }
      }
      best[size_t(i)][size_t(j)] = b;
    }
  Triangulation dp;
  std::vector<std::pair<int, int>> todo{{0, n - 1}};
  while (!todo.empty()) {
    auto [i, j] = todo.back();
    todo.pop_back();
    if (j - i < 2) continue;
    auto [k, l] = apex[size_t(i)][size_t(j)];
    if (l < 0) {
      dp.cells.push_back({i, k, j});
      todo.push_back({i, k}), todo.push_back({k, j});
    } else {
      dp.cells.push_back({i, k, l, j});
      todo.push_back({i, k}), todo.push_back({k, l}), todo.push_back({l, j});
    }
  }
  const Score dp_score = best[0][size_t(n - 1)];
  dp.worst = dp_score.worst;

  Triangulation fan;
  fan.hub = true;
  Score fan_score = none;
  for (int i = 0; i < n; ++i) {
    fan.cells.push_back({i, (i + 1) % n, n});
    fan_score = combine(fan_score, cellScore(cached, patches, fan.cells.back()));
  }
  fan.worst = fan_score.worst;
  // The fan has more cells than any partition by chords: compared by the mean log.
  const bool fan_better = fan_score.impossible != dp_score.impossible ? fan_score.impossible < dp_score.impossible
                         : fan_score.poor != dp_score.poor ? fan_score.poor < dp_score.poor
                         : fan_score.logsum / fan_score.cells != dp_score.logsum / dp_score.cells
                             ? fan_score.logsum / fan_score.cells > dp_score.logsum / dp_score.cells
                             : fan_score.worst > dp_score.worst;
  return fan_better ? fan : dp;
}

}  // namespace isoquad::general
