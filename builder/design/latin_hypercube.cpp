#include "design/latin_hypercube.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "design/design_metrics.h"

namespace isoquad::design {
namespace {

void checkArgs(int n, int dims) {
  if (n < 2) throw std::invalid_argument("a Latin hypercube needs at least 2 points");
  if (dims < 1) throw std::invalid_argument("a Latin hypercube needs at least one parameter");
  if (n > 100000) throw std::invalid_argument("Latin hypercube limited to 100000 points");
}

// Pairwise terms (d0/d_ij)^p, scaled by the start design's minimum distance d0 so that
// p = 50 stays far from overflow; the scale does not change which design is better.
struct PhiState {
  int n;
  double p, scale2;  // scale2 = d0^2
  std::vector<double> d2;  // squared distances, n*n
  double sum = 0;

  double term(double dist2) const { return std::pow(scale2 / dist2, 0.5 * p); }
  double phi() const { return std::pow(sum, 1.0 / p); }
};

}  // namespace

Design randomLatinHypercube(int n, int dims, DesignRng& rng) {
  checkArgs(n, dims);
  Design d(n, Point(dims));
  std::vector<int> perm(n);
  for (int a = 0; a < dims; ++a) {
    for (int i = 0; i < n; ++i) perm[i] = i;
    for (int i = n - 1; i > 0; --i) std::swap(perm[i], perm[rng.below(static_cast<size_t>(i) + 1)]);
    for (int i = 0; i < n; ++i) d[i][a] = (perm[i] + rng.uniform()) / n;
  }
  return d;
}

Design maximinLatinHypercube(int n, int dims, uint64_t seed, const MaximinOptions& options) {
  checkArgs(n, dims);
  DesignRng rng(seed);
  Design x = randomLatinHypercube(n, dims, rng);
  const long iterations =
      options.iterations > 0 ? options.iterations : std::max(20000L, 200L * n * dims);

  PhiState st{n, options.p, 0, std::vector<double>(static_cast<size_t>(n) * n, 0.0)};
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      double s = 0;
      for (int a = 0; a < dims; ++a) s += (x[i][a] - x[j][a]) * (x[i][a] - x[j][a]);
      st.d2[i * n + j] = st.d2[j * n + i] = s;
    }
  double d0 = minPairwiseDistance(x);
  st.scale2 = d0 * d0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) st.sum += st.term(st.d2[i * n + j]);

  double phi = st.phi();
  double best_phi = phi;
  Design best = x;
  // Geometric cooling from a temperature that accepts a few-percent worsening early on.
  double temp = 0.05 * phi;
  const double cooling = std::pow(1e-4, 1.0 / static_cast<double>(iterations));
  std::vector<double> new_i(n), new_j(n);
  for (long it = 0; it < iterations; ++it, temp *= cooling) {
    int a = static_cast<int>(rng.below(dims));
    int i = static_cast<int>(rng.below(n));
    int j = static_cast<int>(rng.below(n - 1));
    if (j >= i) ++j;
    // Swapping column a of rows i and j changes only distances from i and from j.
    double xi = x[i][a], xj = x[j][a];
    double delta = 0;
    for (int k = 0; k < n; ++k) {
      if (k == i || k == j) continue;
      double xk = x[k][a];
      new_i[k] = st.d2[i * n + k] - (xi - xk) * (xi - xk) + (xj - xk) * (xj - xk);
      new_j[k] = st.d2[j * n + k] - (xj - xk) * (xj - xk) + (xi - xk) * (xi - xk);
      delta += st.term(new_i[k]) + st.term(new_j[k]) - st.term(st.d2[i * n + k]) -
               st.term(st.d2[j * n + k]);
    }
    double new_sum = st.sum + delta;
    if (!(new_sum > 0) || !std::isfinite(new_sum)) continue;
    double new_phi = std::pow(new_sum, 1.0 / st.p);
    bool accept = new_phi < phi || rng.uniform() < std::exp((phi - new_phi) / temp);
    if (!accept) continue;
    std::swap(x[i][a], x[j][a]);
    for (int k = 0; k < n; ++k) {
      if (k == i || k == j) continue;
      st.d2[i * n + k] = st.d2[k * n + i] = new_i[k];
      st.d2[j * n + k] = st.d2[k * n + j] = new_j[k];
    }
    st.sum = new_sum;
    phi = new_phi;
    if (phi < best_phi) {
      best_phi = phi;
      best = x;
    }
  }
  return best;
}

double medianRandomLhsMinDistance(int n, int dims, int count, uint64_t seed) {
  if (count < 1) throw std::invalid_argument("need at least one random design to compare");
  DesignRng rng(seed);
  std::vector<double> dmin;
  for (int c = 0; c < count; ++c) dmin.push_back(minPairwiseDistance(randomLatinHypercube(n, dims, rng)));
  std::sort(dmin.begin(), dmin.end());
  return count % 2 ? dmin[count / 2] : 0.5 * (dmin[count / 2 - 1] + dmin[count / 2]);
}

}  // namespace isoquad::design
