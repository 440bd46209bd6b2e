#include <gtest/gtest.h>

#include "fixtures.h"
#include "support/shapes.h"
#include "surface/harmonic.h"
#include "surface/trace.h"

using namespace isoquad;

TEST(Trace, GradientOfALinearFunctionIsAStraightLineToTheBoundary) {
  TriMesh m = test::makeDisk(32, 8);
  std::vector<double> x = test::coordinate(m, 0);
  // Start inside a face near (-0.5, 0.1).
  OpenMesh::FaceHandle start_face;
  std::array<double, 3> b{};
  for (auto f : m.faces()) {
    auto c = face_corners(m, f);
    Vec3 centroid = (m.point(c[0]) + m.point(c[1]) + m.point(c[2])) / 3.0;
    if ((centroid - Vec3(-0.5, 0.1, 0)).norm() < 0.08) {
      start_face = f;
      b = {1.0 / 3, 1.0 / 3, 1.0 / 3};
      break;
    }
  }
  ASSERT_TRUE(start_face.is_valid());
  SurfacePoint start = SurfacePoint::in_face(start_face, b);
  double y0 = position(m, start)[1];
  auto t = trace_gradient(m, x, start);
  ASSERT_TRUE(t) << t.error;
  EXPECT_EQ(t.value.stop, TraceStop::Boundary);
  EXPECT_EQ(first_broken_segment(m, t.value.curve), -1);
  for (const SurfacePoint& p : t.value.curve.points) EXPECT_NEAR(position(m, p)[1], y0, 1e-9);
  Vec3 end = position(m, t.value.curve.points.back());
  EXPECT_GT(end[0], 0.9);
  // Every step increases x.
  for (size_t i = 1; i < t.value.curve.points.size(); ++i)
    EXPECT_GT(interpolate(m, x, t.value.curve.points[i]), interpolate(m, x, t.value.curve.points[i - 1]));
}

TEST(Trace, FromARimVertexTheHarmonicGradientReachesTheOtherRim) {
  TriMesh m = test::makeCylinder(24, 8);
  auto u = harmonic_function(m, test::vertices_at_height(m, 0.0), test::vertices_at_height(m, 2.0));
  ASSERT_TRUE(u) << u.error;
  int seed = test::vertices_at_height(m, 0.0).front();
  auto t = trace_gradient(m, u.value, SurfacePoint::at_vertex(OpenMesh::VertexHandle(seed)));
  ASSERT_TRUE(t) << t.error;
  EXPECT_EQ(t.value.stop, TraceStop::Boundary);
  EXPECT_NEAR(interpolate(m, u.value, t.value.curve.points.back()), 1.0, 1e-12);
  EXPECT_NEAR(length(m, t.value.curve), 2.0, 1e-9);  // straight up the generator line
}

TEST(Trace, StopsAtTheTargetValueAndDescendsWhenAsked) {
  TriMesh m = test::makeCylinder(24, 8);
  auto u = harmonic_function(m, test::vertices_at_height(m, 0.0), test::vertices_at_height(m, 2.0));
  ASSERT_TRUE(u);
  TraceOptions o;
  o.target = 0.5;
  int seed = test::vertices_at_height(m, 0.0).front();
  auto up = trace_gradient(m, u.value, SurfacePoint::at_vertex(OpenMesh::VertexHandle(seed)), o);
  ASSERT_TRUE(up);
  EXPECT_EQ(up.value.stop, TraceStop::Target);
  EXPECT_NEAR(position(m, up.value.curve.points.back())[2], 1.0, 1e-9);
  TraceOptions d;
  d.descend = true;
  auto down = trace_gradient(m, u.value, up.value.curve.points.back(), d);
  ASSERT_TRUE(down);
  EXPECT_EQ(down.value.stop, TraceStop::Boundary);
  EXPECT_NEAR(position(m, down.value.curve.points.back())[2], 0.0, 1e-9);
}

TEST(Trace, AFaceFieldIsFollowedAndBadInputIsAnError) {
  TriMesh m = test::makeDisk(32, 8);
  std::vector<Vec3> field(m.n_faces(), Vec3(0, 1, 0));
  OpenMesh::FaceHandle f(m.n_faces() / 2);
  auto t = trace_field(m, field, SurfacePoint::in_face(f, {0.3, 0.3, 0.4}));
  ASSERT_TRUE(t) << t.error;
  EXPECT_EQ(t.value.stop, TraceStop::Boundary);
  double x0 = position(m, t.value.curve.points.front())[0];
  for (const SurfacePoint& p : t.value.curve.points) EXPECT_NEAR(position(m, p)[0], x0, 1e-9);
  EXPECT_FALSE(trace_field(m, std::vector<Vec3>(3), SurfacePoint::in_face(f, {0.3, 0.3, 0.4})));
  EXPECT_FALSE(trace_gradient(m, std::vector<double>(m.n_vertices(), 0.0), SurfacePoint::at_vertex(OpenMesh::VertexHandle(99999))));
  // A constant function has no gradient: the trace stops at once.
  auto flat = trace_gradient(m, std::vector<double>(m.n_vertices(), 1.0), SurfacePoint::in_face(f, {0.3, 0.3, 0.4}));
  ASSERT_TRUE(flat);
  EXPECT_EQ(flat.value.stop, TraceStop::Critical);
}
