#include <gtest/gtest.h>

#include "fixtures.h"
#include "support/shapes.h"
#include "surface/harmonic.h"
#include "surface/iso_curves.h"

using namespace isoquad;

TEST(IsoCurves, HarmonicFunctionOnACylinderHasOneClosedLoopPerLevel) {
  TriMesh m = test::makeCylinder(24, 8);
  auto f = test::cylinder_height_function(m);
  auto curves = iso_curves(m, f, 0.37);
  ASSERT_TRUE(curves) << curves.error;
  ASSERT_EQ(curves.value.size(), 1u);
  const SurfaceCurve& c = curves.value[0];
  EXPECT_TRUE(c.closed);
  EXPECT_EQ(first_broken_segment(m, c), -1);
  for (const SurfacePoint& p : c.points) {
    EXPECT_NEAR(interpolate(m, f, p), 0.37, 1e-12);
    EXPECT_NEAR(position(m, p)[2], 0.74, 1e-9);  // f = z / 2 on this symmetric cylinder
  }
  // The loop goes once around: its length is close to the polygon's perimeter.
  EXPECT_NEAR(length(m, c), 24 * 2 * std::sin(M_PI / 24), 1e-6);
}

TEST(IsoCurves, ValuesNearTheLevelAreSnappedToVertices) {
  TriMesh m = test::makeCylinder(24, 8);
  auto f = test::cylinder_height_function(m);
  double row = f[test::vertices_at_height(m, 0.5).front()];
  auto curves = iso_curves(m, f, row + 1e-9);
  ASSERT_TRUE(curves) << curves.error;
  ASSERT_EQ(curves.value.size(), 1u);
  EXPECT_TRUE(curves.value[0].closed);
  EXPECT_EQ(curves.value[0].points.size(), 24u);
  for (const SurfacePoint& p : curves.value[0].points) EXPECT_TRUE(p.is_vertex());
}

TEST(IsoCurves, OpenCurvesEndOnTheBoundary) {
  TriMesh m = test::makeDisk(16, 5);
  std::vector<double> x = test::coordinate(m, 0);
  auto curves = iso_curves(m, x, 0.13);
  ASSERT_TRUE(curves) << curves.error;
  ASSERT_EQ(curves.value.size(), 1u);
  const SurfaceCurve& c = curves.value[0];
  EXPECT_FALSE(c.closed);
  EXPECT_EQ(first_broken_segment(m, c), -1);
  for (const SurfacePoint* p : {&c.points.front(), &c.points.back()}) {
    ASSERT_TRUE(p->is_edge() || p->is_vertex());
    if (p->is_edge()) {
      EXPECT_TRUE(m.is_boundary(OpenMesh::EdgeHandle(p->index)));
    } else {
      EXPECT_TRUE(m.is_boundary(OpenMesh::VertexHandle(p->index)));
    }
  }
}

TEST(IsoCurves, ALevelOutsideTheRangeHasNoCurveAndBadInputIsAnError) {
  TriMesh m = test::makeCylinder(12, 4);
  auto f = test::cylinder_height_function(m);
  auto none = iso_curves(m, f, 3.0);
  ASSERT_TRUE(none);
  EXPECT_TRUE(none.value.empty());
  EXPECT_FALSE(iso_curves(m, std::vector<double>(3, 0.0), 0.5));
  f[2] = NAN;
  EXPECT_FALSE(iso_curves(m, f, 0.5));
}
