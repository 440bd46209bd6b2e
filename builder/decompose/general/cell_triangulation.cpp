#include "decompose/general/cell_triangulation.h"

#include <cmath>
#include <utility>

namespace isoquad::general {

double cornerScore(double angle) { return angle > 0 && angle < M_PI ? std::sin(angle) : -1.0; }

namespace {

// (worst corner, sum of cells' worst corners), compared lexicographically.
using Score = std::pair<double, double>;

Score cellScore(const CornerAngle& angle, int a, int b, int c) {
  const double w = std::min({cornerScore(angle(a, b, c)), cornerScore(angle(b, c, a)), cornerScore(angle(c, a, b))});
  return {w, w};
}

Score combine(const Score& x, const Score& y) { return {std::min(x.first, y.first), x.second + y.second}; }

}  // namespace

Triangulation chooseTriangulation(int n, const CornerAngle& angle) {
  // best[i][j]: the best triangulation of the sub-polygon i..j (chord i-j closing it).
  const Score none{INFINITY, 0.0};
  std::vector<std::vector<Score>> best(size_t(n), std::vector<Score>(size_t(n), none));
  std::vector<std::vector<int>> apex(size_t(n), std::vector<int>(size_t(n), -1));
  for (int len = 2; len < n; ++len)
    for (int i = 0; i + len < n; ++i) {
      const int j = i + len;
      Score b{-INFINITY, -INFINITY};
      for (int k = i + 1; k < j; ++k) {
        Score s = combine(combine(best[size_t(i)][size_t(k)], best[size_t(k)][size_t(j)]), cellScore(angle, i, k, j));
        if (s > b) b = s, apex[size_t(i)][size_t(j)] = k;
      }
      best[size_t(i)][size_t(j)] = b;
    }
  Triangulation dp;
  std::vector<std::pair<int, int>> todo{{0, n - 1}};
  while (!todo.empty()) {
    auto [i, j] = todo.back();
    todo.pop_back();
    if (j - i < 2) continue;
    const int k = apex[size_t(i)][size_t(j)];
    dp.cells.push_back({i, k, j});
    todo.push_back({i, k}), todo.push_back({k, j});
  }
  const Score dp_score = best[0][size_t(n - 1)];
  dp.worst = dp_score.first;

  Triangulation fan;
  fan.hub = true;
  Score fan_score = none;
  for (int i = 0; i < n; ++i) {
    fan.cells.push_back({i, (i + 1) % n, n});
    fan_score = combine(fan_score, cellScore(angle, i, (i + 1) % n, n));
  }
  fan.worst = fan_score.first;
  // Ties by the mean of the cells' worst corners (the fan has two cells more).
  const Score dp_mean{dp_score.first, dp_score.second / (n - 2)}, fan_mean{fan_score.first, fan_score.second / n};
  return fan_mean > dp_mean ? fan : dp;
}

}  // namespace isoquad::general
