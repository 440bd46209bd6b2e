#include <gtest/gtest.h>

#include "mesh/sharp_features.h"
#include "support/shapes.h"

using namespace isoquad;

TEST(SharpFeatures, CubeHasTwelveCurvesAndEightCorners) {
  TriMesh m = test::makeCube(4);
  FeatureGraph g = detectSharpFeatures(m);
  EXPECT_EQ(g.curves.size(), 12u);
  EXPECT_EQ(g.corners.size(), 8u);
  EXPECT_EQ(g.corner_degrees, (std::map<int, size_t>{{3, 8}}));
  EXPECT_EQ(g.sharp_edges, 12u * 4);
  EXPECT_EQ(g.boundary_edges, 0u);
  for (const auto& c : g.curves) {
    EXPECT_FALSE(c.closed);
    EXPECT_NEAR(c.length, 1.0, 1e-12);
    EXPECT_EQ(c.vertices.size(), 5u);
  }
  // The properties are on the mesh for later stages.
  OpenMesh::VPropHandleT<bool> corner;
  ASSERT_TRUE(m.get_property_handle(corner, kPropCorner));
  EXPECT_TRUE(m.property(corner, TriMesh::VertexHandle(g.corners[0])));
}

TEST(SharpFeatures, SmoothTorusHasNone) {
  TriMesh m = test::makeTorus(32, 16);
  FeatureGraph g = detectSharpFeatures(m);
  EXPECT_EQ(g.sharp_edges, 0u);
  EXPECT_TRUE(g.curves.empty());
  EXPECT_TRUE(g.corners.empty());
}

TEST(SharpFeatures, AngleThresholdIsConfigurable) {
  TriMesh m = test::makeTorus(32, 16);  // about 22.5 deg between quads around the tube
  FeatureOptions loose;
  loose.sharp_angle_deg = 15;
  EXPECT_GT(detectSharpFeatures(m, loose).sharp_edges, 0u);
  EXPECT_EQ(detectSharpFeatures(m).sharp_edges, 0u) << "default 35 deg must not catch 22.5 deg steps";
}

TEST(SharpFeatures, CylinderBoundariesAreClosedCurves) {
  TriMesh m = test::makeCylinder(32, 4);
  FeatureGraph g = detectSharpFeatures(m);
  ASSERT_EQ(g.curves.size(), 2u);
  for (const auto& c : g.curves) {
    EXPECT_TRUE(c.closed);
    EXPECT_TRUE(c.boundary);
    EXPECT_EQ(c.vertices.size(), 32u);
  }
  EXPECT_TRUE(g.corners.empty());
}

TEST(SharpFeatures, SquareHolesHaveTurnCorners) {
  TriMesh m = test::makePants(8);
  FeatureGraph g = detectSharpFeatures(m);
  // Each square hole: 4 corners where the boundary turns by about 90 deg, 4 curves between.
  EXPECT_EQ(g.turn_corners, 12u);
  EXPECT_EQ(g.curves.size(), 12u);
  EXPECT_EQ(g.sharp_edges, 0u);
}

TEST(SharpFeatures, Genus2PlateGraph) {
  TriMesh m = test::makeGenus2Plate(2);
  FeatureGraph g = detectSharpFeatures(m);
  // A box with two square tunnels: 8 outer + 2 x 8 tunnel corners, all of degree 3;
  // 12 outer edges + 2 x (4 + 4 rims + 4 vertical) tunnel edges.
  EXPECT_EQ(g.corners.size(), 24u);
  EXPECT_EQ(g.corner_degrees, (std::map<int, size_t>{{3, 24}}));
  EXPECT_EQ(g.curves.size(), 36u);
}
