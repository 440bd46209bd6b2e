#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "design/smolyak_grid.h"

using namespace isoquad::design;

// Known sizes of Clenshaw-Curtis Smolyak grids (e.g. Novak & Ritter; Burkardt's tables).
TEST(SmolyakGrid, CountsMatchTheLiterature) {
  const size_t d2[] = {1, 5, 13, 29, 65, 145};
  for (int l = 0; l < 6; ++l) EXPECT_EQ(smolyakGrid(2, l).size(), d2[l]) << "d=2 level " << l;
  EXPECT_EQ(smolyakGrid(3, 2).size(), 25u);
  EXPECT_EQ(smolyakGrid(3, 3).size(), 69u);
  for (int d : {4, 6, 9}) {
    EXPECT_EQ(smolyakGrid(d, 1).size(), size_t(2 * d + 1));
    EXPECT_EQ(smolyakGrid(d, 2).size(), size_t(2 * d * d + 2 * d + 1));
  }
  EXPECT_EQ(smolyakGridSize(9, 3), smolyakGrid(9, 3).size());
}

TEST(SmolyakGrid, PointsAreDistinctAndInsideTheCube) {
  Design g = smolyakGrid(3, 4);
  std::set<std::vector<long long>> seen;
  for (const auto& p : g) {
    std::vector<long long> key;
    for (double v : p) {
      EXPECT_GE(v, 0.0);
      EXPECT_LE(v, 1.0);
      key.push_back(std::llround(v * 1e9));
    }
    EXPECT_TRUE(seen.insert(key).second) << "duplicate point";
  }
}

TEST(SmolyakGrid, OneDimensionIsTheClenshawCurtisRule) {
  // Level 2 in 1-D: the 5 nodes (1 - cos(pi k/4))/2.
  Design g = smolyakGrid(1, 2);
  std::set<long long> got, want;
  for (const auto& p : g) got.insert(std::llround(p[0] * 1e9));
  for (int k = 0; k <= 4; ++k) want.insert(std::llround(0.5 * (1 - std::cos(M_PI * k / 4)) * 1e9));
  EXPECT_EQ(got, want);
}
