#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fixtures.h"
#include "support/shapes.h"
#include "surface/cut.h"
#include "surface/harmonic.h"
#include "surface/iso_curves.h"
#include "surface/trace.h"

using namespace isoquad;

TEST(Cut, AnIsoLoopSplitsACylinderIntoTwoCylindersWithTheSameArea) {
  TriMesh m = test::makeCylinder(24, 8);
  auto f = test::cylinder_height_function(m);
  auto loop = iso_curves(m, f, 0.37).value;
  ASSERT_EQ(loop.size(), 1u);
  auto cut = cut_along(m, loop);
  ASSERT_TRUE(cut) << cut.error;
  ASSERT_EQ(cut.value.patches.size(), 2u);
  double area = 0;
  for (const Patch& p : cut.value.patches) {
    EXPECT_EQ(test::euler_characteristic(p.mesh), 0);
    EXPECT_EQ(boundary_loops(p.mesh).size(), 2u);
    area += test::total_area(p.mesh);
  }
  EXPECT_NEAR(area, test::total_area(m), 1e-9);
  // The lower patch lies below the loop, the upper above it.
  for (const Patch& p : cut.value.patches) {
    double zmin = 1e9, zmax = -1e9;
    for (auto v : p.mesh.vertices()) zmin = std::min(zmin, p.mesh.point(v)[2]), zmax = std::max(zmax, p.mesh.point(v)[2]);
    EXPECT_TRUE(std::abs(zmax - 0.74) < 1e-9 || std::abs(zmin - 0.74) < 1e-9);
  }
  // Every refined vertex sits where its origin on the input says.
  const RefinedMesh& r = cut.value.refined;
  for (auto v : r.mesh.vertices())
    EXPECT_LT((r.mesh.point(v) - position(m, r.vertex_origin[v.idx()])).norm(), 1e-12);
}

TEST(Cut, ASeamFromRimToRimOpensTheCylinderIntoADiskWithTwoCopiesOfTheSeam) {
  TriMesh m = test::makeCylinder(24, 8);
  auto f = test::cylinder_height_function(m);
  int seed = test::vertices_at_height(m, 0.0).front();
  auto seam = trace_gradient(m, f, SurfacePoint::at_vertex(OpenMesh::VertexHandle(seed))).value.curve;
  auto cut = cut_along(m, {seam});
  ASSERT_TRUE(cut) << cut.error;
  ASSERT_EQ(cut.value.patches.size(), 1u);
  const Patch& p = cut.value.patches[0];
  EXPECT_EQ(test::euler_characteristic(p.mesh), 1);
  EXPECT_EQ(boundary_loops(p.mesh).size(), 1u);
  int left = 0, right = 0;
  for (int s : p.cut_side) left += s == 1, right += s == -1;
  EXPECT_EQ(left, 9);  // 8 rows: 9 seam vertices on each side
  EXPECT_EQ(right, 9);
}

TEST(Cut, CurvesThroughFaceInteriorsAreInsertedByFaceAndEdgeSplits) {
  TriMesh m = test::makeDisk(16, 4);
  // A chord through face interiors: x = 0.05 is not on any vertex.
  std::vector<double> x = test::coordinate(m, 0);
  auto chord = iso_curves(m, x, 0.05).value;
  ASSERT_EQ(chord.size(), 1u);
  // Replace every other edge point by a face point between its neighbours, to exercise face splits.
  SurfaceCurve c = chord[0];
  SurfaceCurve mixed;
  for (size_t i = 0; i + 1 < c.points.size(); ++i) {
    mixed.points.push_back(c.points[i]);
    auto face = common_face(m, c.points[i], c.points[i + 1]);
    std::array<double, 3> a, b;
    barycentric_in_face(m, c.points[i], face, a);
    barycentric_in_face(m, c.points[i + 1], face, b);
    mixed.points.push_back(SurfacePoint::in_face(face, {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])}));
  }
  mixed.points.push_back(c.points.back());
  auto cut = cut_along(m, {mixed});
  ASSERT_TRUE(cut) << cut.error;
  ASSERT_EQ(cut.value.patches.size(), 2u);
  double area = 0;
  for (const Patch& p : cut.value.patches) {
    EXPECT_EQ(test::euler_characteristic(p.mesh), 1);
    area += test::total_area(p.mesh);
    // Each patch is on one side of the chord.
    double side = 0;
    for (auto v : p.mesh.vertices()) {
      double d = p.mesh.point(v)[0] - 0.05;
      if (std::abs(d) > 1e-9) {
        if (side == 0) side = d;
        EXPECT_GT(side * d, 0);
      }
    }
  }
  EXPECT_NEAR(area, test::total_area(m), 1e-9);
  // Mapping patch vertices back lands on the same 3D points.
  for (size_t pi = 0; pi < cut.value.patches.size(); ++pi)
    for (auto v : cut.value.patches[pi].mesh.vertices()) {
      SurfacePoint o = to_original(m, cut.value, int(pi), SurfacePoint::at_vertex(v));
      EXPECT_LT((position(m, o) - cut.value.patches[pi].mesh.point(v)).norm(), 1e-12);
    }
}

TEST(Cut, TwoCurvesMeetingAtACommonPointCutADiskIntoFour) {
  TriMesh m = test::makeDisk(16, 4);
  std::vector<double> x = test::coordinate(m, 0), y = test::coordinate(m, 1);
  auto cx = iso_curves(m, x, 0.0).value;  // through the centre vertex
  auto cy = iso_curves(m, y, 0.0).value;
  ASSERT_GE(cx.size(), 1u);
  ASSERT_GE(cy.size(), 1u);
  std::vector<SurfaceCurve> all = cx;
  all.insert(all.end(), cy.begin(), cy.end());
  auto cut = cut_along(m, all);
  ASSERT_TRUE(cut) << cut.error;
  EXPECT_EQ(cut.value.patches.size(), 4u);
}

TEST(Cut, BrokenOrCrossingCurvesAreErrors) {
  TriMesh m = test::makeDisk(16, 4);
  OpenMesh::VertexHandle left, right;
  for (auto v : m.vertices()) {
    if (!left.is_valid() || m.point(v)[0] < m.point(left)[0]) left = v;
    if (!right.is_valid() || m.point(v)[0] > m.point(right)[0]) right = v;
  }
  SurfaceCurve broken;
  broken.points = {SurfacePoint::at_vertex(left), SurfacePoint::at_vertex(right)};
  auto r = cut_along(m, {broken});
  EXPECT_FALSE(r);
  EXPECT_NE(r.error.find("share no face"), std::string::npos) << r.error;
  // Two diagonals of one face's interior that cross without a shared point.
  OpenMesh::FaceHandle f(20);
  SurfaceCurve a, b;
  a.points = {SurfacePoint::in_face(f, {0.6, 0.2, 0.2}), SurfacePoint::in_face(f, {0.2, 0.2, 0.6})};
  b.points = {SurfacePoint::in_face(f, {0.2, 0.6, 0.2}), SurfacePoint::in_face(f, {0.4, 0.1, 0.5})};
  auto x = cut_along(m, {a, b});
  EXPECT_FALSE(x);
  EXPECT_NE(x.error.find("cross"), std::string::npos) << x.error;
  SurfaceCurve invalid;
  invalid.points = {SurfacePoint::on_edge(OpenMesh::EdgeHandle(0), 2.0)};
  EXPECT_FALSE(cut_along(m, {invalid}));
}

TEST(Cut, ALoopOfMeshEdgesCutsWithoutNewVertices) {
  TriMesh m = test::makeCylinder(24, 8);
  auto row = test::vertices_at_height(m, 1.0);
  // Order the row around the axis so that consecutive vertices share an edge.
  std::sort(row.begin(), row.end(), [&](int a, int b) {
    Vec3 pa = m.point(OpenMesh::VertexHandle(a)), pb = m.point(OpenMesh::VertexHandle(b));
    return std::atan2(pa[1], pa[0]) < std::atan2(pb[1], pb[0]);
  });
  auto cut = cut_along(m, {curve_from_vertices(row, true)});
  ASSERT_TRUE(cut) << cut.error;
  EXPECT_EQ(cut.value.refined.mesh.n_vertices(), m.n_vertices());
  EXPECT_EQ(cut.value.refined.mesh.n_faces(), m.n_faces());
  ASSERT_EQ(cut.value.patches.size(), 2u);
  EXPECT_EQ(cut.value.patches[0].mesh.n_vertices() + cut.value.patches[1].mesh.n_vertices(), m.n_vertices() + 24);
}

TEST(Cut, AMeshWithDeletedElementsIsRejected) {
  TriMesh m = test::makeCylinder(12, 4);
  m.delete_face(OpenMesh::FaceHandle(3), true);
  auto r = cut_along(m, {curve_from_vertices({0, 1}, false)});
  EXPECT_FALSE(r);
  EXPECT_NE(r.error.find("garbage_collection"), std::string::npos) << r.error;
}
