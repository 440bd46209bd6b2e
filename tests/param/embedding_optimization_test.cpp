// Layout embedding optimization (param/embedding_optimization.h) on a flat square with a
// hand-made 2 x 2 layout whose cross sits off centre: with equal arc counts the relaxed
// parameterization is the scaled identity, so the free node must move to the centre and the
// boundary nodes slide along the boundary to the side midpoints; the energy must drop, the
// maps stay fold-free and the layout graph stay the same.
#include <gtest/gtest.h>

#include <cmath>

#include "layout/arc_counts.h"
#include "param/embedding_optimization.h"

namespace isoquad {
namespace {

using OpenMesh::VertexHandle;

constexpr int kU = 24, kV = 6;  // cells round and along a cylinder of radius 1
// Its height: a quarter of the perimeter, so 4 x 4 quads per patch are squares.
const double kHeight = kU * 2 * std::sin(M_PI / kU) / 4;

// A regular kU-gon prism (developable: its unrolling is exact), vertex (i, j) = j kU + i.
TriMesh cylinder() {
  TriMesh m;
  for (int j = 0; j <= kV; ++j)
    for (int i = 0; i < kU; ++i) {
      const double a = 2 * M_PI * i / kU;
      m.add_vertex(Vec3(std::cos(a), std::sin(a), kHeight * j / kV));
    }
  auto v = [](int i, int j) { return VertexHandle(j * kU + (i % kU)); };
  for (int j = 0; j < kV; ++j)
    for (int i = 0; i < kU; ++i) {
      m.add_face(v(i, j), v(i + 1, j), v(i + 1, j + 1));
      m.add_face(v(i, j), v(i + 1, j + 1), v(i, j + 1));
    }
  return m;
}

SurfacePoint at(int i, int j) { return SurfacePoint::at_vertex(VertexHandle(j * kU + (i % kU))); }

// Four free arcs along the cylinder at columns `col` (its patches between them); nodes 2k and
// 2k + 1 the ends of arc k on the bottom and top rims.
LayoutCurves straightArcs(std::array<int, 4> col) {
  LayoutCurves c;
  for (int k = 0; k < 4; ++k) {
    c.nodes.push_back(at(col[size_t(k)], 0));
    c.nodes.push_back(at(col[size_t(k)], kV));
    CurveArc a;
    a.from = 2 * k, a.to = 2 * k + 1;
    for (int j = 0; j <= kV; ++j) a.curve.points.push_back(at(col[size_t(k)], j));
    c.arcs.push_back(a);
  }
  c.node_sharp.assign(c.nodes.size(), 0);
  return c;
}

double angleOf(const Vec3& p) { return std::atan2(p[1], p[0]); }

struct Start {
  std::shared_ptr<EmbeddedLayout> embedded;
  std::shared_ptr<GlobalLayoutMaps> maps;
  QuadLayout reference;
};

Start start(const TriMesh& mesh, const LayoutCurves& curves, int count) {
  auto e = embedLayout(mesh, curves);
  EXPECT_TRUE(e.ok()) << e.error;
  Start s;
  s.embedded = e.value;
  for (LayoutArc& a : s.embedded->layout.arcs) a.count = count;
  s.reference = s.embedded->layout;
  auto g = globalLayoutMaps(s.embedded);
  EXPECT_TRUE(g.ok()) << g.error;
  s.maps = g.value;
  return s;
}

// Equal counts: the relaxed map is the unrolling scaled to 16 quads round, so the arcs move to
// equal spacing (a quarter turn apart); the nodes slide along the rims only.
TEST(EmbeddingOptimization, MisplacedArcMovesWhereTheMapPutsItRimNodesSlide) {
  const TriMesh mesh = cylinder();
  const LayoutCurves curves = straightArcs({0, 8, 12, 18});  // the second arc 2 columns off
  Start s = start(mesh, curves, 4);
  ASSERT_EQ(s.embedded->layout.patches.size(), 4u);
  EmbeddingOptions o;
  o.anchor_weight = 1e-6;  // only holds the map's rotation about the axis
  const OptimizedEmbedding r = optimizeEmbedding(mesh, curves, s.embedded, s.maps, s.reference, o);
  ASSERT_FALSE(r.report.history.empty());
  EXPECT_TRUE(r.report.history.front().kept) << r.report.history.front().note;
  EXPECT_GE(r.report.iterations, 1);
  for (int k = 0; k < 4; ++k) {
    const Vec3 b = position(mesh, r.curves.nodes[size_t(2 * k)]), t = position(mesh, r.curves.nodes[size_t(2 * k + 1)]);
    EXPECT_NEAR(b[2], 0.0, 1e-12) << "node " << 2 * k << " left its rim";
    EXPECT_NEAR(t[2], kHeight, 1e-12) << "node " << 2 * k + 1 << " left its rim";
    EXPECT_NEAR(angleOf(b), angleOf(t), 1e-6) << "arc " << k << " is no straight line along the axis";
    const Vec3 n = position(mesh, r.curves.nodes[size_t((2 * k + 2) % 8)]);
    double gap = angleOf(n) - angleOf(b);
    if (gap < 0) gap += 2 * M_PI;
    EXPECT_NEAR(gap, M_PI / 2, 1e-3) << "between arcs " << k << " and " << (k + 1) % 4;
  }
  // Energy down (to about 0: an exact unrolling), fold-free, same graph.
  EXPECT_LT(r.report.final_energy, 1e-3 * r.report.initial_energy) << r.report.initial_energy;
  EXPECT_EQ(r.report.history.front().relaxed_folds, 0u);
  EXPECT_EQ(r.maps->report.folds, 0u);
  EXPECT_FALSE(firstGraphMismatch(s.reference, r.embedded->layout).has_value());
  EXPECT_GT(r.report.moves, 0u);
}

// A stiff anchor (a quad away costs as much as 10^4 quads' worth of distortion) keeps the nodes
// where they were put: the iteration moves them less than a hundredth of a quad.
TEST(EmbeddingOptimization, StiffAnchorKeepsTheNodes) {
  const TriMesh mesh = cylinder();
  const LayoutCurves curves = straightArcs({0, 8, 12, 18});
  Start s = start(mesh, curves, 4);
  EmbeddingOptions o;
  o.anchor_weight = 1e4;
  const OptimizedEmbedding r = optimizeEmbedding(mesh, curves, s.embedded, s.maps, s.reference, o);
  EXPECT_LT(r.report.max_anchor_distance, 0.05);
  EXPECT_EQ(r.maps->report.folds, 0u);
}

TEST(EmbeddingOptimization, EvenlySpacedLayoutDoesNotMove) {
  const TriMesh mesh = cylinder();
  const LayoutCurves curves = straightArcs({0, 6, 12, 18});
  Start s = start(mesh, curves, 4);
  const OptimizedEmbedding r = optimizeEmbedding(mesh, curves, s.embedded, s.maps, s.reference);
  EXPECT_EQ(r.report.iterations, 0);
  EXPECT_LT(r.report.max_anchor_distance, 1e-6);
}

}  // namespace
}  // namespace isoquad
