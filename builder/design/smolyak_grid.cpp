#include "design/smolyak_grid.h"

#include <cmath>
#include <stdexcept>

namespace isoquad::design {
namespace {

// Clenshaw-Curtis nodes are nested, so the grid is the disjoint union, over multi-indices
// k with |k| <= level, of tensor products of the nodes *new* at each 1-D level k_i:
// level 0 {0.5}, level 1 {0, 1}, level j >= 2 the 2^(j-1) nodes (1 - cos(pi*m/2^j))/2, m odd.
// Building it from these differences needs no duplicate removal.
std::vector<double> newNodes(int j) {
  if (j == 0) return {0.5};
  if (j == 1) return {0.0, 1.0};
  std::vector<double> nodes;
  const int n = 1 << j;
  for (int m = 1; m < n; m += 2) nodes.push_back(0.5 * (1.0 - std::cos(M_PI * m / n)));
  return nodes;
}

size_t newCount(int j) { return j == 0 ? 1 : (j == 1 ? 2 : (size_t{1} << (j - 1))); }

void checkArgs(int dims, int level) {
  if (dims < 1) throw std::invalid_argument("Smolyak grid needs at least one parameter");
  if (level < 0 || level > 12) throw std::invalid_argument("Smolyak level must be in [0, 12]");
}

// Visits every multi-index k in N^dims with |k| <= budget.
template <class F>
void forEachIndex(std::vector<int>& k, int axis, int budget, F&& f) {
  if (axis == static_cast<int>(k.size())) {
    f(k);
    return;
  }
  for (int j = 0; j <= budget; ++j) {
    k[axis] = j;
    forEachIndex(k, axis + 1, budget - j, f);
  }
  k[axis] = 0;
}

}  // namespace

size_t smolyakGridSize(int dims, int level) {
  checkArgs(dims, level);
  size_t total = 0;
  std::vector<int> k(dims, 0);
  forEachIndex(k, 0, level, [&](const std::vector<int>& idx) {
    size_t n = 1;
    for (int j : idx) n *= newCount(j);
    total += n;
  });
  return total;
}

Design smolyakGrid(int dims, int level) {
  if (smolyakGridSize(dims, level) > 10'000'000)
    throw std::invalid_argument("Smolyak grid of " + std::to_string(dims) + " parameters at level " +
                                std::to_string(level) + " has more than 10 million points");
  Design out;
  std::vector<int> k(dims, 0);
  forEachIndex(k, 0, level, [&](const std::vector<int>& idx) {
    std::vector<std::vector<double>> axes;
    for (int j : idx) axes.push_back(newNodes(j));
    // Tensor product of the per-axis new nodes, odometer order.
    std::vector<size_t> pos(dims, 0);
    while (true) {
      Point p(dims);
      for (int a = 0; a < dims; ++a) p[a] = axes[a][pos[a]];
      out.push_back(std::move(p));
      int a = dims - 1;
      while (a >= 0 && ++pos[a] == axes[a].size()) pos[a--] = 0;
      if (a < 0) break;
    }
  });
  return out;
}

}  // namespace isoquad::design
