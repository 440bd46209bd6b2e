// Cross fields: singularities and indices on a box (with and without its edges as features),
// a torus, a pentagonal disk; alignment to features; the report of singularities the field
// shows where none was prescribed; refusal of prescriptions the topology forbids.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "field/cross_field.h"
#include "mesh/sharp_features.h"
#include "mesh/topology.h"
#include "support/shapes.h"

namespace isoquad {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Flat 60/120-degree rhombus, n x n cells each split along the diagonal that leaves both
// 60-degree corners to a single triangle.
TriMesh makeRhombus(int n) {
  TriMesh m;
  std::vector<TriMesh::VertexHandle> v;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double u = double(i) / n, w = double(j) / n;
      v.push_back(m.add_vertex(Vec3(u + 0.5 * w, std::sqrt(0.75) * w, 0)));
    }
  auto at = [&](int i, int j) { return v[size_t(j * (n + 1) + i)]; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.add_face(at(i, j), at(i + 1, j), at(i, j + 1));
      m.add_face(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return m;
}

// Flat right trapezoid (0,0), (2,0), (1,1), (0,1) -- corners of 90, 45, 135, 90 degrees --
// from an n x n grid, each cell split at its centre (so every corner has a fan of two
// triangles), rotated by `turn` radians in its plane.
TriMesh makeTrapezoid(int n, double turn) {
  TriMesh m;
  auto place = [&](double s, double t) {
    const double x = s * (2 - t), y = t;
    return m.add_vertex(Vec3(std::cos(turn) * x - std::sin(turn) * y, std::sin(turn) * x + std::cos(turn) * y, 0));
  };
  std::vector<TriMesh::VertexHandle> v;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) v.push_back(place(double(i) / n, double(j) / n));
  auto at = [&](int i, int j) { return v[size_t(j * (n + 1) + i)]; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const auto c = place((i + 0.5) / n, (j + 0.5) / n);
      m.add_face(at(i, j), at(i + 1, j), c);
      m.add_face(at(i + 1, j), at(i + 1, j + 1), c);
      m.add_face(at(i + 1, j + 1), at(i, j + 1), c);
      m.add_face(at(i, j + 1), at(i, j), c);
    }
  return m;
}

int indexSum(const CrossField& f) {
  int s = 0;
  for (const Singularity& x : f.report.singularities) s += x.index4;
  return s;
}

int count(const CrossField& f, SingularityKind kind, int index4) {
  int n = 0;
  for (const Singularity& s : f.report.singularities) n += s.kind == kind && s.index4 == index4;
  return n;
}

std::vector<PrescribedSingularity> cubeCorners(const TriMesh& m) {
  std::vector<PrescribedSingularity> p;
  for (int v : test::cubeCorners(m)) p.push_back({v, 1});
  return p;
}

TEST(CrossField, BoxWithFeatureEdgesIsRegularOnItsFaces) {
  TriMesh m = test::makeCube(4);
  detectSharpFeatures(m);
  auto f = computeCrossField(m, {sharpFeatureEdges(m), {}, {}});
  ASSERT_TRUE(f) << f.error;
  EXPECT_EQ(f.value.report.regions, 6u);
  EXPECT_EQ(f.value.report.singularities.size(), 8u);
  EXPECT_EQ(count(f.value, SingularityKind::FeatureCorner, 1), 8);
  EXPECT_EQ(f.value.report.unexpected, 0u);
  EXPECT_EQ(indexSum(f.value), 4 * 2);
  EXPECT_LT(f.value.report.alignment_max, 1e-9);
  EXPECT_LT(f.value.report.max_rotation, 1e-9);  // flat faces: the field is parallel
}

TEST(CrossField, BoxWithoutFeaturesHasItsPrescribedCornerCones) {
  TriMesh m = test::makeCube(4);
  const auto corners = cubeCorners(m);
  ASSERT_EQ(corners.size(), 8u);
  auto f = computeCrossField(m, {{}, corners, {}});
  ASSERT_TRUE(f) << f.error;
  EXPECT_EQ(f.value.report.free_regions, 1u);
  EXPECT_EQ(count(f.value, SingularityKind::Prescribed, 1), 8);
  EXPECT_EQ(f.value.report.singularities.size(), 8u);
  EXPECT_EQ(f.value.report.unexpected, 0u);
  // Each corner's angle defect (90 deg) is exactly its index: the Levi-Civita field is trivial.
  EXPECT_LT(f.value.report.max_rotation, 1e-9);
  // The field follows the box's edges (the only direction the faces' frames agree on).
  EXPECT_LT(f.value.report.energy, 1e-12);
}

TEST(CrossField, BoxWithoutFeaturesRefusesTooFewCones) {
  TriMesh m = test::makeCube(3);
  auto corners = cubeCorners(m);
  corners.pop_back();
  auto f = computeCrossField(m, {{}, corners, {}});
  ASSERT_FALSE(f);
  EXPECT_NE(f.error.find("Euler characteristic 2"), std::string::npos) << f.error;
  EXPECT_NE(f.error.find("sum to 7/4"), std::string::npos) << f.error;
  EXPECT_FALSE(computeCrossField(m, {}));
}

TEST(CrossField, TorusHasNoSingularity) {
  TriMesh m = test::makeTorus(24, 12);
  auto f = computeCrossField(m, {});
  ASSERT_TRUE(f) << f.error;
  EXPECT_TRUE(f.value.report.singularities.empty());
  EXPECT_TRUE(f.value.report.seen_elsewhere.empty());
  EXPECT_LE(f.value.report.global_rows, 2u);  // at most the two generators' holonomies
  EXPECT_LT(f.value.report.max_rotation, kPi / 8);
  EXPECT_GT(f.value.report.curvature_faces, m.n_faces() / 2);  // the torus' principal directions are reliable
  // Every face's cross is a rotation of the transported neighbour's by a matching.
  for (auto e : m.edges()) EXPECT_GE(f.value.matching[size_t(e.idx())], 0);
}

TEST(CrossField, TorusFollowsItsPrincipalDirections) {
  // The torus of revolution's principal directions (meridians, parallels) form a parallel
  // field there, so the smoothest singularity-free field rotated to them is them.
  TriMesh m = test::makeTorus(32, 16);
  auto f = computeCrossField(m, {});
  ASSERT_TRUE(f) << f.error;
  double worst = 0;
  for (auto fh : m.faces()) {
    const Vec3 c = m.calc_face_centroid(fh);
    const Vec3 n = m.calc_face_normal(fh);
    Vec3 t = Vec3(-c[1], c[0], 0);  // along the parallel through the centroid
    t = (t - t.dot(n) * n).normalized();
    const Vec3 u = f.value.direction[size_t(fh.idx())];
    const double a = std::min(std::acos(std::min(1.0, std::abs(u.dot(t)))), std::acos(std::min(1.0, std::abs((n % u).dot(t)))));
    worst = std::max(worst, a);
  }
  EXPECT_LT(worst, 10.0 * kPi / 180);
}

TEST(CrossField, PentagonNeedsOneNegativeCone) {
  TriMesh m = test::makePentagon(6);
  auto f = computeCrossField(m, {{}, {{0, -1}}, {}});
  ASSERT_TRUE(f) << f.error;
  EXPECT_EQ(count(f.value, SingularityKind::FeatureCorner, 1), 5);
  EXPECT_EQ(count(f.value, SingularityKind::Prescribed, -1), 1);
  EXPECT_EQ(f.value.report.singularities.size(), 6u);
  EXPECT_EQ(f.value.report.unexpected, 0u);
  EXPECT_EQ(indexSum(f.value), 4);
  EXPECT_LT(f.value.report.alignment_max, 1e-9);  // boundary-aligned
  EXPECT_TRUE(f.value.report.seen_elsewhere.empty());  // every turn below 45 deg: the field shows its cones
  EXPECT_LT(f.value.report.max_rotation, kPi / 4);
}

TEST(CrossField, PentagonConeWhereverPrescribed) {
  TriMesh m = test::makePentagon(6);
  const int v = 1 + 5 + 10 + 2;  // a vertex of ring 3, off the centre
  auto f = computeCrossField(m, {{}, {{v, -1}}, {}});
  ASSERT_TRUE(f) << f.error;
  EXPECT_EQ(f.value.report.unexpected, 0u);
  ASSERT_EQ(count(f.value, SingularityKind::Prescribed, -1), 1);
  for (const Singularity& s : f.value.report.singularities)
    if (s.kind == SingularityKind::Prescribed) {
      EXPECT_EQ(s.vertex, v);
    }
}

TEST(CrossField, PentagonBoundaryNodePrescribed) {
  // A boundary vertex mid-side taking three quads (index -1/4) instead of the centre cone.
  TriMesh m = test::makePentagon(6);
  const int mid = 1 + 5 + 10 + 15 + 20 + 25 + 3;  // ring 6, side 0, between its corners
  ASSERT_TRUE(m.is_boundary(TriMesh::VertexHandle(mid)));
  auto f = computeCrossField(m, {{}, {{mid, -1}}, {}});
  ASSERT_TRUE(f) << f.error;
  EXPECT_EQ(f.value.report.unexpected, 0u);
  EXPECT_EQ(count(f.value, SingularityKind::Prescribed, -1), 1);
  EXPECT_EQ(f.value.report.singularities.size(), 6u);
  EXPECT_LT(f.value.report.alignment_max, 1e-9);
  // Its fan has two inner edges for a quarter turn: 45deg each, read either way.
  EXPECT_NEAR(f.value.report.max_rotation, kPi / 4, 1e-6);
}

TEST(CrossField, PentagonBoundaryNodeByItsCorner) {
  // The same node given as three quad corners in its (only) sector, one entry per quad.
  TriMesh m = test::makePentagon(6);
  const int mid = 1 + 5 + 10 + 15 + 20 + 25 + 3;
  const int face = m.vf_begin(TriMesh::VertexHandle(mid))->idx();
  auto f = computeCrossField(m, {{}, {}, {{mid, face, 1}, {mid, face, 1}, {mid, face, 1}}});
  ASSERT_TRUE(f) << f.error;
  EXPECT_EQ(count(f.value, SingularityKind::Prescribed, -1), 1);
  EXPECT_EQ(f.value.report.singularities.size(), 6u);
  EXPECT_EQ(f.value.report.unexpected, 0u);
  // A corner off the features, or a face not at the vertex, is refused.
  EXPECT_NE(computeCrossField(m, {{}, {}, {{0, 0, 1}}}).error.find("not a vertex on a feature"), std::string::npos);
  EXPECT_NE(computeCrossField(m, {{}, {}, {{mid, 0, 1}}}).error.find("is not one of its faces"), std::string::npos);
  EXPECT_NE(computeCrossField(m, {{}, {{mid, -1}}, {{mid, face, 3}}}).error.find("both"), std::string::npos);
}

TEST(CrossField, OneTriangleCornerItCannotFollowIsReported) {
  // A 60-degree corner covered by one triangle: the cross follows one of its two boundary edges
  // (the constraint edge) and misses the other by 30 degrees; the report says so.
  TriMesh m = makeRhombus(6);
  auto f = computeCrossField(m, {});
  ASSERT_TRUE(f) << f.error;
  EXPECT_LT(f.value.report.constraint_alignment_max, 1e-9);
  EXPECT_NEAR(f.value.report.alignment_max, kPi / 6, 1e-9);
  EXPECT_EQ(indexSum(f.value), 4);
  // The four corners (60 and 120 degrees) still take one quad corner each.
  EXPECT_EQ(count(f.value, SingularityKind::FeatureCorner, 1), 4);
  EXPECT_EQ(f.value.report.unexpected, 0u);
}

TEST(CrossField, CornersOfOddMultiplesOf45DegreesTakeTheirPrescribedCount) {
  // A 45deg and a 135deg corner, each one quad corner: their turn is a tie between two nearest
  // quarters, so the count must come from the prescription, never from rounding the turn.
  // Several rotations of the mesh, so the rounding noise of the tie goes either way.
  const int n = 4;
  for (int r = 0; r < 12; ++r) {
    TriMesh m = makeTrapezoid(n, 0.37 * r);
    std::vector<PrescribedCorner> corners;
    for (int corner : {0, n, (n + 1) * (n + 1) - 1, n * (n + 1)})
      corners.push_back({corner, m.vf_begin(TriMesh::VertexHandle(corner))->idx(), 1});
    auto f = computeCrossField(m, {{}, {}, corners});
    ASSERT_TRUE(f) << "rotation " << r << ": " << f.error;
    EXPECT_EQ(f.value.report.unexpected, 0u) << "rotation " << r;
    EXPECT_EQ(count(f.value, SingularityKind::Prescribed, 1), 4) << "rotation " << r;
    EXPECT_EQ(indexSum(f.value), 4);
    EXPECT_LT(f.value.report.alignment_max, 1e-9);
  }
}

TEST(CrossField, PentagonWithoutConeIsRefused) {
  TriMesh m = test::makePentagon(4);
  auto f = computeCrossField(m, {});
  ASSERT_FALSE(f);
  EXPECT_NE(f.error.find("region 0"), std::string::npos) << f.error;
  EXPECT_NE(f.error.find("Euler characteristic 1"), std::string::npos) << f.error;
  EXPECT_NE(f.error.find("corners give 5/4"), std::string::npos) << f.error;
}

TEST(CrossField, SingularitiesTheFieldCannotShowAreReported) {
  // Index +-1 cones on a torus: the field turns by about a sixth of a turn across each edge
  // round them. The matchings still carry exactly the prescribed cones, but read by nearest
  // quarter turns the field shows other singularities, and the report names them.
  TriMesh m = test::makeTorus(24, 12);
  auto f = computeCrossField(m, {{}, {{0, 4}, {150, -4}}, {}});
  ASSERT_TRUE(f) << f.error;
  EXPECT_EQ(f.value.report.unexpected, 0u);
  EXPECT_EQ(count(f.value, SingularityKind::Prescribed, 4), 1);
  EXPECT_EQ(count(f.value, SingularityKind::Prescribed, -4), 1);
  EXPECT_EQ(f.value.report.singularities.size(), 2u);
  EXPECT_GT(f.value.report.ambiguous_edges, 0u);
  EXPECT_FALSE(f.value.report.seen_elsewhere.empty());
  // The quarter cones of a quad layout are resolved: no such report.
  auto g = computeCrossField(m, {{}, {{0, 1}, {150, -1}}, {}});
  ASSERT_TRUE(g) << g.error;
  EXPECT_EQ(g.value.report.ambiguous_edges, 0u);
  EXPECT_TRUE(g.value.report.seen_elsewhere.empty());
  EXPECT_EQ(g.value.report.singularities.size(), 2u);
}

TEST(CrossField, BadInputIsRefused) {
  TriMesh m = test::makeCube(2);
  EXPECT_NE(computeCrossField(m, {{}, {{-1, 1}}, {}}).error.find("vertex -1"), std::string::npos);
  EXPECT_NE(computeCrossField(m, {{}, {{0, 1}, {0, 1}}, {}}).error.find("prescribed twice"), std::string::npos);
  EXPECT_NE(computeCrossField(m, {{1, 0}, {}, {}}).error.find("feature_edge has 2 entries"), std::string::npos);
}

}  // namespace
}  // namespace isoquad
