// Arcs across an annulus between given nodes (partial line inverse mapping of straight
// segments in the opened annulus): a straight cylinder and one with a twisted triangulation,
// nodes at the seam, arcs crossing the seam, points straight across, bad node counts.
#include <gtest/gtest.h>

#include <cmath>

#include "decompose/cuboid/annulus_arcs.h"
#include "decompose/cuboid/loop_nodes.h"
#include "support/shapes.h"
#include "surface/harmonic.h"

namespace isoquad {
namespace {

Vec3 dir(double deg) { return Vec3(std::cos(deg * M_PI / 180), std::sin(deg * M_PI / 180), 0); }

double angleDeg(const Vec3& p) { return std::atan2(p[1], p[0]) * 180 / M_PI; }

struct Rims {
  std::vector<int> bottom, top;  // z = 0 and z = 2
};

Rims rims(const TriMesh& m) {
  auto loops = boundary_loops(m);
  Rims r;
  for (auto& l : loops) (m.point(OpenMesh::VertexHandle(l[0]))[2] < 1 ? r.bottom : r.top) = l;
  return r;
}

std::vector<SurfacePoint> nodes(const TriMesh& m, const std::vector<int>& loop, const std::vector<double>& degs) {
  std::vector<Vec3> d;
  for (double a : degs) d.push_back(dir(a));
  auto n = loopNodesFromDirections(m, loop, d, "rim");
  EXPECT_TRUE(n) << n.error;
  return n.value;
}

// Smallest distance between the polylines' vertices of two different arcs.
double gap(const TriMesh& m, const AnnulusArcs& a) {
  double best = 1e300;
  for (size_t i = 0; i < a.arcs.size(); ++i)
    for (size_t j = i + 1; j < a.arcs.size(); ++j)
      for (const Vec3& p : positions(m, a.arcs[i]))
        for (const Vec3& q : positions(m, a.arcs[j])) best = std::min(best, (p - q).norm());
  return best;
}

// Arc i, on a cylinder of height 2, turns linearly from start + 90 i degrees by `turn` degrees (within tol).
void expectHelices(const TriMesh& m, const AnnulusArcs& a, double start, double turn, double tol) {
  for (size_t i = 0; i < a.arcs.size(); ++i)
    for (const Vec3& p : positions(m, a.arcs[i])) {
      const double want = start + 90.0 * double(i) + turn * p[2] / 2.0;
      EXPECT_NEAR(std::remainder(angleDeg(p) - want, 360.0), 0.0, tol) << "arc " << i << " at z " << p[2];
    }
}

void expectEndsAt(const TriMesh& m, const AnnulusArcs& a, const std::vector<SurfacePoint>& near,
                  const std::vector<SurfacePoint>& far) {
  ASSERT_EQ(a.arcs.size(), near.size());
  for (size_t i = 0; i < near.size(); ++i) {
    EXPECT_EQ(first_broken_segment(m, a.arcs[i]), -1) << "arc " << i;
    EXPECT_TRUE(same_point(m, a.arcs[i].points.front(), near[i])) << "arc " << i;
    EXPECT_TRUE(same_point(m, a.arcs[i].points.back(), far[a.partner[i]])) << "arc " << i;
  }
}

TEST(AnnulusArcs, StraightCylinderArcsRunLinearlyInAngle) {
  TriMesh m = test::makeCylinder(32, 10);
  Rims r = rims(m);
  auto near = nodes(m, r.bottom, {0, 90, 180, 270});
  auto far = nodes(m, r.top, {20, 110, 200, 290});
  auto a = annulusArcs(m, near, far);
  ASSERT_TRUE(a) << a.error;
  EXPECT_EQ(a.value.partner, (std::vector<int>{0, 1, 2, 3}));
  expectEndsAt(m, a.value, near, far);
  EXPECT_GT(gap(m, a.value), 0.5);
  // On a uniform cylinder the square map is close to (height, angle): the arcs are helices.
  expectHelices(m, a.value, 0.0, 20.0, 2.0);
}

TEST(AnnulusArcs, SeamNodeTakesTheCopyOfLeastTwist) {
  // The seam starts at near node 0; its partner lies 30° clockwise, across the seam line.
  TriMesh m = test::makeCylinder(32, 10);
  Rims r = rims(m);
  auto near = nodes(m, r.bottom, {0, 90, 180, 270});
  auto far = nodes(m, r.top, {-30, 60, 150, 240});
  AnnulusArcsOptions o;
  o.seed = 0;
  auto a = annulusArcs(m, near, far, o);
  ASSERT_TRUE(a) << a.error;
  EXPECT_EQ(a.value.partner, (std::vector<int>{0, 1, 2, 3}));
  expectEndsAt(m, a.value, near, far);
  for (const Vec3& p : positions(m, a.value.arcs[0])) {
    EXPECT_LE(angleDeg(p), 1e-6);  // goes clockwise from 0 to -30, never the long way round
    EXPECT_GE(angleDeg(p), -31.0);
  }
}

TEST(AnnulusArcs, TwistedCylinderPairsWithLeastTwistAndFollowsTheGeometry) {
  // The triangulation twisted by 50° per unit height (100° over the tube; the surface is still
  // the round cylinder), the far nodes 35° on from their partners and listed in another order.
  // Least twist pairs near 0 with far 2 (+35°, not -55°); the arcs are helices of the
  // geometry, whatever the triangulation's twist.
  TriMesh m = test::makeCylinder(32, 12);
  for (auto v : m.vertices()) {
    Vec3 p = m.point(v);
    const double t = 50 * M_PI / 180 * p[2];
    m.set_point(v, Vec3(std::cos(t) * p[0] - std::sin(t) * p[1], std::sin(t) * p[0] + std::cos(t) * p[1], p[2]));
  }
  Rims r = rims(m);
  auto near = nodes(m, r.bottom, {10, 100, 190, 280});
  auto far = nodes(m, r.top, {225, 315, 45, 135});
  auto a = annulusArcs(m, near, far);
  ASSERT_TRUE(a) << a.error;
  EXPECT_EQ(a.value.partner, (std::vector<int>{2, 3, 0, 1}));
  expectEndsAt(m, a.value, near, far);
  EXPECT_GT(gap(m, a.value), 0.5);
  expectHelices(m, a.value, 10.0, 35.0, 3.0);
}

TEST(AnnulusArcs, ArcsCrossTheSeamWhereTheirTwistTakesThem) {
  // Near nodes 0 and 1 only 20° apart, all arcs turning 30° clockwise: opened at near node 0,
  // the arc from near node 1 (at 20°, to -10°) crosses the seam line; it is pulled back in two
  // pieces joined at the seam, and every arc still follows its helix.
  TriMesh m = test::makeCylinder(36, 10);
  Rims r = rims(m);
  auto near = nodes(m, r.bottom, {0, 20, 180, 200});
  auto far = nodes(m, r.top, {-30, -10, 150, 170});
  for (int seed : {0, 1, 2, 3, -1}) {
    AnnulusArcsOptions o;
    o.seed = seed;
    auto a = annulusArcs(m, near, far, o);
    ASSERT_TRUE(a) << "seed " << seed << ": " << a.error;
    EXPECT_EQ(a.value.partner, (std::vector<int>{0, 1, 2, 3})) << "seed " << seed;
    expectEndsAt(m, a.value, near, far);
    EXPECT_GT(gap(m, a.value), 0.1) << "seed " << seed;
    const double start[4] = {0, 20, 180, 200};
    for (size_t i = 0; i < 4; ++i)
      for (const Vec3& p : positions(m, a.value.arcs[i])) {
        const double want = start[i] - 30.0 * p[2] / 2.0;
        EXPECT_NEAR(std::remainder(angleDeg(p) - want, 360.0), 0.0, 3.0) << "seed " << seed << " arc " << i << " z " << p[2];
      }
  }
}

TEST(AnnulusArcs, PairingTakesTheLeastTotalTwistInTheCover) {
  // Every far node 80° on from a near node (nodes 90° apart): turning -10° to the previous far
  // node twists less than +80°, so near i pairs with far i - 1, the cyclic order kept.
  TriMesh m = test::makeCylinder(36, 10);
  Rims r = rims(m);
  auto near = nodes(m, r.bottom, {0, 90, 180, 270});
  auto far = nodes(m, r.top, {80, 170, 260, 350});
  auto a = annulusArcs(m, near, far);
  ASSERT_TRUE(a) << a.error;
  EXPECT_EQ(a.value.partner, (std::vector<int>{3, 0, 1, 2}));
  expectEndsAt(m, a.value, near, far);
  EXPECT_GT(gap(m, a.value), 0.3);
  expectHelices(m, a.value, 0.0, -10.0, 3.0);
}

TEST(AnnulusArcs, PairInOrderKeepsTheGivenPairingAgainstTheLeastTwist) {
  // As above, but far i must pair with near i (an instance replaying the reference): the arcs
  // turn +80° instead of -10°; far nodes out of the near nodes' cyclic order are refused by name.
  TriMesh m = test::makeCylinder(36, 10);
  Rims r = rims(m);
  auto near = nodes(m, r.bottom, {0, 90, 180, 270});
  auto far = nodes(m, r.top, {80, 170, 260, 350});
  AnnulusArcsOptions o;
  o.pair_in_order = true;
  auto a = annulusArcs(m, near, far, o);
  ASSERT_TRUE(a) << a.error;
  EXPECT_EQ(a.value.partner, (std::vector<int>{0, 1, 2, 3}));
  expectEndsAt(m, a.value, near, far);
  EXPECT_GT(gap(m, a.value), 0.3);
  expectHelices(m, a.value, 0.0, 80.0, 4.0);
  auto swapped = far;
  std::swap(swapped[1], swapped[2]);
  auto b = annulusArcs(m, near, swapped, o);
  ASSERT_FALSE(b);
  EXPECT_NE(b.error.find("not in the near nodes' order"), std::string::npos) << b.error;
}

TEST(AnnulusArcs, OppositeRimPointsSitStraightAcross) {
  // On a round cylinder the square map is (height, angle): the point straight across a node
  // is at its angle on the other rim, in the nodes' order, never two at one place.
  TriMesh m = test::makeCylinder(32, 10);
  Rims r = rims(m);
  const std::vector<double> degs{5, 60, 95, 200, 300};
  auto near = nodes(m, r.bottom, degs);
  auto far = oppositeRimPoints(m, near);
  ASSERT_TRUE(far) << far.error;
  ASSERT_EQ(far.value.size(), near.size());
  for (size_t i = 0; i < near.size(); ++i) {
    const Vec3 p = position(m, far.value[i]);
    EXPECT_NEAR(p[2], 2.0, 1e-9) << "point " << i;
    EXPECT_NEAR(std::remainder(angleDeg(p) - degs[i], 360.0), 0.0, 2.0) << "point " << i;
  }
  auto arcs = annulusArcs(m, near, far.value);
  ASSERT_TRUE(arcs) << arcs.error;
  EXPECT_EQ(arcs.value.partner, (std::vector<int>{0, 1, 2, 3, 4}));
  // A point that is not on a rim is refused.
  OpenMesh::VertexHandle middle;
  for (auto v : m.vertices())
    if (std::abs(m.point(v)[2] - 1.0) < 0.15) middle = v;
  ASSERT_TRUE(middle.is_valid());
  auto off = oppositeRimPoints(m, {SurfacePoint::at_vertex(middle)});
  EXPECT_FALSE(off);
}

TEST(AnnulusArcs, RefusesUnequalCountsAndNodesOffTheRims) {
  TriMesh m = test::makeCylinder(24, 6);
  Rims r = rims(m);
  auto near = nodes(m, r.bottom, {0, 90, 180, 270});
  auto far = nodes(m, r.top, {0, 120, 240});
  auto a = annulusArcs(m, near, far);
  ASSERT_FALSE(a);
  EXPECT_NE(a.error.find("equal"), std::string::npos) << a.error;
  // Both node sets on the same rim.
  auto b = annulusArcs(m, near, nodes(m, r.bottom, {45, 135, 225, 315}));
  ASSERT_FALSE(b);
  EXPECT_NE(b.error.find("far node 0 is not on the rim opposite"), std::string::npos) << b.error;
}

}  // namespace
}  // namespace isoquad
