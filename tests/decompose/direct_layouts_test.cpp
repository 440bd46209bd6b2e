// Direct layouts of surfaces without pants (issue 7, item 5): the O-grid of a smooth disk
// (flat and a deep ventricle-like cup) and the one-patch torus, replayed on deformed copies
// with identical connectivity.
#include <gtest/gtest.h>

#include <cmath>

#include "decompose/direct/disk_layout.h"
#include "family/build_instance.h"
#include "family/replay_layout.h"
#include "layout/layout_checks.h"
#include "quads/extract_quads.h"
#include "quads/family_checks.h"
#include "quads/quad_topology.h"
#include "support/shapes.h"
#include "layout_test_support.h"
#include "surface/harmonic.h"

namespace isoquad {
namespace {

using test::coarse;
using test::replayError;

// The unit disk bent into a deep cup (past the equator, like the ventricle sample: a
// truncated ellipsoid of revolution, apex at the centre vertex), long axis 1.6.
TriMesh cup(int nu = 32, int rings = 10) {
  TriMesh m = test::makeDisk(nu, rings);
  for (auto v : m.vertices()) {
    const Vec3 p = m.point(v);
    const double r = std::hypot(p[0], p[1]), a = 0.6 * M_PI * r;
    const double cx = r > 0 ? p[0] / r : 1, cy = r > 0 ? p[1] / r : 0;
    m.set_point(v, Vec3(std::sin(a) * cx, std::sin(a) * cy, -1.6 * std::cos(a)));
  }
  return m;
}

// A smooth deformation of the kind the ventricle family has: squeeze, twist about z, scale.
TriMesh deformed(TriMesh m, double twist_deg) {
  for (auto v : m.vertices()) {
    const Vec3 p = m.point(v);
    const double t = twist_deg * M_PI / 180 * (0.5 - 0.3 * p[2]);
    const double x = 1.1 * p[0], y = 0.85 * p[1];
    m.set_point(v, Vec3(std::cos(t) * x - std::sin(t) * y, std::sin(t) * x + std::cos(t) * y, 0.9 * p[2]));
  }
  return m;
}

// The family layout `f` written to layout.json under ISOQUAD_TEST_OUT and read back.
FamilyLayout throughFile(const FamilyLayout& f, const std::string& stem) {
  const std::string path = std::string(ISOQUAD_TEST_OUT) + "/" + stem + ".json";
  saveFamilyLayout(f, path);
  return loadFamilyLayout(path);
}

// All quads, none inverted, no flipped map triangle, no quad worse than SJ 0.3.
void expectCleanQuads(const InstanceQuads& q) {
  EXPECT_EQ(q.quality.pure_quad_ratio, 1.0) << q.name;
  EXPECT_EQ(q.quality.inverted, 0u) << q.name;
  EXPECT_EQ(q.flipped, 0u) << q.name;
  EXPECT_GT(q.quality.sj_min, 0.3) << q.name;
}

size_t irregularNodes(const QuadLayout& l) {
  size_t n = 0;
  for (auto& node : l.nodes) n += node.irregular;
  return n;
}

TEST(DirectLayouts, FlatDiskGetsTheFivePatchOGrid) {
  TriMesh m = test::makeDisk(24, 6);
  std::vector<std::string> regions;
  FamilyLayout f = layoutReference(m, coarse(0.1), "disk", &regions);
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_NE(regions[0].find("disk"), std::string::npos);
  EXPECT_EQ(f.layout.nodes.size(), 8u);
  EXPECT_EQ(f.layout.arcs.size(), 12u);  // 4 central sides, 4 spokes, 4 boundary arcs
  EXPECT_EQ(f.layout.patches.size(), 5u);
  LayoutCheckOptions o;
  o.expected_euler = 1;
  EXPECT_TRUE(checkLayout(f.layout, o).empty());
  // The four inner nodes (valence 3) are the only irregular ones; rim nodes are regular
  // boundary nodes (valence 3 on the boundary).
  EXPECT_EQ(irregularNodes(f.layout), 4u);
  for (auto& n : f.layout.nodes) {
    if (n.irregular) {
      EXPECT_EQ(n.valence, 3);
    }
  }
  ASSERT_EQ(f.record.disk_frames.size(), 1u);
  EXPECT_GT(f.record.disk_frames[0].inner, 0.15);
  EXPECT_LT(f.record.disk_frames[0].inner, 0.85);
  InstanceQuads q = meshInstance(m, f, "disk");
  expectCleanQuads(q);
  EXPECT_EQ(q.irregular.interior.size() + q.irregular.boundary.size(), 4u);
}

TEST(DirectLayouts, CupReplaysOnADeformedCopyWithIdenticalConnectivity) {
  TriMesh ref = cup();
  FamilyLayout f = layoutReference(ref, coarse(0.12), "cup");
  TriMesh other = deformed(cup(), 12);
  InstanceQuads a = meshInstance(ref, f, "cup");
  InstanceQuads b = meshInstance(other, f, "cup_deformed", false);  // the distance is costly under ASan: checked on a
  for (const InstanceQuads* q : {&a, &b}) {
    expectCleanQuads(*q);
    EXPECT_GT(q->quality.sj_mean, 0.85) << q->name;
    EXPECT_EQ(q->irregular_nodes, 4u) << q->name;
  }
  EXPECT_LT(a.distance.max, 0.01);
  EXPECT_FALSE(firstConnectivityDifference({&a.quads, &b.quads}, {"cup", "cup_deformed"}));
  // The recorded frame places the first rim node alike: the deformation rotates points near
  // the rim by about 12 * 0.5 degrees only, so it stays on the same side of the cup.
  const Vec3 ra = a.layout.nodes[0].position, rb = b.layout.nodes[0].position;
  EXPECT_GT((ra[0] * rb[0] + ra[1] * rb[1]) / (std::hypot(ra[0], ra[1]) * std::hypot(rb[0], rb[1])), 0.95);
}

TEST(DirectLayouts, CentralPatchHasAboutAFifthOfTheArea) {
  TriMesh m = cup();
  FamilyLayout f = layoutReference(m, coarse(0.12), "cup");
  InstanceQuads q = meshInstance(m, f, "cup", false);
  ASSERT_EQ(q.quads.quad_patch.size(), q.quads.quads.size());
  double total = 0, central = 0;
  auto at = [&](uint32_t i) { return Vec3(q.quads.positions[i][0], q.quads.positions[i][1], q.quads.positions[i][2]); };
  for (size_t i = 0; i < q.quads.quads.size(); ++i) {
    const auto& c = q.quads.quads[i];
    const double a = 0.5 * ((at(c[2]) - at(c[0])) % (at(c[3]) - at(c[1]))).norm();
    total += a;
    bool inner = true;  // the central patch is the one with no corner on the boundary
    for (int n : patchCorners(q.layout, q.layout.patches[q.quads.quad_patch[i]])) inner = inner && !q.layout.nodes[n].on_boundary;
    if (inner) central += a;
  }
  EXPECT_NEAR(central / total, 0.2, 0.05);
}

// A deep cup whose bottom is tilted: its deepest point (farthest from the rim's plane) lies
// off the apex vertex, towards +x.
TriMesh tiltedCup() {
  TriMesh m = cup();
  for (auto v : m.vertices()) {
    const Vec3 p = m.point(v);
    m.set_point(v, Vec3(p[0], p[1], p[2] - 0.8 * p[0] * (0.5 - p[2]) / 2.1));
  }
  return m;
}

TEST(DirectLayouts, DeepDiskCentresTheInnerPatchOnItsDeepestPoint) {
  TriMesh m = tiltedCup();
  Vec3 deepest(0, 0, 1e9);  // the rim lies in a plane z = const: deepest = lowest
  for (auto v : m.vertices())
    if (m.point(v)[2] < deepest[2]) deepest = m.point(v);
  FamilyLayout f = layoutReference(m, coarse(0.08), "tilted");
  ASSERT_EQ(f.record.disk_frames.size(), 1u);
  EXPECT_TRUE(f.record.disk_frames[0].centre_deepest);
  FamilyLayout plain = f;
  plain.record.disk_frames[0].centre_deepest = false;
  InstanceQuads a = meshInstance(m, f, "centred", false), b = meshInstance(m, plain, "plain", false);
  EXPECT_FALSE(firstConnectivityDifference({&a.quads, &b.quads}, {"centred", "plain"}));
  // The middle grid vertex of the central patch (the one with no corner on the boundary).
  auto middle = [&](const InstanceQuads& q) {
    for (size_t p = 0; p < q.layout.patches.size(); ++p) {
      bool inner = true;
      for (int n : patchCorners(q.layout, q.layout.patches[p])) inner = inner && !q.layout.nodes[n].on_boundary;
      if (!inner) continue;
      const auto g = patchGridVertices(q.layout, int(p));
      const int nu = q.layout.arcs[q.layout.patches[p].sides[0].arc].count;
      const int nv = q.layout.arcs[q.layout.patches[p].sides[1].arc].count;
      const auto& x = q.quads.positions[g[size_t(nv / 2) * size_t(nu + 1) + size_t(nu / 2)]];
      return (Vec3(x[0], x[1], x[2]) - deepest).norm();
    }
    return 1e9;
  };
  // Within about 2.5 quad edges: the patch's own square map (embedding) is not the recentred
  // circle map, so its middle is near, not at, the circle's centre.
  EXPECT_LT(middle(a), 0.5 * middle(b));
  EXPECT_LT(middle(a), 2.5 * 0.08);
  // A flat disk has no depth: not recentred.
  TriMesh flat = test::makeDisk(24, 6);
  auto g = oGridLayout(flat, boundary_loops(flat)[0], std::nullopt);
  ASSERT_TRUE(g) << g.error;
  EXPECT_FALSE(g.value.frame.centre_deepest);
}

// A gently curved square sheet (n x n cells, split into triangles): one boundary loop with
// 4 corners (90 degree turns), no sharp edge: a B-Rep face.
TriMesh sheet(int n, double bend) {
  TriMesh m;
  std::vector<OpenMesh::VertexHandle> v;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = double(i) / n, y = double(j) / n;
      v.push_back(m.add_vertex(Vec3(1.3 * x, y, bend * std::sin(M_PI * x) * (0.5 + 0.5 * y))));
    }
  auto at = [&](int i, int j) { return v[size_t(j * (n + 1) + i)]; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return m;
}

TEST(DirectLayouts, DiskWithFourRimCornersIsOnePatchAndReplays) {
  TriMesh ref = sheet(12, 0.2);
  FamilyLayout f = layoutReference(ref, coarse(0.1), "sheet");
  EXPECT_EQ(f.layout.nodes.size(), 4u);
  EXPECT_EQ(f.layout.arcs.size(), 4u);
  ASSERT_EQ(f.layout.patches.size(), 1u);
  LayoutCheckOptions o;
  o.expected_euler = 1;
  EXPECT_TRUE(checkLayout(f.layout, o).empty());
  ASSERT_EQ(f.record.disk_frames.size(), 1u);
  EXPECT_EQ(f.record.disk_frames[0].corners.size(), 4u);
  TriMesh other = sheet(14, 0.35);  // another triangulation and shape, same corners' order
  InstanceQuads a = meshInstance(ref, f, "sheet", false);
  InstanceQuads b = meshInstance(other, f, "sheet_bent", false);
  for (const InstanceQuads* q : {&a, &b}) {
    expectCleanQuads(*q);
    EXPECT_GT(q->quality.sj_min, 0.8) << q->name;
    EXPECT_EQ(q->irregular.interior.size(), 0u) << q->name;
  }
  EXPECT_FALSE(firstConnectivityDifference({&a.quads, &b.quads}, {"sheet", "sheet_bent"}));
  // Node k is the same corner on both.
  for (size_t k = 0; k < 4; ++k) EXPECT_LT((a.layout.nodes[k].position - b.layout.nodes[k].position).norm(), 1e-9);
  FamilyLayout g = throughFile(f, "decompose_sheet_layout");
  EXPECT_EQ(g.record.disk_frames[0].corners, f.record.disk_frames[0].corners);
  // A disk without corners cannot follow a one-patch disk: refused by name.
  TriMesh round = test::makeDisk(24, 6);
  const std::string error = replayError(round, f, "round.stl");
  EXPECT_NE(error.find("round.stl: layout replay failed"), std::string::npos) << error;
  EXPECT_NE(error.find("0 corners on the rim"), std::string::npos) << error;
}

TEST(DirectLayouts, FrameRoundTripsThroughTheLayoutFile) {
  TriMesh m = test::makeDisk(24, 6);
  FamilyLayout f = layoutReference(m, coarse(0.1), "disk.stl");
  FamilyLayout g = throughFile(f, "decompose_disk_layout");
  ASSERT_EQ(g.record.disk_frames.size(), 1u);
  EXPECT_EQ(g.record.disk_frames[0].inner, f.record.disk_frames[0].inner);
  EXPECT_EQ(g.record.disk_frames[0].axis, f.record.disk_frames[0].axis);
  EXPECT_EQ(g.record.disk_frames[0].centre_deepest, f.record.disk_frames[0].centre_deepest);
  InstanceQuads a = meshInstance(m, f, "a", false), b = meshInstance(m, g, "b", false);
  EXPECT_EQ(a.quads.positions, b.quads.positions);
}

TEST(DirectLayouts, ReplayWithoutAFrameIsRefusedByName) {
  TriMesh m = test::makeDisk(24, 6);
  FamilyLayout f = layoutReference(m, coarse(0.1), "disk");
  f.record.disk_frames.clear();
  const std::string error = replayError(m, f, "inst_3.stl");
  EXPECT_NE(error.find("inst_3.stl: layout replay failed"), std::string::npos) << error;
  EXPECT_NE(error.find("no O-grid frame"), std::string::npos) << error;
}

TEST(DirectLayouts, FrameNodesFollowTheAxisAndRefuseANormalAxis) {
  TriMesh m = test::makeDisk(24, 6);
  auto loops = boundary_loops(m);
  ASSERT_EQ(loops.size(), 1u);
  auto nodes = loopFrameNodes(m, loops[0], Vec3(1, 0.2, 0.5));
  ASSERT_TRUE(nodes) << nodes.error;
  const Vec3 p0 = position(m, nodes.value[0]), p2 = position(m, nodes.value[2]);
  const Vec3 axis = Vec3(1, 0.2, 0).normalized();
  EXPECT_NEAR(p0.normalized() | axis, 1.0, 1e-3);  // the projected axis
  EXPECT_NEAR(p2.normalized() | axis, -1.0, 1e-3);
  auto bad = loopFrameNodes(m, loops[0], Vec3(0, 0, 1));
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error.find("nearly normal"), std::string::npos) << bad.error;
}

TriMesh scaled(TriMesh m, Vec3 f) {
  for (auto v : m.vertices()) {
    const Vec3 p = m.point(v);
    m.set_point(v, Vec3(f[0] * p[0], f[1] * p[1], f[2] * p[2] + 0.05 * p[0]));
  }
  return m;
}

TEST(DirectLayouts, TorusGetsOnePatchWithNoIrregularNode) {
  TriMesh m = test::makeTorus(24, 12);
  FamilyLayout f = layoutReference(m, coarse(0.1), "torus");
  EXPECT_EQ(f.layout.nodes.size(), 1u);
  EXPECT_EQ(f.layout.arcs.size(), 2u);
  ASSERT_EQ(f.layout.patches.size(), 1u);
  LayoutCheckOptions o;
  o.expected_euler = 0;
  EXPECT_TRUE(checkLayout(f.layout, o).empty());
  EXPECT_EQ(f.layout.nodes[0].valence, 4);
  EXPECT_FALSE(f.layout.nodes[0].irregular);
  ASSERT_EQ(f.record.torus_frames.size(), 1u);
  // The meridian is the short loop: about 2 pi 0.35 long on this torus (minor radius 0.35).
  const auto& meridian = f.layout.arcs[0].polyline;
  double len = 0;
  for (size_t i = 1; i < meridian.size(); ++i) len += (meridian[i] - meridian[i - 1]).norm();
  EXPECT_NEAR(len, 2 * M_PI * 0.35, 0.15);
}

TEST(DirectLayouts, TorusQuadsAreWatertightRegularAndReplayOnAScaledCopy) {
  TriMesh ref = test::makeTorus(32, 16);
  FamilyLayout f = layoutReference(ref, coarse(0.15), "torus");
  TriMesh other = scaled(test::makeTorus(32, 16), Vec3(1.2, 0.9, 1.1));
  InstanceQuads a = meshInstance(ref, f, "torus");
  InstanceQuads b = meshInstance(other, f, "torus_scaled", false);  // the distance is costly under ASan: checked on a
  for (const InstanceQuads* q : {&a, &b}) {
    expectCleanQuads(*q);
    EXPECT_EQ(q->irregular.interior.size() + q->irregular.boundary.size(), 0u) << q->name;
    EXPECT_EQ(q->irregular_nodes, 0u) << q->name;
    const QuadTopology t = analyzeQuadTopology(q->quads);
    EXPECT_TRUE(t.conforming()) << q->name;
    EXPECT_EQ(t.boundary_edges, 0u) << q->name;  // watertight
    EXPECT_EQ(t.euler(), 0) << q->name;
    for (size_t v = 0; v < t.valence.size(); ++v) EXPECT_EQ(t.valence[v], 4u) << q->name << " vertex " << v;
  }
  EXPECT_LT(a.distance.max, 0.02);
  EXPECT_FALSE(firstConnectivityDifference({&a.quads, &b.quads}, {"torus", "torus_scaled"}));
}

TEST(DirectLayouts, TorusFrameRoundTripsAndMissingFrameIsRefused) {
  TriMesh m = test::makeTorus(24, 12);
  FamilyLayout f = layoutReference(m, coarse(0.1), "torus.stl");
  FamilyLayout g = throughFile(f, "decompose_torus_layout");
  ASSERT_EQ(g.record.torus_frames.size(), 1u);
  EXPECT_EQ(g.record.torus_frames[0].base, f.record.torus_frames[0].base);
  InstanceQuads a = meshInstance(m, f, "a", false), b = meshInstance(m, g, "b", false);
  EXPECT_EQ(a.quads.positions, b.quads.positions);
  g.record.torus_frames.clear();
  const std::string error = replayError(m, g, "t_2.stl");
  EXPECT_NE(error.find("t_2.stl: layout replay failed"), std::string::npos) << error;
  EXPECT_NE(error.find("no torus frame"), std::string::npos) << error;
}

}  // namespace
}  // namespace isoquad
