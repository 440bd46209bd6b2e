// Nodes at recorded world directions around a loop: recorded on a reference loop, replayed on
// moved, stretched and tilted copies; refused on a loop that is not star-shaped.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "decompose/cuboid/loop_nodes.h"

namespace isoquad {
namespace {

// A fan of triangles from an extra centre vertex over the closed polygon `ring`: the polygon's
// vertices 0..n-1 form the mesh's boundary loop, in this order.
TriMesh fan(const std::vector<Vec3>& ring) {
  TriMesh m;
  std::vector<TriMesh::VertexHandle> v;
  for (auto& p : ring) v.push_back(m.add_vertex(p));
  Vec3 c(0, 0, 0);
  for (auto& p : ring) c += p / double(ring.size());
  auto centre = m.add_vertex(c);
  for (size_t i = 0; i < v.size(); ++i) m.add_face(centre, v[i], v[(i + 1) % v.size()]);
  return m;
}

std::vector<Vec3> circle(int n, const std::function<Vec3(Vec3)>& move) {
  std::vector<Vec3> out;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * (i + 0.3) / n;  // no vertex exactly on an axis
    out.push_back(move(Vec3(std::cos(a), std::sin(a), 0)));
  }
  return out;
}

std::vector<int> iota(size_t n) {
  std::vector<int> l(n);
  for (size_t i = 0; i < n; ++i) l[i] = int(i);
  return l;
}

// Distance from p to the closed polygon through `ring`.
double toPolygon(const std::vector<Vec3>& ring, const Vec3& p) {
  double best = 1e300;
  for (size_t i = 0; i < ring.size(); ++i) {
    Vec3 a = ring[i], b = ring[(i + 1) % ring.size()];
    double t = std::clamp((p - a).dot(b - a) / (b - a).sqrnorm(), 0.0, 1.0);
    best = std::min(best, (a + (b - a) * t - p).norm());
  }
  return best;
}

TEST(LoopNodes, FrameOfACircleIsItsCentreAndAxis) {
  TriMesh m = fan(circle(32, [](Vec3 p) { return p + Vec3(1, 2, 3); }));
  auto f = loopFrame(m, iota(32), "test loop");
  ASSERT_TRUE(f) << f.error;
  EXPECT_NEAR((f.value.centroid - Vec3(1, 2, 3)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(f.value.normal[2], 1.0, 1e-12);  // counter-clockwise seen from +z
  auto rev = iota(32);
  std::reverse(rev.begin(), rev.end());
  auto g = loopFrame(m, rev, "reversed");
  ASSERT_TRUE(g) << g.error;
  EXPECT_NEAR(g.value.normal[2], -1.0, 1e-12);
  auto axes = loopAxisDirections(f.value);
  ASSERT_EQ(axes.size(), 4u);
  EXPECT_NEAR((axes[0] - Vec3(1, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((axes[1] - Vec3(0, 1, 0)).norm(), 0.0, 1e-12);
}

TEST(LoopNodes, DirectionsReplayOnAMovedStretchedTiltedLoop) {
  const std::vector<Vec3> ref = circle(40, [](Vec3 p) { return p; });
  TriMesh m = fan(ref);
  auto f = loopFrame(m, iota(40), "ref");
  ASSERT_TRUE(f) << f.error;
  std::vector<Vec3> dirs;
  for (double deg : {10.0, 95.0, 200.0, 333.0}) {
    auto d = loopDirection(f.value, Vec3(std::cos(deg * M_PI / 180), std::sin(deg * M_PI / 180), 0.4), "ref");
    ASSERT_TRUE(d) << d.error;
    dirs.push_back(d.value);
  }
  // On the reference itself: the nodes sit on the loop at those angles.
  auto same = loopNodesFromDirections(m, iota(40), dirs, "ref");
  ASSERT_TRUE(same) << same.error;
  for (size_t k = 0; k < dirs.size(); ++k) {
    EXPECT_TRUE(same.value[k].is_edge());  // on an edge, not snapped to a vertex
    Vec3 p = position(m, same.value[k]);
    EXPECT_NEAR((p.normalized() - dirs[k]).norm(), 0.0, 1e-12);
  }
  // Shifted, stretched along x, rotated about its own axis and tilted by 20° about x.
  const double tilt = 20 * M_PI / 180, spin = 7 * M_PI / 180;
  auto move = [&](Vec3 p) {
    Vec3 q(std::cos(spin) * p[0] - std::sin(spin) * p[1], std::sin(spin) * p[0] + std::cos(spin) * p[1], p[2]);
    q[0] *= 1.6;
    q = Vec3(q[0], std::cos(tilt) * q[1] - std::sin(tilt) * q[2], std::sin(tilt) * q[1] + std::cos(tilt) * q[2]);
    return q + Vec3(5, -2, 1);
  };
  const std::vector<Vec3> inst = circle(40, move);
  TriMesh mi = fan(inst);
  auto fi = loopFrame(mi, iota(40), "inst");
  ASSERT_TRUE(fi) << fi.error;
  EXPECT_NEAR((fi.value.centroid - Vec3(5, -2, 1)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(fi.value.normal.dot(Vec3(0, -std::sin(tilt), std::cos(tilt))), 1.0, 1e-9);
  auto nodes = loopNodesFromDirections(mi, iota(40), dirs, "inst");
  ASSERT_TRUE(nodes) << nodes.error;
  for (size_t k = 0; k < dirs.size(); ++k) {
    const Vec3 p = position(mi, nodes.value[k]);
    EXPECT_LT(toPolygon(inst, p), 1e-12);
    // The node is on the ray of the recorded direction projected into the tilted plane.
    Vec3 want = dirs[k] - fi.value.normal * dirs[k].dot(fi.value.normal);
    EXPECT_NEAR(((p - fi.value.centroid).normalized() - want.normalized()).norm(), 0.0, 1e-9) << "node " << k;
  }
}

TEST(LoopNodes, RefusesALoopThatIsNotStarShaped) {
  // A "C": the outer arc counter-clockwise, then back along an inner arc: the angle turns back.
  std::vector<Vec3> ring;
  for (int i = 0; i <= 20; ++i) {
    double a = 0.2 + (2 * M_PI - 0.4) * i / 20.0;
    ring.push_back(Vec3(std::cos(a), std::sin(a), 0) + Vec3(0.5, 0, 0));
  }
  for (int i = 20; i >= 0; --i) {
    double a = 0.2 + (2 * M_PI - 0.4) * i / 20.0;
    ring.push_back(Vec3(0.7 * std::cos(a), 0.7 * std::sin(a), 0) + Vec3(0.5, 0, 0));
  }
  TriMesh m = fan(ring);
  auto nodes = loopNodesFromDirections(m, iota(ring.size()), {Vec3(1, 0, 0)}, "arm end 3");
  ASSERT_FALSE(nodes);
  EXPECT_NE(nodes.error.find("arm end 3"), std::string::npos) << nodes.error;
  EXPECT_NE(nodes.error.find("not star-shaped"), std::string::npos) << nodes.error;
}

TEST(LoopNodes, RefusesADirectionAlongTheNormal) {
  TriMesh m = fan(circle(16, [](Vec3 p) { return p; }));
  auto nodes = loopNodesFromDirections(m, iota(16), {Vec3(0, 0, 1)}, "rim");
  ASSERT_FALSE(nodes);
  EXPECT_NE(nodes.error.find("rim: recorded direction 0"), std::string::npos) << nodes.error;
}

}  // namespace
}  // namespace isoquad
