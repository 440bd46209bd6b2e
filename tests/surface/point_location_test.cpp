#include <gtest/gtest.h>

#include <random>

#include "support/shapes.h"
#include "surface/harmonic.h"
#include "surface/cut.h"
#include "surface/point_location.h"
#include "surface/square_map.h"

using namespace isoquad;

namespace {
struct SquareFixture {
  TriMesh mesh = test::makeDisk(32, 8);
  std::vector<Eigen::Vector2d> uv;
  SquareFixture() {
    auto loop = boundary_loops(mesh).at(0);
    std::reverse(loop.begin(), loop.end());
    size_t n = loop.size();
    uv = map_to_square(mesh, {loop[0], loop[n / 4], loop[n / 2], loop[3 * n / 4]}).value.uv;
  }
};
}  // namespace

TEST(PointLocation, LocatedPointsMapBackToTheQuery) {
  SquareFixture s;
  UvLocator loc(s.mesh, s.uv);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    Eigen::Vector2d q(U(rng), U(rng));
    auto p = loc.locate(q);
    ASSERT_TRUE(p) << p.error;
    EXPECT_LT((loc.image(p.value) - q).norm(), 1e-12);
  }
  // Corners and vertices come back as vertices.
  auto corner = loc.locate(Eigen::Vector2d(1, 1));
  ASSERT_TRUE(corner);
  EXPECT_TRUE(corner.value.is_vertex());
}

TEST(PointLocation, OutsideTheDomainIsAnError) {
  SquareFixture s;
  UvLocator loc(s.mesh, s.uv);
  EXPECT_FALSE(loc.locate(Eigen::Vector2d(1.5, 0.5)));
  EXPECT_FALSE(loc.locate(Eigen::Vector2d(NAN, 0.5)));
  EXPECT_FALSE(loc.inverse_segment(Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(0.5, 1.2)));
}

TEST(PointLocation, PartialLineInverseMappingCrossesEveryUvEdgeOnTheSegment) {
  SquareFixture s;
  UvLocator loc(s.mesh, s.uv);
  Eigen::Vector2d a(0.1, 0.2), b(0.9, 0.7);
  auto c = loc.inverse_segment(a, b);
  ASSERT_TRUE(c) << c.error;
  const auto& pts = c.value.points;
  ASSERT_GT(pts.size(), 10u);
  EXPECT_EQ(first_broken_segment(s.mesh, c.value), -1);
  EXPECT_LT((loc.image(pts.front()) - a).norm(), 1e-12);
  EXPECT_LT((loc.image(pts.back()) - b).norm(), 1e-12);
  Eigen::Vector2d d = (b - a).normalized();
  double prev = -1;
  for (size_t i = 0; i < pts.size(); ++i) {
    Eigen::Vector2d q = loc.image(pts[i]) - a;
    EXPECT_LT(std::abs(q.x() * d.y() - q.y() * d.x()), 1e-12);  // on the segment's line
    double s_along = q.dot(d);
    EXPECT_GT(s_along, prev);                                    // in order
    prev = s_along;
    if (i > 0 && i + 1 < pts.size()) {
      EXPECT_FALSE(pts[i].is_face());  // interior points are crossings
    }
  }
  // A segment along the square's border follows the boundary.
  auto border = loc.inverse_segment(Eigen::Vector2d(0.2, 0.0), Eigen::Vector2d(0.8, 0.0));
  ASSERT_TRUE(border) << border.error;
  for (const SurfacePoint& p : border.value.points) {
    if (p.is_vertex()) {
      EXPECT_TRUE(s.mesh.is_boundary(OpenMesh::VertexHandle(p.index)));
    } else {
      EXPECT_TRUE(p.is_edge() && s.mesh.is_boundary(OpenMesh::EdgeHandle(p.index)));
    }
  }
}

TEST(PointLocation, ALineAcrossAnOpenedCylinderMapsBackToARimToRimCurveOnTheInput) {
  TriMesh m = test::makeCylinder(24, 8);
  int seed = -1;
  for (auto v : m.vertices())
    if (std::abs(m.point(v)[2]) < 1e-9) seed = v.idx();
  auto am = map_annulus(m, seed);
  ASSERT_TRUE(am) << am.error;
  const Patch& P = am.value.cut.patches[0];
  UvLocator loc(P.mesh, am.value.map.uv);
  auto line = loc.inverse_segment(Eigen::Vector2d(0.0, 0.37), Eigen::Vector2d(1.0, 0.37));
  ASSERT_TRUE(line) << line.error;
  SurfaceCurve on_input = to_original(m, am.value.cut, 0, line.value);
  EXPECT_EQ(first_broken_segment(m, on_input), -1);
  EXPECT_NEAR(position(m, on_input.points.front())[2], 0.0, 1e-9);
  EXPECT_NEAR(position(m, on_input.points.back())[2], 2.0, 1e-9);
  for (size_t i = 0; i < on_input.points.size(); ++i)
    EXPECT_LT((position(m, on_input.points[i]) - position(P.mesh, line.value.points[i])).norm(), 1e-12);
}

// A segment that ends a hair from a vertex, on one of its edges, coming in across the fan at
// any angle: the crossings of the edges round the vertex are closer together than the crossing
// tests resolve, and the curve stays connected (joined through the vertex).
TEST(PointLocation, ASegmentEndingAHairFromAVertexStaysConnected) {
  SquareFixture s;
  UvLocator loc(s.mesh, s.uv);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  int tried = 0;
  for (auto v : s.mesh.vertices()) {
    if (s.mesh.is_boundary(v)) continue;
    const Eigen::Vector2d c = s.uv[size_t(v.idx())];
    for (auto w : s.mesh.vv_range(v)) {
      const Eigen::Vector2d e = s.uv[size_t(w.idx())] - c;
      for (int k = 0; k < 4; ++k) {
        const Eigen::Vector2d b = c + std::pow(10.0, -10 + 5 * U(rng)) * e;
        const double turn = (U(rng) < 0.5 ? 1 : -1) * (0.35 + 2.4 * U(rng));  // 20 to 160 degrees off the edge
        const Eigen::Vector2d dir(std::cos(turn) * e.x() - std::sin(turn) * e.y(), std::sin(turn) * e.x() + std::cos(turn) * e.y());
        const Eigen::Vector2d a = b + (0.05 + 0.1 * U(rng)) * dir.normalized();
        if (!loc.locate(a)) continue;
        auto curve = loc.inverse_segment(a, b);
        ASSERT_TRUE(curve) << "vertex " << v.idx() << " edge to " << w.idx() << ": " << curve.error;
        EXPECT_EQ(first_broken_segment(s.mesh, curve.value), -1);
        EXPECT_LT((loc.image(curve.value.points.back()) - b).norm(), 1e-9);
        ++tried;
      }
    }
  }
  EXPECT_GT(tried, 100);
}
