#include <gtest/gtest.h>

#include "support/shapes.h"
#include "surface/surface_point.h"

using namespace isoquad;

TEST(SurfacePoint, PositionsOfVertexEdgeAndFacePoints) {
  TriMesh m = test::makeDisk(8, 2);
  OpenMesh::FaceHandle f(0);
  auto c = face_corners(m, f);
  EXPECT_EQ((position(m, SurfacePoint::at_vertex(c[1])) - m.point(c[1])).norm(), 0.0);
  auto p = SurfacePoint::in_face(f, {0.2, 0.3, 0.5});
  Vec3 expect = 0.2 * m.point(c[0]) + 0.3 * m.point(c[1]) + 0.5 * m.point(c[2]);
  EXPECT_LT((position(m, p) - expect).norm(), 1e-12);
  OpenMesh::EdgeHandle e(3);
  auto h = m.halfedge_handle(e, 0);
  Vec3 mid = 0.25 * m.point(m.from_vertex_handle(h)) + 0.75 * m.point(m.to_vertex_handle(h));
  EXPECT_LT((position(m, SurfacePoint::on_edge(e, 0.75)) - mid).norm(), 1e-12);
}

TEST(SurfacePoint, BarycentricsOnAFaceEdgeBecomeAnEdgePointAtTheSamePlace) {
  TriMesh m = test::makeDisk(8, 2);
  for (auto f : m.faces()) {
    for (int zero = 0; zero < 3; ++zero) {
      std::array<double, 3> b{0.3, 0.3, 0.3};
      b[zero] = 0.0;
      b[(zero + 1) % 3] = 0.7;
      SurfacePoint p = from_barycentric(m, f, b);
      ASSERT_TRUE(p.is_edge());
      auto c = face_corners(m, f);
      Vec3 expect = (b[0] * m.point(c[0]) + b[1] * m.point(c[1]) + b[2] * m.point(c[2])) / (b[0] + b[1] + b[2]);
      EXPECT_LT((position(m, p) - expect).norm(), 1e-12);
      std::array<double, 3> back;
      ASSERT_TRUE(barycentric_in_face(m, p, f, back));
      EXPECT_NEAR(back[zero], 0.0, 1e-12);
    }
  }
}

TEST(SurfacePoint, CanonicalSnapsNearlyVertexPointsAndCommonFaceFindsTheSharedFace) {
  TriMesh m = test::makeDisk(8, 2);
  OpenMesh::EdgeHandle e(5);
  SurfacePoint near_end = canonical(m, SurfacePoint::on_edge(e, 1.0 - 1e-12));
  ASSERT_TRUE(near_end.is_vertex());
  EXPECT_EQ(near_end.index, m.to_vertex_handle(m.halfedge_handle(e, 0)).idx());
  SurfacePoint a = SurfacePoint::on_edge(e, 0.5);
  OpenMesh::FaceHandle f = m.face_handle(m.halfedge_handle(e, 0));
  if (!f.is_valid()) f = m.face_handle(m.halfedge_handle(e, 1));
  SurfacePoint b = SurfacePoint::in_face(f, {0.4, 0.3, 0.3});
  EXPECT_EQ(common_face(m, a, b), f);
  EXPECT_TRUE(same_point(m, SurfacePoint::in_face(f, {1, 0, 0}), SurfacePoint::at_vertex(face_corners(m, f)[0])));
}

TEST(SurfacePoint, InvalidPointsAreRejectedAndBrokenCurvesFound) {
  TriMesh m = test::makeDisk(8, 3);
  EXPECT_FALSE(is_valid(m, SurfacePoint::at_vertex(OpenMesh::VertexHandle(100000))));
  EXPECT_FALSE(is_valid(m, SurfacePoint::on_edge(OpenMesh::EdgeHandle(0), 1.5)));
  EXPECT_FALSE(is_valid(m, SurfacePoint::in_face(OpenMesh::FaceHandle(0), {0.5, 0.5, 0.5})));
  // Two vertices on opposite sides of the disk share no face.
  OpenMesh::VertexHandle left, right;
  for (auto v : m.vertices()) {
    if (!left.is_valid() || m.point(v)[0] < m.point(left)[0]) left = v;
    if (!right.is_valid() || m.point(v)[0] > m.point(right)[0]) right = v;
  }
  SurfaceCurve c;
  c.points = {SurfacePoint::at_vertex(left), SurfacePoint::at_vertex(right)};
  EXPECT_EQ(first_broken_segment(m, c), 0);
}
