// The four-cuboid pant scheme on a smooth pant: 15 patches, the central cuboid's 4 corners
// that touch two glued faces have valence 5, eq. (3) holds; replayed on a stretched pant it
// gives pure quads with identical connectivity. Templates and record carry the scheme.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "decompose/decompose.h"
#include "decompose/pant_four_cuboid.h"
#include "family/build_instance.h"
#include "layout/layout_checks.h"
#include "quads/family_checks.h"
#include "support/shapes.h"
#include "surface/harmonic.h"

namespace isoquad {
namespace {

LayoutRequest fourCuboidRequest() {
  LayoutRequest r;
  r.edge_length = 0.1;
  r.options.templates.pant.scheme = "four-cuboid";
  return r;
}

TEST(FourCuboid, SmoothPantGetsFifteenPatchesAndFourValenceFiveNodes) {
  TriMesh m = test::makePants(8);
  FamilyLayout f = layoutReference(m, fourCuboidRequest(), "pants");
  // 8 cube corners + 4 nodes on each of the 3 boundary loops; 3 free faces + 4 sides per branch.
  EXPECT_EQ(f.layout.nodes.size(), 20u);
  EXPECT_EQ(f.layout.patches.size(), 15u);
  LayoutCheckOptions o;
  o.expected_euler = -1;
  auto problems = checkLayout(f.layout, o);
  EXPECT_TRUE(problems.empty()) << problems.front();
  EXPECT_EQ(layoutEulerCharacteristic(f.layout), -1);
  size_t v5 = 0, interior4 = 0, boundary3 = 0, irregular = 0;
  for (auto& n : f.layout.nodes) {
    irregular += n.irregular;
    if (n.on_boundary) boundary3 += n.valence == 3;
    else v5 += n.valence == 5, interior4 += n.valence == 4;
  }
  EXPECT_EQ(v5, 4u);
  EXPECT_EQ(interior4, 4u);
  EXPECT_EQ(boundary3, 12u);
  EXPECT_EQ(irregular, 4u);
  ASSERT_EQ(f.record.pant_schemes.size(), 1u);
  EXPECT_EQ(f.record.pant_schemes[0], "four-cuboid");
}

TEST(FourCuboid, ReplayOnAStretchedPantGivesIdenticalConnectivity) {
  TriMesh ref = test::makePants(12);
  FamilyLayout f = layoutReference(ref, fourCuboidRequest(), "pants");
  TriMesh other = test::stretched(test::makePants(12));
  InstanceQuads a = meshInstance(ref, f, "pants");
  InstanceQuads b = meshInstance(other, f, "pants_stretched");
  EXPECT_EQ(a.quality.pure_quad_ratio, 1.0);
  EXPECT_EQ(b.quality.pure_quad_ratio, 1.0);
  EXPECT_EQ(a.quality.inverted, 0u);
  EXPECT_EQ(b.quality.inverted, 0u);
  EXPECT_EQ(a.flipped, 0u);
  EXPECT_EQ(b.flipped, 0u);
  EXPECT_GT(a.quality.sj_min, 0.0);
  EXPECT_GT(a.quality.sj_mean, 0.8);
  EXPECT_LT(a.distance.max, 0.01);
  // the only irregular vertices are the four valence-5 corners
  EXPECT_EQ(a.irregular.interior.size() + a.irregular.boundary.size(), 4u);
  EXPECT_FALSE(firstConnectivityDifference({&a.quads, &b.quads}, {"pants", "pants_stretched"}));
}

TEST(FourCuboid, TheRecordReplaysTheSchemeWhateverTheTemplatesSay) {
  TriMesh ref = test::makePants(8);
  FamilyLayout f = layoutReference(ref, fourCuboidRequest(), "pants");
  TriMesh other = test::stretched(test::makePants(8));
  DecomposeOptions hubRing;
  hubRing.templates.pant.scheme = "hub-ring";
  auto replay = decomposeReplay(other, hubRing, f.record);
  ASSERT_TRUE(replay.ok()) << replay.error;
  EXPECT_EQ(replay.value.nodes.size(), 20u);  // 8 cuboid corners + 12 rim nodes (hub-ring would give 10)
  auto own = decomposeReference(other, hubRing);
  ASSERT_TRUE(own.ok()) << own.error;
  EXPECT_EQ(own.value.nodes.size(), 10u);
}

TEST(FourCuboid, RecordJsonCarriesTheSchemeAndOldFilesMeanHubRing) {
  TriMesh ref = test::makePants(8);
  FamilyLayout f = layoutReference(ref, fourCuboidRequest(), "pants");
  nlohmann::json j = recordToJson(f.record);
  auto back = recordFromJson(j, "layout.json");
  ASSERT_TRUE(back.ok()) << back.error;
  EXPECT_EQ(back.value.pant_schemes, f.record.pant_schemes);
  j.erase("pant_schemes");
  back = recordFromJson(j, "old.json");
  ASSERT_TRUE(back.ok()) << back.error;
  EXPECT_EQ(back.value.pant_schemes, std::vector<std::string>{"hub-ring"});
  j["pant_schemes"] = {"five-cuboid"};
  back = recordFromJson(j, "bad.json");
  ASSERT_FALSE(back.ok());
  EXPECT_NE(back.error.find("bad.json: pant scheme 'five-cuboid' is unknown"), std::string::npos) << back.error;
}

// The central cuboid alone: 8 corners, 12 edges, each corner on 3 of them (a cube's graph).
void expectCubeGraph(const FourCuboid& c) {
  ASSERT_EQ(c.arcs.size(), 12u);
  std::vector<int> degree(8, 0);
  size_t hub = 0;
  for (auto& a : c.arcs) {
    ASSERT_NE(a.from, a.to);
    ++degree[size_t(a.from)], ++degree[size_t(a.to)];
    hub += a.on_hub;
    EXPECT_GE(a.curve.points.size(), 2u);
  }
  EXPECT_EQ(hub, 4u);
  for (int d : degree) EXPECT_EQ(d, 3);
}

TEST(FourCuboid, CentralCuboidIsACubeGraphWithASmoothOrABoundaryHub) {
  TriMesh m = test::makePants(8);
  auto loops = boundary_loops(m);
  ASSERT_EQ(loops.size(), 3u);
  auto smooth = fourCuboid(m, loops[0], loops[1], loops[2], false);
  ASSERT_TRUE(smooth.ok()) << smooth.error;
  expectCubeGraph(smooth.value);
  // the hub loop taken as the junction square itself (as for a sharp junction curve)
  auto onLoop = fourCuboid(m, loops[0], loops[1], loops[2], true);
  ASSERT_TRUE(onLoop.ok()) << onLoop.error;
  expectCubeGraph(onLoop.value);
  for (int i = 0; i < 4; ++i) {
    const auto& p = onLoop.value.nodes[size_t(i)];
    EXPECT_TRUE(p.is_vertex() || (p.is_edge() && m.is_boundary(OpenMesh::EdgeHandle(p.index)))) << "corner " << i;
  }
}

TEST(FourCuboid, AHubSquareLevelNearTheOtherLoopsIsRefusedWithTheReason) {
  TriMesh m = test::makePants(8);
  auto loops = boundary_loops(m);
  FourCuboidOptions o;
  o.hub_square_level = 0.999;  // the iso-curve of f3 splits into one loop around each other leg
  auto r = fourCuboid(m, loops[0], loops[1], loops[2], false, o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error.find("closed pieces, expected 1"), std::string::npos) << r.error;
}

TEST(FourCuboid, TemplatesSelectTheSchemeAndCheckItsLevel) {
  auto doc = nlohmann::json::parse(builtinTemplatesJson());
  doc["templates"][0]["scheme"] = "four-cuboid";
  doc["templates"][0]["hub_square_level"] = 0.3;
  auto t = parseTemplates(doc, "mine.json");
  ASSERT_TRUE(t.ok()) << t.error;
  EXPECT_EQ(t.value.pant.scheme, "four-cuboid");
  EXPECT_DOUBLE_EQ(t.value.pant.hub_square_level, 0.3);
  doc["templates"][0]["hub_square_level"] = 0.9;
  t = parseTemplates(doc, "mine.json");
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error.find("mine.json: templates[0].hub_square_level must lie in"), std::string::npos) << t.error;
}

}  // namespace
}  // namespace isoquad
