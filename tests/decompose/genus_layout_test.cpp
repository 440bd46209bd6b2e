// Genus-g regions in `layout` (issue 7, "What remains" (3)): smooth closed genus-2 and
// genus-3 surfaces and a punched torus are cut along their handle loops, the genus-0
// remainder into pants, and go through the pants' four-cuboids and the annulus waves to
// quads; the choices replay on a
// stretched copy (handle loops matched in bounding-box coordinates) and on another
// triangulation with identical connectivity, and through layout.json. An instance that cannot
// follow, or a layout written without the handle record, is refused by name.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "decompose/decompose.h"
#include "family/build_instance.h"
#include "family/replay_layout.h"
#include "layout/layout_checks.h"
#include "mesh/sharp_features.h"
#include "mesh/topology.h"
#include "quads/family_checks.h"
#include "support/shapes.h"
#include "layout_test_support.h"
#include "support/shapes_genus.h"

namespace isoquad {
namespace {

using test::coarse;
using test::replayError;

void expectCleanQuads(const InstanceQuads& q) {
  EXPECT_EQ(q.quality.pure_quad_ratio, 1.0) << q.name;
  EXPECT_EQ(q.quality.inverted, 0u) << q.name;
  EXPECT_EQ(q.flipped, 0u) << q.name;
  EXPECT_GT(q.quality.sj_min, 0.3) << q.name;
}

TEST(GenusLayout, SmoothGenus2FixtureIsSmoothAndOfGenus2) {
  TriMesh m = test::makeSmoothGenus2();
  Topology t = computeTopology(m);
  EXPECT_EQ(t.genus, 2);
  EXPECT_TRUE(t.boundaries.empty());
  FeatureGraph fg = detectSharpFeatures(m, FeatureOptions{});
  EXPECT_TRUE(fg.curves.empty());
  EXPECT_TRUE(fg.corners.empty());
}

TEST(GenusLayout, SmoothGenus2ClosedGetsTwoPantsAndPureQuads) {
  TriMesh m = test::makeSmoothGenus2();
  std::vector<std::string> regions;
  FamilyLayout f = layoutReference(m, coarse(0.12), "genus2", &regions);
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_NE(regions[0].find("genus-2-loops-0"), std::string::npos) << regions[0];
  ASSERT_EQ(f.record.region_handles.size(), 1u);
  EXPECT_EQ(f.record.region_handles[0].loops.size(), 2u);
  EXPECT_EQ(f.record.region_handles[0].boundary_loop.size(), 4u);  // 2g + b
  EXPECT_EQ(f.record.region_handles[0].pants.steps.size(), 1u);    // 4 boundaries: one cycle, 2 pants
  EXPECT_EQ(f.record.pant_hubs.size(), 2u);                        // 2g + b - 2 pants, a four-cuboid each
  LayoutCheckOptions o;
  o.expected_euler = -2;
  const auto problems = checkLayout(f.layout, o);
  EXPECT_TRUE(problems.empty()) << problems.front();
  InstanceQuads q = meshInstance(m, f, "genus2", false);
  expectCleanQuads(q);
}

// The family layout `f` written to layout.json under ISOQUAD_TEST_OUT and read back.
FamilyLayout throughFile(const FamilyLayout& f, const std::string& stem) {
  const std::string path = std::string(ISOQUAD_TEST_OUT) + "/" + stem + ".json";
  saveFamilyLayout(f, path);
  return loadFamilyLayout(path);
}

TEST(GenusLayout, SmoothGenus2ReplaysOnAStretchedCopyWithIdenticalConnectivity) {
  TriMesh ref = test::makeSmoothGenus2();
  FamilyLayout f = throughFile(layoutReference(ref, coarse(0.12), "genus2"), "decompose_genus2_layout");
  ASSERT_EQ(f.record.region_handles.size(), 1u);
  TriMesh other = test::stretched(test::makeSmoothGenus2());
  InstanceQuads a = meshInstance(ref, f, "genus2", false);
  InstanceQuads b = meshInstance(other, f, "genus2_stretched", false);
  for (const InstanceQuads* q : {&a, &b}) {
    expectCleanQuads(*q);
    EXPECT_GT(q->quality.sj_mean, 0.8) << q->name;
  }
  EXPECT_FALSE(firstConnectivityDifference({&a.quads, &b.quads}, {"genus2", "genus2_stretched"}));
  // Node k is the same place on both (within the stretch: x * 1.1, z + 0.05 x).
  for (size_t k = 0; k < a.layout.nodes.size(); ++k) {
    const Vec3 p = a.layout.nodes[k].position;
    EXPECT_LT((Vec3(1.1 * p[0], 0.95 * p[1], p[2] + 0.05 * p[0]) - b.layout.nodes[k].position).norm(), 0.3) << "node " << k;
  }
}

// Another triangulation (6 cells per unit, not 5), turned half round z (the shape maps onto
// itself): the handle loops found again run the other way round; turned to the reference's
// direction, each side keeps its id, the nodes their places and the quads their connectivity
// (without the turn the sides swap and the nodes land elsewhere).
TEST(GenusLayout, SmoothGenus2ReplaysOnAnotherTriangulation) {
  TriMesh ref = test::makeSmoothGenus2(5);
  FamilyLayout f = layoutReference(ref, coarse(0.12), "genus2");
  TriMesh other = test::makeSmoothGenus2(6);
  for (auto v : other.vertices()) {
    const Vec3 p = other.point(v);
    other.set_point(v, Vec3(5.0 - p[0], 3.0 - p[1], p[2]));
  }
  InstanceQuads a = meshInstance(ref, f, "genus2", false);
  InstanceQuads b = meshInstance(other, f, "genus2_fine", false);
  expectCleanQuads(a);
  expectCleanQuads(b);
  EXPECT_FALSE(firstConnectivityDifference({&a.quads, &b.quads}, {"genus2", "genus2_fine"}));
  for (size_t k = 0; k < a.layout.nodes.size(); ++k)
    EXPECT_LT((a.layout.nodes[k].position - b.layout.nodes[k].position).norm(), 0.3) << "node " << k;
}

TEST(GenusLayout, SmoothGenus3ClosedGetsFourPantsAndReplays) {
  TriMesh ref = test::makeSmoothHoledSlab(3);
  FamilyLayout f = layoutReference(ref, coarse(0.15), "genus3");
  ASSERT_EQ(f.record.region_handles.size(), 1u);
  EXPECT_EQ(f.record.region_handles[0].loops.size(), 3u);
  EXPECT_EQ(f.record.region_handles[0].pants.steps.size(), 3u);  // 6 boundaries: 3 cycles, 4 pants
  EXPECT_EQ(f.record.pant_hubs.size(), 4u);
  LayoutCheckOptions o;
  o.expected_euler = -4;
  const auto problems = checkLayout(f.layout, o);
  EXPECT_TRUE(problems.empty()) << problems.front();
  TriMesh other = test::stretched(test::makeSmoothHoledSlab(3));
  InstanceQuads a = meshInstance(ref, f, "genus3", false);
  InstanceQuads b = meshInstance(other, f, "genus3_stretched", false);
  expectCleanQuads(a);
  expectCleanQuads(b);
  EXPECT_FALSE(firstConnectivityDifference({&a.quads, &b.quads}, {"genus3", "genus3_stretched"}));
}

TEST(GenusLayout, PunchedTorusIsOnePantAfterItsHandleLoop) {
  TriMesh ref = test::makePunchedTorus(32, 16);
  std::vector<std::string> regions;
  FamilyLayout f = layoutReference(ref, coarse(0.1), "punched", &regions);
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_NE(regions[0].find("genus-1-loops-1"), std::string::npos) << regions[0];
  ASSERT_EQ(f.record.region_handles.size(), 1u);
  EXPECT_EQ(f.record.region_handles[0].loops.size(), 1u);
  EXPECT_EQ(f.record.region_handles[0].boundary_loop.size(), 3u);  // the hole and the loop's two sides
  EXPECT_TRUE(f.record.region_handles[0].pants.steps.empty());     // one pant: no pants step
  EXPECT_EQ(f.record.pant_hubs.size(), 1u);
  LayoutCheckOptions o;
  o.expected_euler = -1;
  const auto problems = checkLayout(f.layout, o);
  EXPECT_TRUE(problems.empty()) << problems.front();
  TriMesh other = test::stretched(test::makePunchedTorus(32, 16));
  InstanceQuads a = meshInstance(ref, f, "punched", false);
  InstanceQuads b = meshInstance(other, f, "punched_stretched", false);
  expectCleanQuads(a);
  expectCleanQuads(b);
  EXPECT_FALSE(firstConnectivityDifference({&a.quads, &b.quads}, {"punched", "punched_stretched"}));
}

TEST(GenusLayout, ReplayFailuresAreNamed) {
  TriMesh ref = test::makeSmoothGenus2();
  FamilyLayout f = layoutReference(ref, coarse(0.12), "genus2");
  // A torus has other regions than the reference: refused before any handle loop.
  TriMesh torus = test::makeTorus(24, 12);
  std::string error = replayError(torus, f, "torus_7.stl");
  EXPECT_NE(error.find("torus_7.stl: layout replay failed"), std::string::npos) << error;
  EXPECT_NE(error.find("feature regions differ"), std::string::npos) << error;
  // A handle loop moved far from where the instance has one: named, with the loop.
  FamilyLayout moved = f;
  for (Vec3& p : moved.record.region_handles[0].loops[1].points) p += Vec3(0, 5, 0);
  moved.record.region_handles[0].loops[1].centroid += Vec3(0, 5, 0);
  error = replayError(ref, moved, "genus2_9.stl");
  EXPECT_NE(error.find("genus2_9.stl: layout replay failed"), std::string::npos) << error;
  EXPECT_NE(error.find("reference handle loop 1: no loop near it"), std::string::npos) << error;
  // A layout written before genus-g regions were cut along handle loops.
  FamilyLayout old = f;
  old.record.region_handles.clear();
  error = replayError(ref, old, "genus2_3.stl");
  EXPECT_NE(error.find("genus2_3.stl: layout replay failed"), std::string::npos) << error;
  EXPECT_NE(error.find("rerun 'isoquad layout'"), std::string::npos) << error;
}

TEST(GenusLayout, HandleRecordRoundTripsAndBadRecordsAreRefused) {
  TriMesh ref = test::makeSmoothGenus2();
  FamilyLayout f = layoutReference(ref, coarse(0.12), "genus2");
  const nlohmann::json j = recordToJson(f.record);
  auto back = recordFromJson(j, "layout.json");
  ASSERT_TRUE(back) << back.error;
  ASSERT_EQ(back.value.region_handles.size(), 1u);
  const HandleRegionRecord &x = f.record.region_handles[0], &y = back.value.region_handles[0];
  EXPECT_EQ(y.boundary_loop, x.boundary_loop);
  EXPECT_EQ(y.boundary_side, x.boundary_side);
  EXPECT_EQ(y.box_lo, x.box_lo);
  EXPECT_EQ(y.box_hi, x.box_hi);
  ASSERT_EQ(y.loops.size(), x.loops.size());
  for (size_t k = 0; k < x.loops.size(); ++k) {
    EXPECT_EQ(y.loops[k].kind, x.loops[k].kind);
    EXPECT_EQ(y.loops[k].points, x.loops[k].points);
    EXPECT_EQ(y.areas[k], x.areas[k]);
  }
  nlohmann::json bad = j;
  bad["region_handles"][0]["boundary_side"] = {0, 1};
  auto e = recordFromJson(bad, "layout.json");
  ASSERT_FALSE(e);
  EXPECT_NE(e.error.find("layout.json: bad \"decomposition\" record: region_handles 0"), std::string::npos) << e.error;
  bad = j;
  bad["region_handles"][0]["loops"][0].erase("area");
  e = recordFromJson(bad, "layout.json");
  ASSERT_FALSE(e);
  EXPECT_NE(e.error.find("region_handles 0"), std::string::npos) << e.error;
}

}  // namespace
}  // namespace isoquad
