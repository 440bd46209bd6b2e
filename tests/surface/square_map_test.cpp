#include <gtest/gtest.h>

#include <algorithm>

#include "fixtures.h"
#include "support/shapes.h"
#include "surface/harmonic.h"
#include "surface/square_map.h"

using namespace isoquad;

namespace {
// Four boundary vertices of a disk, a quarter turn apart, in the faces' counter-clockwise order.
std::array<int, 4> quarter_corners(const TriMesh& m) {
  auto loop = boundary_loops(m).at(0);
  std::reverse(loop.begin(), loop.end());  // boundary halfedges run clockwise
  size_t n = loop.size();
  return {loop[0], loop[n / 4], loop[n / 2], loop[3 * n / 4]};
}
}  // namespace

TEST(SquareMap, ADiskMapsOntoTheUnitSquareWithNoFlippedTriangle) {
  TriMesh m = test::makeDisk(32, 8);
  auto corners = quarter_corners(m);
  ASSERT_EQ(corner_order(m, corners), 1);
  auto map = map_to_square(m, corners);
  ASSERT_TRUE(map) << map.error;
  EXPECT_TRUE(map.value.flipped.empty()) << map.value.flipped.size() << " flipped";
  EXPECT_FALSE(map.value.reversed);
  const auto& uv = map.value.uv;
  EXPECT_LT((uv[corners[0]] - Eigen::Vector2d(0, 0)).norm(), 1e-12);
  EXPECT_LT((uv[corners[1]] - Eigen::Vector2d(1, 0)).norm(), 1e-12);
  EXPECT_LT((uv[corners[2]] - Eigen::Vector2d(1, 1)).norm(), 1e-12);
  EXPECT_LT((uv[corners[3]] - Eigen::Vector2d(0, 1)).norm(), 1e-12);
  for (auto v : m.vertices()) {
    const auto& p = uv[v.idx()];
    EXPECT_GE(p.minCoeff(), -1e-12);
    EXPECT_LE(p.maxCoeff(), 1 + 1e-12);
    if (m.is_boundary(v)) {
      EXPECT_LT(std::min({p.x(), p.y(), 1 - p.x(), 1 - p.y()}), 1e-12);
    }
  }
  // Bijective onto the square: the images tile it exactly.
  double area = 0;
  for (auto f : m.faces()) {
    auto c = face_corners(m, f);
    Eigen::Vector2d a = uv[c[1].idx()] - uv[c[0].idx()], b = uv[c[2].idx()] - uv[c[0].idx()];
    area += 0.5 * (a.x() * b.y() - a.y() * b.x());
  }
  EXPECT_NEAR(area, 1.0, 1e-12);
}

TEST(SquareMap, ClockwiseCornersGiveAMirroredMapThatIsStillChecked) {
  TriMesh m = test::makeDisk(32, 8);
  auto c = quarter_corners(m);
  std::array<int, 4> cw{c[0], c[3], c[2], c[1]};
  EXPECT_EQ(corner_order(m, cw), -1);
  auto map = map_to_square(m, cw);
  ASSERT_TRUE(map) << map.error;
  EXPECT_TRUE(map.value.reversed);
  EXPECT_TRUE(map.value.flipped.empty());
}

TEST(SquareMap, CornersOutOfOrderOrNotADiskAreErrors) {
  TriMesh m = test::makeDisk(32, 8);
  auto c = quarter_corners(m);
  EXPECT_FALSE(map_to_square(m, {c[0], c[2], c[1], c[3]}));
  int interior = -1;
  for (auto v : m.vertices())
    if (!m.is_boundary(v)) interior = v.idx();
  EXPECT_FALSE(map_to_square(m, {c[0], c[1], c[2], interior}));
  TriMesh cyl = test::makeCylinder(12, 4);
  auto r = map_to_square(cyl, {0, 1, 2, 3});
  EXPECT_FALSE(r);
  EXPECT_NE(r.error.find("not a disk"), std::string::npos) << r.error;
}

TEST(SquareMap, TriangleWithThreeVerticesOnOneSideIsReportedFlipped) {
  // A fan of 4 triangles around a centre (a square split into 4) with the corners chosen so
  // that one whole triangle lies on one side of the square: its image has zero area.
  TriMesh m;
  auto a = m.add_vertex(Vec3(0, 0, 0)), b = m.add_vertex(Vec3(1, 0, 0)), c = m.add_vertex(Vec3(1, 1, 0));
  auto d = m.add_vertex(Vec3(0, 1, 0)), e = m.add_vertex(Vec3(0.5, -0.2, 0));
  m.add_face(a, e, b);
  m.add_face(a, b, c);
  m.add_face(a, c, d);
  // Corners a, b, c, d: the ear a-e-b maps onto the side a-b with zero area.
  auto map = map_to_square(m, {a.idx(), b.idx(), c.idx(), d.idx()});
  ASSERT_TRUE(map) << map.error;
  EXPECT_EQ(map.value.flipped.size(), 1u);
}

TEST(SquareMap, ADiskMapsOntoTheCircle) {
  TriMesh m = test::makeDisk(32, 8);
  int start = boundary_loops(m)[0][0];
  auto map = map_to_circle(m, start);
  ASSERT_TRUE(map) << map.error;
  EXPECT_TRUE(map.value.flipped.empty());
  for (auto v : m.vertices())
    if (m.is_boundary(v)) {
      EXPECT_NEAR(map.value.uv[v.idx()].norm(), 1.0, 1e-12);
    }
  EXPECT_LT((map.value.uv[start] - Eigen::Vector2d(1, 0)).norm(), 1e-12);
}

TEST(SquareMap, ACylinderOpensAlongAGradientSeamIntoABijectiveSquareMap) {
  TriMesh m = test::makeCylinder(24, 8);
  int seed = test::vertices_at_height(m, 0.0).front();
  auto am = map_annulus(m, seed);
  ASSERT_TRUE(am) << am.error;
  const AnnulusMap& a = am.value;
  EXPECT_TRUE(a.map.flipped.empty()) << a.map.flipped.size();
  EXPECT_FALSE(a.map.reversed);
  const Patch& p = a.cut.patches.at(0);
  // x runs rim to rim: 0 on the seed's rim, 1 on the other (this cylinder is symmetric, so x = z / 2).
  for (auto v : p.mesh.vertices()) EXPECT_NEAR(a.map.uv[v.idx()].x(), p.mesh.point(v)[2] / 2, 1e-9);
  // The paper's variant agrees in x (u is exactly z / 2 here), and its y also sweeps [0, 1] once.
  EXPECT_TRUE(a.harmonic_map.flipped.empty()) << a.harmonic_map.flipped.size();
  for (auto v : p.mesh.vertices()) {
    EXPECT_NEAR(a.harmonic_map.uv[v.idx()].x(), p.mesh.point(v)[2] / 2, 1e-9);
    EXPECT_GE(a.harmonic_map.uv[v.idx()].y(), -1e-12);
    EXPECT_LE(a.harmonic_map.uv[v.idx()].y(), 1 + 1e-12);
  }
  EXPECT_FALSE(map_annulus(test::makeDisk(8, 2), 0));
  EXPECT_FALSE(map_annulus(m, -1));
  int interior = -1;
  for (auto v : m.vertices())
    if (!m.is_boundary(v)) interior = v.idx();
  EXPECT_FALSE(map_annulus(m, interior));
}

TEST(SquareMap, AnAnnulusSeedMayBeAPointOnARimEdge) {
  TriMesh m = test::makeCylinder(24, 8);
  OpenMesh::EdgeHandle rim_edge;
  for (auto e : m.edges())
    if (m.is_boundary(e) && std::abs(m.point(m.from_vertex_handle(m.halfedge_handle(e, 0)))[2]) < 1e-9) rim_edge = e;
  ASSERT_TRUE(rim_edge.is_valid());
  auto am = map_annulus(m, SurfacePoint::on_edge(rim_edge, 0.4));
  ASSERT_TRUE(am) << am.error;
  EXPECT_TRUE(am.value.map.flipped.empty());
  EXPECT_TRUE(am.value.harmonic_map.flipped.empty());
  EXPECT_TRUE(am.value.seam.points.front().is_edge());
  // The seam runs straight up from the seed point.
  Vec3 s = position(m, am.value.seam.points.front()), e = position(m, am.value.seam.points.back());
  EXPECT_NEAR(e[2] - s[2], 2.0, 1e-9);
  EXPECT_NEAR(length(m, am.value.seam), 2.0, 1e-9);
  OpenMesh::FaceHandle f(0);
  EXPECT_FALSE(map_annulus(m, SurfacePoint::in_face(f, {0.3, 0.3, 0.4})));
}
