// Quad extraction on analytic layouts: conforming, watertight, oriented, deterministic.
#include "analytic_layouts.h"
#include "layout/arc_counts.h"
#include "quads/extract_quads.h"
#include "quads/quad_topology.h"
#include "quads/quality.h"

#include <gtest/gtest.h>

#include <cmath>

namespace isoquad {
namespace {

using test::AnalyticLayout;

std::vector<PatchMap> maps(const AnalyticLayout& a) { return {a.maps.begin(), a.maps.end()}; }

QuadMesh extract(AnalyticLayout& a, double h) {
  setCounts(a.layout, countsForEdgeLength(a.layout, h));
  return extractQuads(a.layout, maps(a));
}

Vec3 at(const QuadMesh& m, uint32_t v) {
  return Vec3(m.positions[v][0], m.positions[v][1], m.positions[v][2]);
}

// Every quad's normal points away from `centre` (outward orientation of a star-shaped shape).
void expectOutward(const QuadMesh& m, const std::function<Vec3(const Vec3&)>& outward) {
  for (const auto& q : m.quads) {
    Vec3 n = OpenMesh::cross(at(m, q[2]) - at(m, q[0]), at(m, q[3]) - at(m, q[1]));
    Vec3 c = (at(m, q[0]) + at(m, q[1]) + at(m, q[2]) + at(m, q[3])) * 0.25;
    ASSERT_GT(OpenMesh::dot(n, outward(c)), 0.0);
  }
}

TEST(ExtractQuads, CubeIsClosedConformingAndOutward) {
  AnalyticLayout a = test::cubeLayout();
  QuadMesh m = extract(a, 0.25);  // 4 x 4 per face
  EXPECT_EQ(m.quads.size(), 6u * 16u);
  EXPECT_EQ(m.positions.size(), 6u * 16u + 2u);  // V = F + 2 on a closed quad sphere
  EXPECT_EQ(m.quad_patch.size(), m.quads.size());
  QuadTopology t = analyzeQuadTopology(m);
  EXPECT_TRUE(t.conforming());
  EXPECT_EQ(t.boundary_edges, 0u);
  EXPECT_EQ(t.euler(), 2);
  expectOutward(m, [](const Vec3& c) { return c - Vec3(0.5, 0.5, 0.5); });
  // Irregular vertices are exactly the 8 layout nodes (valence 3), vertices 0..7.
  IrregularVertices irr = irregularVertices(m);
  ASSERT_EQ(irr.interior.size(), 8u);
  for (uint32_t v = 0; v < 8; ++v) EXPECT_EQ(irr.interior[v], v);
  EXPECT_TRUE(irr.boundary.empty());
}

TEST(ExtractQuads, SphereFromCurvedMapsIsClosedWithSkewAtTheEightNodes) {
  AnalyticLayout a = test::sphereLayout();
  QuadMesh m = extract(a, 0.1);
  QuadTopology t = analyzeQuadTopology(m);
  EXPECT_TRUE(t.conforming());
  EXPECT_EQ(t.euler(), 2);
  EXPECT_EQ(irregularVertices(m).interior.size(), 8u);
  expectOutward(m, [](const Vec3& c) { return c; });
  // The worst quads sit at the 8 cube corners, where three 120-degree angles meet:
  // scaled Jacobian tends to sin(120 deg) = 0.866 as the grid refines.
  ElementQuality q = elementQuality(m);
  EXPECT_GT(q.sj_min, 0.8);
  EXPECT_LT(q.sj_min, 0.9);
  EXPECT_EQ(q.inverted, 0u);
  EXPECT_GT(q.angle_dev_max, 20.0);
}

TEST(ExtractQuads, CylinderIsOpenOnlyAtItsTwoRims) {
  AnalyticLayout a = test::cylinderLayout();
  QuadMesh m = extract(a, 0.2);
  QuadTopology t = analyzeQuadTopology(m);
  EXPECT_TRUE(t.conforming());
  EXPECT_EQ(t.euler(), 0);
  const int around = 4 * a.layout.arcs[a.layout.patches[0].sides[0].arc].count;
  EXPECT_EQ(t.boundary_edges, static_cast<size_t>(2 * around));
  for (uint32_t v = 0; v < m.positions.size(); ++v)
    if (t.on_boundary[v]) {
      EXPECT_TRUE(std::abs(m.positions[v][2]) < 1e-12 || std::abs(m.positions[v][2] - 2) < 1e-12);
    }
  expectOutward(m, [](const Vec3& c) { return Vec3(c[0], c[1], 0); });
  IrregularVertices irr = irregularVertices(m);
  EXPECT_TRUE(irr.interior.empty());
  EXPECT_TRUE(irr.boundary.empty());
}

TEST(ExtractQuads, TorusHasNoIrregularVertex) {
  AnalyticLayout a = test::torusLayout();
  QuadMesh m = extract(a, 0.1);
  QuadTopology t = analyzeQuadTopology(m);
  EXPECT_TRUE(t.conforming());
  EXPECT_EQ(t.boundary_edges, 0u);
  EXPECT_EQ(t.euler(), 0);
  IrregularVertices irr = irregularVertices(m);
  EXPECT_TRUE(irr.interior.empty());
  expectOutward(m, [](const Vec3& c) {
    Vec3 ring(c[0], c[1], 0);
    return c - ring / ring.norm();
  });
  // Patch-interior vertices come from the exact maps; arc vertices from the fixtures'
  // 33-point polylines, whose chords sag below 2e-3.
  size_t on_arcs = a.layout.nodes.size();
  for (const LayoutArc& arc : a.layout.arcs) on_arcs += arc.count - 1;
  for (size_t v = 0; v < m.positions.size(); ++v) {
    const auto& p = m.positions[v];
    double rho = std::hypot(p[0], p[1]) - 1.0;
    EXPECT_NEAR(std::hypot(rho, p[2]), 0.35, v < on_arcs ? 2e-3 : 1e-9);
  }
}

TEST(ExtractQuads, SquareCornersAreExemptBoundaryCorners) {
  AnalyticLayout a = test::squareLayout();
  QuadMesh m = extract(a, 0.25);
  EXPECT_EQ(m.quads.size(), 16u);
  EXPECT_EQ(analyzeQuadTopology(m).euler(), 1);
  // Without the exemption the 4 valence-2 corners are irregular boundary vertices.
  EXPECT_EQ(irregularVertices(m).boundary.size(), 4u);
  EXPECT_TRUE(irregularVertices(m, layoutBoundaryCorners(a.layout)).boundary.empty());
  ElementQuality q = elementQuality(m);
  EXPECT_DOUBLE_EQ(q.pure_quad_ratio, 1.0);
  EXPECT_NEAR(q.sj_min, 1.0, 1e-12);
  EXPECT_NEAR(q.angle_dev_max, 0.0, 1e-9);
}

TEST(ExtractQuads, DiskOGridIsConformingWithFourIrregularInteriorVertices) {
  AnalyticLayout a = test::diskLayout();
  QuadMesh m = extract(a, 0.1);
  QuadTopology t = analyzeQuadTopology(m);
  EXPECT_TRUE(t.conforming());
  EXPECT_EQ(t.euler(), 1);
  IrregularVertices irr = irregularVertices(m, layoutBoundaryCorners(a.layout));
  EXPECT_EQ(irr.interior.size(), 4u);
  EXPECT_TRUE(irr.boundary.empty());
  EXPECT_EQ(elementQuality(m).inverted, 0u);
}

TEST(ExtractQuads, SameLayoutAndCountsGiveIdenticalConnectivity) {
  AnalyticLayout ref = test::torusLayout();
  QuadMesh m0 = extract(ref, 0.15);
  // Another instance: a deformed torus, counts copied from the reference.
  AnalyticLayout inst = test::torusLayout();
  auto deform = [](Vec3 p) { return Vec3(p[0] * 1.3, p[1], p[2] * 0.8 + 0.1 * p[0]); };
  for (LayoutNode& n : inst.layout.nodes) n.position = deform(n.position);
  for (LayoutArc& arc : inst.layout.arcs)
    for (Vec3& p : arc.polyline) p = deform(p);
  for (auto& f : inst.maps) f = [g = f, deform](double u, double v) { return deform(g(u, v)); };
  applyReferenceCounts(ref.layout, inst.layout, "deformed torus");
  QuadMesh m1 = extractQuads(inst.layout, maps(inst));
  EXPECT_EQ(m0.quads, m1.quads);
  EXPECT_EQ(m0.positions.size(), m1.positions.size());
  EXPECT_NE(m0.positions, m1.positions);
}

TEST(ExtractQuads, GridVerticesFollowTheDocumentedNumbering) {
  AnalyticLayout a = test::squareLayout();
  setCounts(a.layout, countsForEdgeLength(a.layout, 0.5));  // 2 x 2
  QuadMesh m = extractQuads(a.layout, maps(a));
  std::vector<uint32_t> g = patchGridVertices(a.layout, 0);
  ASSERT_EQ(g.size(), 9u);
  EXPECT_EQ(g[0], 0u);       // corner 0 is node 0
  EXPECT_EQ(g[4], 8u);       // the single interior vertex comes after 4 nodes + 4 arc points
  EXPECT_EQ(extractedVertexCount(a.layout), 9u);
  for (int j = 0; j <= 2; ++j)
    for (int i = 0; i <= 2; ++i) {
      const auto& p = m.positions[g[j * 3 + i]];
      EXPECT_NEAR(p[0], i * 0.5, 1e-12);
      EXPECT_NEAR(p[1], j * 0.5, 1e-12);
    }
}

TEST(ExtractQuads, BadInputIsAnErrorNamingThePatch) {
  AnalyticLayout a = test::cubeLayout();
  // No counts yet.
  EXPECT_THROW(extractQuads(a.layout, maps(a)), LayoutError);
  setCounts(a.layout, countsForEdgeLength(a.layout, 0.5));
  std::vector<PatchMap> m = maps(a);
  m.pop_back();
  EXPECT_THROW(extractQuads(a.layout, m), LayoutError);
  m = maps(a);
  std::swap(m[1], m[2]);  // maps given for the wrong patches
  try {
    extractQuads(a.layout, m);
    FAIL() << "expected a LayoutError";
  } catch (const LayoutError& e) {
    EXPECT_NE(std::string(e.what()).find("patch 1 (id 1): the map puts corner 0"), std::string::npos)
        << e.what();
  }
  m = maps(a);
  m[3] = [g = m[3]](double u, double v) {
    return (u > 0 && u < 1 && v > 0 && v < 1) ? Vec3(NAN, 0, 0) : g(u, v);
  };
  EXPECT_THROW(extractQuads(a.layout, m), LayoutError);
}

}  // namespace
}  // namespace isoquad
