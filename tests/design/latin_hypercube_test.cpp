#include <gtest/gtest.h>

#include <set>

#include "design/design_metrics.h"
#include "design/latin_hypercube.h"

using namespace isoquad::design;

namespace {
// True when every axis has exactly one point in each of the n cells.
bool isLatin(const Design& d) {
  const int n = static_cast<int>(d.size());
  for (size_t a = 0; a < d[0].size(); ++a) {
    std::set<int> cells;
    for (const auto& p : d) {
      if (p[a] < 0 || p[a] >= 1) return false;
      cells.insert(static_cast<int>(p[a] * n));
    }
    if (static_cast<int>(cells.size()) != n) return false;
  }
  return true;
}
}  // namespace

TEST(LatinHypercube, RandomOneIsLatin) {
  DesignRng rng(7);
  Design d = randomLatinHypercube(20, 4, rng);
  ASSERT_EQ(d.size(), 20u);
  EXPECT_TRUE(isLatin(d));
}

TEST(LatinHypercube, MaximinIsLatinAndReproducible) {
  Design a = maximinLatinHypercube(30, 3, 42);
  Design b = maximinLatinHypercube(30, 3, 42);
  Design c = maximinLatinHypercube(30, 3, 43);
  EXPECT_TRUE(isLatin(a));
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(LatinHypercube, Maximin65PointsBeatsMedianOf100Random) {
  Design d = maximinLatinHypercube(65, 6, 1);
  double dmin = minPairwiseDistance(d);
  double median = medianRandomLhsMinDistance(65, 6, 100, 12345);
  EXPECT_GT(dmin, median);
  EXPECT_TRUE(isLatin(d));
}

TEST(LatinHypercube, RejectsTooFewPoints) {
  EXPECT_THROW(maximinLatinHypercube(1, 3, 1), std::invalid_argument);
}

TEST(DesignMetrics, MinPairwiseDistance) {
  Design d{{0, 0}, {1, 0}, {0.3, 0.4}};
  EXPECT_DOUBLE_EQ(minPairwiseDistance(d), 0.5);
}
