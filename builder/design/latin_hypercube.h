#pragma once
// Latin hypercube designs: random ones and maximin-optimised ones, reproducible from a seed.
#include <cstdint>
#include <random>

#include "design/design.h"

namespace isoquad::design {

// Seeded random numbers whose sequence is the same on every platform (std::mt19937_64 is
// specified bit-exactly; the std distributions are not, so none are used).
class DesignRng {
 public:
  explicit DesignRng(uint64_t seed) : engine_(seed) {}
  // Returns a uniform double in [0, 1).
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // Returns a uniform integer in [0, n).
  size_t below(size_t n) { return static_cast<size_t>(uniform() * static_cast<double>(n)); }

 private:
  std::mt19937_64 engine_;
};

// Returns a random Latin hypercube of n points in [0,1]^dims: each axis cut into n equal
// cells, one point per cell per axis, placed uniformly inside its cell (McKay et al. 1979).
Design randomLatinHypercube(int n, int dims, DesignRng& rng);

struct MaximinOptions {
  double p = 50;              // Morris-Mitchell phi_p exponent; large p approaches maximin
  long iterations = 0;        // column swaps tried; 0 means 200 * n * dims (at least 20000)
};

// Returns a maximin Latin hypercube: a random one improved by simulated annealing over
// column-wise swaps of two points' coordinates (keeps the Latin property), minimising the
// Morris-Mitchell criterion phi_p = (sum_{i<j} d_ij^-p)^(1/p). Same seed, same design.
Design maximinLatinHypercube(int n, int dims, uint64_t seed, const MaximinOptions& options = {});

// Returns the median, over `count` random Latin hypercubes of n points drawn from `seed`, of
// their minimum pairwise distance: the baseline an optimised design should beat.
double medianRandomLhsMinDistance(int n, int dims, int count, uint64_t seed);

}  // namespace isoquad::design
