#include <gtest/gtest.h>

#include "design/star_design.h"

using namespace isoquad::design;

TEST(StarDesign, Has1Plus4dPoints) {
  EXPECT_EQ(starDesign(1).size(), 5u);
  EXPECT_EQ(starDesign(9).size(), 37u);
}

TEST(StarDesign, CentreThenFourLevelsOnOneAxisAtATime) {
  Design d = starDesign(3);
  for (double v : d[0]) EXPECT_DOUBLE_EQ(v, 0.5);
  for (size_t i = 1; i < d.size(); ++i) {
    int off_centre = 0;
    for (double v : d[i]) off_centre += v != 0.5;
    EXPECT_EQ(off_centre, 1) << "point " << i;
  }
  // Axis 1 carries points 5..8 at min, mid-low, mid-high, max.
  EXPECT_DOUBLE_EQ(d[5][1], 0.0);
  EXPECT_DOUBLE_EQ(d[6][1], 0.25);
  EXPECT_DOUBLE_EQ(d[7][1], 0.75);
  EXPECT_DOUBLE_EQ(d[8][1], 1.0);
}

TEST(StarDesign, RejectsZeroParameters) { EXPECT_THROW(starDesign(0), std::invalid_argument); }
