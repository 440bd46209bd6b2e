// Scale equivariance of the layout and the quads (docs/tolerances.md, "Scale"): a mesh scaled
// by a power of two gets the unscaled mesh's layout and quads scaled, bit for bit. Such a
// scale is exact on every coordinate, so every formula homogeneous in length gives exactly the
// scaled result; an absolute tolerance in length units, or a sum of terms of different length
// dimensions, shows up as a difference. 2^-40 and 2^40 reach beyond 1e-12 and 1e12, so a
// tolerance that would bite anywhere between is found on these small meshes.
#include <gtest/gtest.h>

#include <cmath>

#include "decompose/pants/pants_decomposition.h"
#include "family/build_instance.h"
#include "support/shapes.h"
#include "support/shapes_genus.h"
#include "support/shapes_holes.h"

namespace isoquad {
namespace {

TriMesh scaled(TriMesh m, double s) {
  for (auto v : m.vertices()) m.set_point(v, m.point(v) * s);
  return m;
}

// Another instance of a shape's family: the same connectivity, smoothly moved.
TriMesh bent(TriMesh m) {
  for (auto v : m.vertices()) {
    const Vec3 p = m.point(v);
    m.set_point(v, Vec3(1.08 * p[0] + 0.03 * p[2], 0.95 * p[1], p[2] + 0.04 * p[0] * p[0]));
  }
  return m;
}

struct Built {
  FamilyLayout family;
  InstanceQuads reference, instance;
};

// Layout on `ref` scaled by s (edge length h s), quads of the reference and of bent(ref), both scaled.
Built build(const TriMesh& ref, double h, double s, const std::string& transfer, PantsCriterion criterion) {
  LayoutRequest r;
  r.edge_length = h * s;
  r.transfer = transfer;
  r.options.pants_criterion = criterion;
  TriMesh a = scaled(ref, s), b = scaled(bent(ref), s);
  Built out;
  out.family = layoutReference(a, r, "ref");
  out.reference = meshInstance(a, out.family, "ref", false);
  out.instance = meshInstance(b, out.family, "instance", false);
  return out;
}

// EXPECT_EQ on every length of `x` times s against `y`, every count and index alike.
void expectScaled(const QuadLayout& x, const QuadLayout& y, double s, const std::string& what) {
  ASSERT_EQ(x.nodes.size(), y.nodes.size()) << what;
  ASSERT_EQ(x.arcs.size(), y.arcs.size()) << what;
  ASSERT_EQ(x.patches.size(), y.patches.size()) << what;
  for (size_t i = 0; i < x.nodes.size(); ++i)
    for (int k = 0; k < 3; ++k) ASSERT_EQ(x.nodes[i].position[k] * s, y.nodes[i].position[k]) << what << " node " << i;
  for (size_t i = 0; i < x.arcs.size(); ++i) {
    ASSERT_EQ(x.arcs[i].from, y.arcs[i].from) << what << " arc " << i;
    ASSERT_EQ(x.arcs[i].to, y.arcs[i].to) << what << " arc " << i;
    ASSERT_EQ(x.arcs[i].count, y.arcs[i].count) << what << " arc " << i;
    ASSERT_EQ(x.arcs[i].polyline.size(), y.arcs[i].polyline.size()) << what << " arc " << i;
    for (size_t j = 0; j < x.arcs[i].polyline.size(); ++j)
      for (int k = 0; k < 3; ++k) ASSERT_EQ(x.arcs[i].polyline[j][k] * s, y.arcs[i].polyline[j][k]) << what << " arc " << i;
  }
}

void expectScaled(const QuadMesh& x, const QuadMesh& y, double s, const std::string& what) {
  ASSERT_EQ(x.quads, y.quads) << what;
  ASSERT_EQ(x.triangles, y.triangles) << what;
  ASSERT_EQ(x.positions.size(), y.positions.size()) << what;
  for (size_t i = 0; i < x.positions.size(); ++i)
    for (int k = 0; k < 3; ++k) ASSERT_EQ(x.positions[i][k] * s, y.positions[i][k]) << what << " vertex " << i;
}

void expectScaleEquivariant(const TriMesh& ref, double h, const std::string& transfer = "replay",
                            PantsCriterion criterion = PantsCriterion::Length) {
  const Built one = build(ref, h, 1, transfer, criterion);
  ASSERT_GT(one.reference.quads.quads.size(), 0u);
  for (double s : {std::ldexp(1.0, -40), std::ldexp(1.0, 40)}) {
    const std::string what = "scale 2^" + std::to_string(std::ilogb(s)) + " (" + transfer + ")";
    const Built other = build(ref, h, s, transfer, criterion);
    EXPECT_EQ(one.family.transfer, other.family.transfer) << what;
    expectScaled(one.family.layout, other.family.layout, s, what + ", the reference's layout");
    expectScaled(one.reference.quads, other.reference.quads, s, what + ", the reference's quads");
    expectScaled(one.instance.layout, other.instance.layout, s, what + ", the instance's layout");
    expectScaled(one.instance.quads, other.instance.quads, s, what + ", the instance's quads");
  }
}

TEST(ScaleEquivariance, TheBoundingBoxDiagonalAndTheMeanEdgeLengthScaleWithTheMesh) {
  const TriMesh m = test::makePants(4);
  const double d = boundingBoxDiagonal(m), e = meanEdgeLength(m);
  EXPECT_GT(d, 0);
  EXPECT_GT(e, 0);
  EXPECT_LT(e, d);
  for (double s : {std::ldexp(1.0, -40), 1e-6, 1e6, std::ldexp(1.0, 40)}) {
    EXPECT_NEAR(boundingBoxDiagonal(scaled(m, s)), s * d, 1e-15 * s * d) << s;
    EXPECT_NEAR(meanEdgeLength(scaled(m, s)), s * e, 1e-14 * s * e) << s;
  }
  TriMesh empty = m;
  empty.clean();  // no vertices, no edges
  ASSERT_EQ(empty.n_vertices(), 0u);
  EXPECT_EQ(boundingBoxDiagonal(empty), 0);
  EXPECT_EQ(meanEdgeLength(empty), 0);
}

TEST(ScaleEquivariance, SmoothPant) { expectScaleEquivariant(test::makePants(8), 0.15); }
TEST(ScaleEquivariance, SmoothPantByTransport) { expectScaleEquivariant(test::makePants(8), 0.15, "transport"); }
TEST(ScaleEquivariance, CubeCornerLoops) { expectScaleEquivariant(test::makeCube(4), 0.125); }
TEST(ScaleEquivariance, CubeCornerLoopsByTransport) { expectScaleEquivariant(test::makeCube(4), 0.125, "transport"); }
TEST(ScaleEquivariance, DiskOGrid) {
  // A cup: the disk bent past its rim's plane (a deepest point, as the O-grid rule wants).
  TriMesh m = test::makeDisk(32, 10);
  for (auto v : m.vertices()) {
    const Vec3 p = m.point(v);
    m.set_point(v, Vec3(p[0], p[1], -0.8 * (1 - p[0] * p[0] - p[1] * p[1])));
  }
  expectScaleEquivariant(m, 0.12);
}
TEST(ScaleEquivariance, OpenCylinderAnnulus) { expectScaleEquivariant(test::makeCylinder(24, 8), 0.2); }
TEST(ScaleEquivariance, TorusOnePatch) { expectScaleEquivariant(test::makeTorus(24, 12), 0.1); }
TEST(ScaleEquivariance, SixLoopPlateSectors) { expectScaleEquivariant(test::makeFlatPlateSixLoops(20), 0.08); }
TEST(ScaleEquivariance, SmoothGenus2HandleLoopsAndPants) { expectScaleEquivariant(test::makeSmoothGenus2(), 0.12); }
TEST(ScaleEquivariance, SmoothGenus2PantsByBalance) {
  expectScaleEquivariant(test::makeSmoothGenus2(), 0.12, "replay", PantsCriterion::Balance);
}
TEST(ScaleEquivariance, SmoothGenus2PantsByCurvature) {
  expectScaleEquivariant(test::makeSmoothGenus2(), 0.12, "replay", PantsCriterion::Curvature);
}

}  // namespace
}  // namespace isoquad
