// The four-cuboid pant scheme on a smooth pant: 15 patches, the central cuboid's 4 corners
// that touch two glued faces have valence 5, eq. (3) holds; replayed on a stretched pant it
// gives pure quads with identical connectivity. Templates and record carry the scheme.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "decompose/decompose.h"
#include "decompose/loops.h"
#include "decompose/cuboid/pant_four_cuboid.h"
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
  r.options.templates.pant.scheme = PantScheme::FourCuboid;
  r.candidates = false;  // the template's scheme, not the better-scoring candidate (family/candidate_layouts.h)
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
  EXPECT_EQ(f.record.pant_schemes[0], PantScheme::FourCuboid);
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
  hubRing.templates.pant.scheme = PantScheme::HubRing;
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
  EXPECT_EQ(back.value.pant_schemes, std::vector<PantScheme>{PantScheme::HubRing});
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
  EXPECT_EQ(t.value.pant.scheme, PantScheme::FourCuboid);
  EXPECT_DOUBLE_EQ(t.value.pant.hub_square_level, 0.3);
  doc["templates"][0]["hub_square_level"] = 0.9;
  t = parseTemplates(doc, "mine.json");
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error.find("mine.json: templates[0].hub_square_level must lie in"), std::string::npos) << t.error;
}


// Feature points (the paper's set C, user-picked; config "feature_points"): 4 points near the
// hub set the hub square's corners, the fractions they give are returned for the record, and
// the fractions alone put the corners at the same places again (the replay on an instance).
// On the loop itself (a sharp junction's case) and on a smooth hub's iso-curve square.
TEST(FourCuboid, FeaturePointsMoveTheHubCornersAndTheirFractionsReplayThem) {
  TriMesh m = test::makePants(12);
  auto loops = boundary_loops(m);
  for (bool on_loop : {true, false}) {
    FourCuboidOptions moved;
    moved.corner_fractions = {0.15, 0.2};
    auto target = fourCuboid(m, loops[0], loops[1], loops[2], on_loop, moved);
    ASSERT_TRUE(target.ok()) << target.error;
    FourCuboidOptions picked;
    for (int i = 0; i < 4; ++i) picked.corner_points.push_back(position(m, target.value.nodes[size_t(i)]));
    auto got = fourCuboid(m, loops[0], loops[1], loops[2], on_loop, picked);
    ASSERT_TRUE(got.ok()) << got.error;
    // Nearest hub vertices and the mean g per side: within a few percent of the square.
    EXPECT_NEAR(got.value.corner_fractions[0], 0.15, 0.03) << on_loop;
    EXPECT_NEAR(got.value.corner_fractions[1], 0.2, 0.03) << on_loop;
    const auto def = fourCuboid(m, loops[0], loops[1], loops[2], on_loop);
    ASSERT_TRUE(def.ok()) << def.error;
    EXPECT_EQ(def.value.corner_fractions, (std::array<double, 2>{0.25, 0.25}));
    for (int i = 0; i < 4; ++i) {
      const Vec3 p = position(m, got.value.nodes[size_t(i)]);
      // Nearer the picked point than the quarter-length rule's corner is.
      EXPECT_LT((p - picked.corner_points[size_t(i)]).norm(), (position(m, def.value.nodes[size_t(i)]) - picked.corner_points[size_t(i)]).norm())
          << "corner " << i << (on_loop ? " on the loop" : " on the iso-curve square");
    }
    // The paper-maps construction (smooth hub: its leg maps U_T1, U_T2 on this pant; on the
    // loop itself the flanged pant's U_T1 flips with these corners) takes the same corners C
    // and keeps their fractions.
    if (!on_loop) {
      FourCuboidOptions paper = picked;
      paper.construction = CuboidConstruction::PaperMaps;
      auto by_maps = fourCuboid(m, loops[0], loops[1], loops[2], on_loop, paper);
      ASSERT_TRUE(by_maps.ok()) << by_maps.error;
      EXPECT_EQ(by_maps.value.corner_fractions, got.value.corner_fractions);
      for (int i = 0; i < 4; ++i)
        EXPECT_LT((position(m, by_maps.value.nodes[size_t(i)]) - position(m, got.value.nodes[size_t(i)])).norm(), 1e-9) << i;
    }
    FourCuboidOptions replay;
    replay.corner_fractions = got.value.corner_fractions;
    auto again = fourCuboid(m, loops[0], loops[1], loops[2], on_loop, replay);
    ASSERT_TRUE(again.ok()) << again.error;
    for (int i = 0; i < 8; ++i)
      EXPECT_LT((position(m, again.value.nodes[size_t(i)]) - position(m, got.value.nodes[size_t(i)])).norm(), 1e-9) << i;
  }
}

TEST(FourCuboid, FeaturePointsThatCannotBeCornersAreRefusedWithTheReason) {
  TriMesh m = test::makePants(8);
  auto loops = boundary_loops(m);
  FourCuboidOptions three;
  three.corner_points = {Vec3(0, 0, 1), Vec3(0, 1, 1), Vec3(1, 0, 1)};
  auto r = fourCuboid(m, loops[0], loops[1], loops[2], true, three);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error.find("3 feature points for the hub square's corners, it takes 4"), std::string::npos) << r.error;
  FourCuboidOptions one_place;
  const Vec3 p = m.point(OpenMesh::VertexHandle(loops[0][0]));
  one_place.corner_points = {p, p, p, p};
  r = fourCuboid(m, loops[0], loops[1], loops[2], true, one_place);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error.find("each needs more than 0.05"), std::string::npos) << r.error;
}

// Through the builder: the config's points near the hub loop move the corners, the record keeps
// A sphere with holes has no band of negative curvature: "auto" keeps the fixed level (and
// records 0, which old layout files also read as), "curvature" is a named error.
TEST(FourCuboid, HubSquareFromCurvatureNeedsNegativeCurvature) {
  TriMesh m = test::makePants(8);
  FamilyLayout f = layoutReference(m, fourCuboidRequest(), "pants");
  ASSERT_EQ(f.record.pant_square_curvature, std::vector<int>{0});
  nlohmann::json j = recordToJson(f.record);
  EXPECT_EQ(j.at("pant_square_curvature"), nlohmann::json::array({0}));
  j.erase("pant_square_curvature");
  auto back = recordFromJson(j, "old.json");
  ASSERT_TRUE(back.ok()) << back.error;
  EXPECT_EQ(back.value.pant_square_curvature, std::vector<int>{0});
  j["pant_square_curvature"] = {0, 1};
  back = recordFromJson(j, "bad.json");
  ASSERT_FALSE(back.ok());
  EXPECT_NE(back.error.find("bad.json: pant_square_curvature and pant_hubs differ in length"), std::string::npos) << back.error;
  LayoutRequest r = fourCuboidRequest();
  r.options.templates.pant.hub_square = HubSquare::Curvature;
  std::string error;
  try {
    layoutReference(m, r, "pants_7.stl");
  } catch (const LayoutError& e) {
    error = e.what();
  }
  EXPECT_NE(error.find("pants_7.stl"), std::string::npos) << error;
  EXPECT_NE(error.find("no band of concentrated negative Gaussian curvature"), std::string::npos) << error;
}

// the fractions (layout.json round trip; old files: 1/4), a stretched instance replays them
// with identical connectivity; a point that no hub takes is refused, not ignored.
TEST(FourCuboid, ConfigFeaturePointsAreRecordedAndReplayed) {
  TriMesh ref = test::makePants(12);
  LayoutRequest plain = fourCuboidRequest();
  FamilyLayout f0 = layoutReference(ref, plain, "pants");
  ASSERT_EQ(f0.record.pant_hubs.size(), 1u);
  const int hub = f0.record.pant_hubs[0];
  auto loops = boundary_loops(ref);
  // The hub's loop among the boundary loops: the one nearest to the recorded centroid.
  size_t h = 0;
  for (size_t k = 0; k < loops.size(); ++k)
    if ((loopShape(ref, loops[k]).centroid - f0.record.loops[size_t(hub)].centroid).norm() <
        (loopShape(ref, loops[h]).centroid - f0.record.loops[size_t(hub)].centroid).norm())
      h = k;
  std::vector<int> others;
  for (size_t k = 0; k < loops.size(); ++k)
    if (k != h) others.push_back(int(k));
  FourCuboidOptions moved;
  moved.corner_fractions = {0.2, 0.3};
  auto target = fourCuboid(ref, loops[h], loops[size_t(others[0])], loops[size_t(others[1])], false, moved);
  ASSERT_TRUE(target.ok()) << target.error;
  LayoutRequest r = fourCuboidRequest();
  for (int i = 0; i < 4; ++i) r.options.feature_points.push_back(position(ref, target.value.nodes[size_t(i)]));
  FamilyLayout f = layoutReference(ref, r, "pants");
  ASSERT_EQ(f.record.pant_corner_fractions.size(), 1u);
  EXPECT_NEAR(f.record.pant_corner_fractions[0][0], 0.2, 0.02);
  EXPECT_NEAR(f.record.pant_corner_fractions[0][1], 0.3, 0.02);
  auto back = recordFromJson(recordToJson(f.record), "layout.json");
  ASSERT_TRUE(back.ok()) << back.error;
  EXPECT_EQ(back.value.pant_corner_fractions, f.record.pant_corner_fractions);
  nlohmann::json old = recordToJson(f.record);
  old.erase("pant_corner_fractions");
  back = recordFromJson(old, "old.json");
  ASSERT_TRUE(back.ok()) << back.error;
  EXPECT_EQ(back.value.pant_corner_fractions, (std::vector<std::array<double, 2>>{{0.25, 0.25}}));
  TriMesh other = test::stretched(test::makePants(12));
  InstanceQuads a = meshInstance(ref, f, "pants", false);
  InstanceQuads b = meshInstance(other, f, "pants_stretched", false);
  EXPECT_EQ(b.quality.pure_quad_ratio, 1.0);
  EXPECT_EQ(b.quality.inverted, 0u);
  EXPECT_FALSE(firstConnectivityDifference({&a.quads, &b.quads}, {"pants", "pants_stretched"}));
  // A point nearest another loop (a leg's rim) is no hub's: refused by name.
  LayoutRequest stray = r;
  stray.options.feature_points.push_back(ref.point(OpenMesh::VertexHandle(loops[size_t(others[0])][0])));
  std::string error;
  try {
    layoutReference(ref, stray, "pants_9.stl");
  } catch (const LayoutError& e) {
    error = e.what();
  }
  EXPECT_NE(error.find("feature point 4"), std::string::npos) << error;
  EXPECT_NE(error.find("which is no pant's hub: it would be ignored"), std::string::npos) << error;
}

}  // namespace
}  // namespace isoquad
