// Quality measures with known answers: skewed quads, folded quads, distances, family checks.
#include "analytic_layouts.h"
#include "layout/arc_counts.h"
#include "quads/extract_quads.h"
#include "quads/family_checks.h"
#include "quads/quad_topology.h"
#include "quads/quality.h"
#include "quads/surface_distance.h"
#include "support/shapes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace isoquad {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::array<Vec3, 4> parallelogram(double degrees) {
  const double a = degrees * kPi / 180;
  const Vec3 e(std::cos(a), std::sin(a), 0);
  return {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 0, 0) + e, e};
}

TEST(Quality, ScaledJacobianOfASkewedQuadIsTheSineOfItsAngle) {
  EXPECT_NEAR(quadScaledJacobian(parallelogram(90)), 1.0, 1e-12);
  EXPECT_NEAR(quadScaledJacobian(parallelogram(60)), std::sin(60 * kPi / 180), 1e-12);
  EXPECT_NEAR(quadScaledJacobian(parallelogram(30)), 0.5, 1e-12);
  // A rectangle of any aspect ratio is perfect.
  EXPECT_NEAR(quadScaledJacobian({Vec3(0, 0, 0), Vec3(5, 0, 0), Vec3(5, 1, 0), Vec3(0, 1, 0)}), 1.0,
              1e-12);
  std::array<double, 4> angles = quadCornerAngles(parallelogram(60));
  EXPECT_NEAR(angles[0], 60, 1e-9);
  EXPECT_NEAR(angles[1], 120, 1e-9);
}

TEST(Quality, FoldedQuadHasNegativeScaledJacobian) {
  // An arrowhead: corner 2 pushed past the diagonal makes a reflex corner.
  std::array<Vec3, 4> dart = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0.5, 0.5, 0), Vec3(0, 2, 0)};
  EXPECT_LT(quadScaledJacobian(dart), 0.0);
  EXPECT_GT(quadCornerAngles(dart)[2], 180.0);
  std::array<Vec3, 4> degenerate = {Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  EXPECT_EQ(quadScaledJacobian(degenerate), 0.0);
}

TEST(Quality, ElementQualityAggregates) {
  QuadMesh m;
  for (const Vec3& p : parallelogram(60)) m.positions.push_back({p[0], p[1], p[2]});
  for (const Vec3& p : parallelogram(90)) m.positions.push_back({p[0] + 3, p[1], p[2]});
  m.positions.push_back({9, 9, 0});
  m.quads = {{0, 1, 2, 3}, {4, 5, 6, 7}};
  m.triangles = {{4, 5, 8}};
  ElementQuality q = elementQuality(m);
  EXPECT_NEAR(q.pure_quad_ratio, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(q.sj_min, std::sin(kPi / 3), 1e-12);
  EXPECT_NEAR(q.sj_mean, (1 + std::sin(kPi / 3)) / 2, 1e-12);
  EXPECT_NEAR(q.angle_dev_max, 30.0, 1e-9);
  EXPECT_NEAR(q.angle_dev_mean, 15.0, 1e-9);  // 4 x 30 + 4 x 0 over 8 corners
  EXPECT_EQ(q.inverted, 0u);
}

TEST(Quality, FlippedQuadShowsAsMisorientedEdges) {
  test::AnalyticLayout a = test::squareLayout();
  setCounts(a.layout, countsForEdgeLength(a.layout, 0.25));
  QuadMesh m = extractQuads(a.layout, {a.maps.begin(), a.maps.end()});
  EXPECT_EQ(analyzeQuadTopology(m).misoriented_edges, 0u);
  std::swap(m.quads[5][1], m.quads[5][3]);  // an interior quad walked the other way
  QuadTopology t = analyzeQuadTopology(m);
  EXPECT_EQ(t.misoriented_edges, 4u);
  EXPECT_FALSE(t.conforming());
}

TEST(Quality, DistanceToTheSameCubeIsZeroAndShiftIsMeasured) {
  test::AnalyticLayout a = test::cubeLayout();
  setCounts(a.layout, countsForEdgeLength(a.layout, 0.25));
  QuadMesh q = extractQuads(a.layout, {a.maps.begin(), a.maps.end()});
  TriMesh cube = test::makeCube(3);
  SurfaceDistance d = twoSidedDistance(q, cube);
  EXPECT_NEAR(d.diagonal, std::sqrt(3.0), 1e-12);
  EXPECT_LT(d.max, 1e-12);
  // Push the quads 0.01 outward along +x on the x = 1 face only.
  for (auto& p : q.positions)
    if (p[0] > 1 - 1e-12) p[0] += 0.01;
  d = twoSidedDistance(q, cube);
  EXPECT_NEAR(d.max * d.diagonal, 0.01, 1e-9);
  // The x = 1 face is 1/6 of the area; the strip around it on the neighbouring faces tilts.
  EXPECT_GT(d.mean * d.diagonal, 0.01 / 6 * 0.9);
  EXPECT_LT(d.mean * d.diagonal, 0.01 / 6 * 2.0);
  EXPECT_GT(d.input_to_quads_max, 0.0);
  EXPECT_GT(d.quads_to_input_max, 0.0);
  EXPECT_THROW(twoSidedDistance(QuadMesh{}, cube), std::invalid_argument);
}

TEST(Quality, CoarseCylinderQuadsHaveTheChordError) {
  // 4 quads around a circle of radius 1 sit up to 1 - cos(45 deg) inside it (at quad centres,
  // where the bilinear surface is flat across the chord).
  test::AnalyticLayout a = test::cylinderLayout();
  setCounts(a.layout, std::vector<int>(a.layout.arcs.size(), 1));
  QuadMesh q = extractQuads(a.layout, {a.maps.begin(), a.maps.end()});
  TriMesh cyl = test::makeCylinder(256, 4);
  SurfaceDistance d = twoSidedDistance(q, cyl, 4);
  EXPECT_NEAR(d.max * d.diagonal, 1 - std::cos(kPi / 4), 2e-3);
}

TEST(Quality, ConnectivityDifferenceNamesInstanceAndQuad) {
  test::AnalyticLayout a = test::torusLayout();
  setCounts(a.layout, countsForEdgeLength(a.layout, 0.3));
  QuadMesh m0 = extractQuads(a.layout, {a.maps.begin(), a.maps.end()});
  QuadMesh m1 = m0, m2 = m0;
  for (auto& p : m1.positions) p[2] *= 2;
  EXPECT_FALSE(firstConnectivityDifference({&m0, &m1, &m2}, {"a", "b", "c"}));
  std::swap(m2.quads[7][0], m2.quads[7][2]);
  auto diff = firstConnectivityDifference({&m0, &m1, &m2}, {"a", "b", "c"});
  ASSERT_TRUE(diff);
  EXPECT_NE(diff->find("c: connectivity differs from a: quad 7 is"), std::string::npos) << *diff;
  m2 = m0;
  m2.positions.pop_back();
  diff = firstConnectivityDifference({&m0, &m2}, {});
  ASSERT_TRUE(diff);
  EXPECT_NE(diff->find("instance 1"), std::string::npos) << *diff;
}

TEST(Quality, LandmarkDriftInMeanEdgeLengths) {
  test::AnalyticLayout a = test::squareLayout();
  setCounts(a.layout, countsForEdgeLength(a.layout, 0.1));  // 10 x 10, edge 0.1
  QuadMesh m0 = extractQuads(a.layout, {a.maps.begin(), a.maps.end()});
  QuadMesh m1 = m0;
  for (auto& p : m1.positions) p[0] *= 2;  // instance 1 twice as wide: mean edge 0.15
  EXPECT_NEAR(meanEdgeLength(m0), 0.1, 1e-12);
  EXPECT_NEAR(meanEdgeLength(m1), 0.15, 1e-12);
  // Landmark near grid point (0.3, 0.5); on instance 1 it moved to x = 0.75 instead of 0.6.
  std::vector<std::vector<std::array<double, 3>>> marks = {{{0.31, 0.5, 0}}, {{0.75, 0.5, 0}}};
  LandmarkDrift d = landmarkDrift({&m0, &m1}, marks, 0);
  ASSERT_EQ(d.vertex.size(), 1u);
  EXPECT_NEAR(m0.positions[d.vertex[0]][0], 0.3, 1e-12);
  EXPECT_NEAR(d.drift[0][0], 0.01 / 0.1, 1e-9);
  EXPECT_NEAR(d.drift[1][0], 0.15 / 0.15, 1e-9);
  EXPECT_NEAR(d.max, 1.0, 1e-9);
  EXPECT_EQ(d.worst_instance, 1u);
  marks[1].clear();
  EXPECT_THROW(landmarkDrift({&m0, &m1}, marks, 0), std::invalid_argument);
}

}  // namespace
}  // namespace isoquad
