#include <gtest/gtest.h>

#include "fixtures.h"
#include "support/shapes.h"
#include "surface/curve_intersection.h"
#include "surface/cut.h"
#include "surface/harmonic.h"
#include "surface/iso_curves.h"
#include "surface/trace.h"

using namespace isoquad;

TEST(CurveIntersection, IsoLinesOfXAndYCrossOnce) {
  TriMesh m = test::makeDisk(32, 8);
  std::vector<double> x = test::coordinate(m, 0), y = test::coordinate(m, 1);
  auto cx = iso_curves(m, x, 0.11).value;
  auto cy = iso_curves(m, y, 0.23).value;
  ASSERT_EQ(cx.size(), 1u);
  ASSERT_EQ(cy.size(), 1u);
  auto hits = intersect_curves(m, cx[0], cy[0]);
  ASSERT_EQ(hits.size(), 1u);
  Vec3 p = position(m, hits[0].point);
  EXPECT_NEAR(p[0], 0.11, 1e-12);
  EXPECT_NEAR(p[1], 0.23, 1e-12);
  // The parameters locate the point on both curves.
  size_t ia = size_t(hits[0].param_a), ib = size_t(hits[0].param_b);
  ASSERT_LT(ia + 1, cx[0].points.size());
  ASSERT_LT(ib + 1, cy[0].points.size());
}

TEST(CurveIntersection, ASeamMeetsAnIsoLoopOnceAndParallelLoopsNever) {
  TriMesh m = test::makeCylinder(24, 8);
  auto u = test::cylinder_height_function(m);
  auto loop = iso_curves(m, u, 0.41).value.at(0);
  auto other = iso_curves(m, u, 0.66).value.at(0);
  int seed = test::vertices_at_height(m, 0.0).front();
  auto seam = trace_gradient(m, u, SurfacePoint::at_vertex(OpenMesh::VertexHandle(seed))).value.curve;
  auto hits = intersect_curves(m, seam, loop);
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_NEAR(position(m, hits[0].point)[2], 0.82, 1e-9);
  EXPECT_TRUE(intersect_curves(m, loop, other).empty());
}

TEST(CurveIntersection, OverlappingCurvesReportTheOverlapEnds) {
  TriMesh m = test::makeCylinder(24, 8);
  auto u = test::cylinder_height_function(m);
  int seed = test::vertices_at_height(m, 0.0).front();
  auto seam = trace_gradient(m, u, SurfacePoint::at_vertex(OpenMesh::VertexHandle(seed))).value.curve;
  SurfaceCurve part;
  part.points.assign(seam.points.begin() + 2, seam.points.begin() + 5);
  auto hits = intersect_curves(m, seam, part);
  EXPECT_EQ(hits.size(), 3u);  // the three shared vertices
}

TEST(CurveIntersection, CrossingCurvesCutTogetherOnceTheirCrossingsAreInserted) {
  TriMesh m = test::makeDisk(32, 8);
  std::vector<double> x = test::coordinate(m, 0), y = test::coordinate(m, 1);
  SurfaceCurve cx = iso_curves(m, x, 0.11).value.at(0), cy = iso_curves(m, y, 0.23).value.at(0);
  EXPECT_FALSE(cut_along(m, {cx, cy}));  // they cross inside a face
  auto [a, b] = with_crossings(m, cx, cy);
  EXPECT_EQ(a.points.size(), cx.points.size() + 1);
  EXPECT_EQ(b.points.size(), cy.points.size() + 1);
  EXPECT_EQ(first_broken_segment(m, a), -1);
  EXPECT_EQ(first_broken_segment(m, b), -1);
  auto cut = cut_along(m, {a, b});
  ASSERT_TRUE(cut) << cut.error;
  EXPECT_EQ(cut.value.patches.size(), 4u);
}
