// The smooth hub's junction square from curvature (decompose/curvature_level.h): on a tube with
// a neck (negative Gaussian curvature in a band) the level lands on the neck wherever it is and
// moves with it continuously; a plain cylinder and a sphere with holes have no such band.
#include <gtest/gtest.h>

#include <cmath>

#include "decompose/cuboid/curvature_level.h"
#include "mesh/angle_defects.h"
#include "support/shapes.h"
#include "surface/harmonic.h"

namespace isoquad {
namespace {

// A tube of height 4 whose radius dips from 1 to 0.7 about t = at (width 0.06 of the height).
TriMesh neckTube(double at) {
  return test::makeTube(32, 160, 4.0, [at](double t) { return 1.0 - 0.3 * std::exp(-std::pow((t - at) / 0.06, 2)); });
}

// f3 for the tube: 0 on its lower loop (z = 0), 1 on the upper one: nearly z / 4.
std::vector<double> f3Of(const TriMesh& m) {
  auto loops = boundary_loops(m);
  EXPECT_EQ(loops.size(), 2u);
  const bool first_low = m.point(OpenMesh::VertexHandle(loops[0][0]))[2] < 1.0;
  auto f = harmonic_function(m, first_low ? loops[0] : loops[1], first_low ? loops[1] : loops[0]);
  EXPECT_TRUE(f.ok()) << f.error;
  return f.value;
}

TEST(CurvatureLevel, AngleDefectsSumToTheTubesBoundaryTurning) {
  // Gauss-Bonnet on an open tube (chi = 0): the defects cancel, whatever the neck does.
  TriMesh m = neckTube(0.5);
  double total = 0, most_negative = 0;
  for (double k : angleDefects(m)) total += k, most_negative = std::min(most_negative, k);
  EXPECT_NEAR(total, 0.0, 1e-9);
  EXPECT_LT(most_negative, -1e-3);  // the neck's vertices
}

TEST(CurvatureLevel, TheSquareLandsOnTheNeckAndMovesWithIt) {
  double previous = -1, previous_neck = -1;
  for (double at : {0.3, 0.325, 0.6}) {  // on grid rows: the neck's ring is one row
    TriMesh m = neckTube(at);
    auto f3 = f3Of(m);
    // f3 at the neck: the mean over the grid row nearest its narrowest ring (z = 4 at).
    double neck = 0, n = 0, row = 4.0 * std::round(at * 160) / 160;
    for (auto v : m.vertices())
      if (std::abs(m.point(v)[2] - row) < 1e-9) neck += f3[size_t(v.idx())], n += 1;
    ASSERT_GT(n, 0);
    neck /= n;
    auto c = curvatureHubLevel(m, f3);
    ASSERT_TRUE(c.ok()) << c.error;
    EXPECT_NEAR(c.value.level, neck, 0.002) << "neck at " << at;
    EXPECT_LT(c.value.curvature, -0.5 * M_PI);
    // Continuous: a neck moved by 2.5 % of the height moves the level by what f3 moves there
    // (about 0.01), not by a step of the search grid (0.0075).
    if (previous > 0 && at < 0.4) EXPECT_NEAR(c.value.level - previous, neck - previous_neck, 0.002);
    previous = c.value.level, previous_neck = neck;
  }
}

TEST(CurvatureLevel, NoBandOfNegativeCurvatureIsANamedError) {
  TriMesh tube = test::makeCylinder(24, 16);
  auto c = curvatureHubLevel(tube, f3Of(tube));
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error.find("no band of concentrated negative Gaussian curvature"), std::string::npos) << c.error;
  TriMesh pants = test::makePants(8);  // a sphere with 3 holes: K > 0 everywhere
  std::vector<double> f(pants.n_vertices());
  for (auto v : pants.vertices()) f[size_t(v.idx())] = 0.5 * (1.0 - pants.point(v)[2]);
  EXPECT_FALSE(curvatureHubLevel(pants, f).ok());
  EXPECT_FALSE(curvatureHubLevel(pants, std::vector<double>(3, 0.0)).ok());  // wrong size: error, no crash
}

}  // namespace
}  // namespace isoquad
