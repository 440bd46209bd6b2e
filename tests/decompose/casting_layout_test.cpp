// A loops-n region end to end (the casting's base faces): the flat plate with six boundary
// loops (outer square, central bore, four holes) is one loops-6 region. Default template
// "sectors" (loops_sectors.h): four radials from the bore to the outer square between the
// holes, each sector an annulus round its hole, O-grid by the annulus waves; meshes without a
// fold and replays on a deformed copy. Template "pants": cut into 4 pants, every pant the
// four-cuboid with a cycle as hub, the annuli carry the nodes across (corner transfer); that
// route still folds quads in the thin strips beside the cycles (refused by name).
#include <gtest/gtest.h>

#include <algorithm>

#include <nlohmann/json.hpp>

#include "decompose/decompose.h"
#include "decompose/cuboid/loops_sectors.h"
#include "family/build_family.h"
#include "family/build_instance.h"
#include "layout/layout_checks.h"
#include "quads/family_checks.h"
#include "support/shapes_holes.h"
#include "surface/harmonic.h"
#include "layout_test_support.h"

namespace isoquad {
namespace {

using OpenMesh::VertexHandle;

TriMesh deformed(TriMesh m) {
  for (auto v : m.vertices()) {
    Vec3 p = m.point(v);
    m.set_point(v, Vec3(1.03 * p[0], 0.98 * p[1], 0.02 * p[0] * p[1]));
  }
  return m;
}

LayoutRequest request() {
  LayoutRequest r;
  r.edge_length = 0.08;
  return r;
}

LayoutRequest pantsRequest() {
  LayoutRequest r = request();
  r.options.templates.loops.scheme = LoopsScheme::Pants;
  r.options.templates.loops.fallback = std::nullopt;
  r.candidates = false;  // the template's scheme, not the better-scoring candidate (family/candidate_layouts.h)
  return r;
}

TEST(CastingLayout, SixLoopPlateGetsFourSectorsAndMeshesWithoutFolds) {
  TriMesh m = test::makeFlatPlateSixLoops(36);
  std::vector<std::string> regions;
  FamilyLayout f = layoutReference(m, request(), "plate6", &regions);
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_NE(regions[0].find("loops-6"), std::string::npos) << regions[0];
  EXPECT_EQ(f.record.region_schemes, std::vector<LoopsScheme>{LoopsScheme::Sectors});
  ASSERT_EQ(f.record.region_sectors.size(), 1u);
  EXPECT_TRUE(f.record.region_pants.empty());
  const SectorsRecord& s = f.record.region_sectors[0];
  EXPECT_EQ(s.holes.size(), 4u);
  // The outer square is the longest loop, the bore the next.
  EXPECT_GT(f.record.loops[size_t(s.outer)].length, f.record.loops[size_t(s.inner)].length);
  for (int h : s.holes) EXPECT_GT(f.record.loops[size_t(s.inner)].length, f.record.loops[size_t(h)].length);
  LayoutCheckOptions o;
  o.expected_euler = 2 - 6;
  EXPECT_TRUE(checkLayout(f.layout, o).empty());
  EXPECT_EQ(f.layout.patches.size(), 16u);  // 4 sectors, an O-grid of 4 patches each
  size_t on_boundary = 0;
  for (auto& n : f.layout.nodes) on_boundary += n.on_boundary;
  EXPECT_EQ(on_boundary, 24u);  // 4 on the bore, 4 on the outer square, 4 on each hole
  TriMesh again = test::makeFlatPlateSixLoops(36);
  InstanceQuads q = meshInstance(again, f, "plate6");
  EXPECT_EQ(q.quality.pure_quad_ratio, 1.0);
  EXPECT_EQ(q.quality.inverted, 0u);
  EXPECT_GT(q.quality.sj_min, 0.3);
}

TEST(CastingLayout, SectorsReplayOnADeformedPlateWithIdenticalConnectivity) {
  TriMesh ref = test::makeFlatPlateSixLoops(36);
  FamilyLayout f = layoutReference(ref, request(), "plate6");
  const std::string path = std::string(ISOQUAD_TEST_OUT) + "/decompose_plate6_sectors_layout.json";
  saveFamilyLayout(f, path);
  FamilyLayout g = loadFamilyLayout(path);
  ASSERT_EQ(g.record.region_sectors.size(), 1u);
  EXPECT_EQ(g.record.region_sectors[0].holes, f.record.region_sectors[0].holes);
  TriMesh again = test::makeFlatPlateSixLoops(36);
  TriMesh other = deformed(test::makeFlatPlateSixLoops(36));
  InstanceQuads a = meshInstance(again, g, "plate6");
  InstanceQuads b = meshInstance(other, g, "plate6_deformed");
  EXPECT_EQ(b.quality.pure_quad_ratio, 1.0);
  EXPECT_EQ(b.quality.inverted, 0u);
  EXPECT_FALSE(firstConnectivityDifference({&a.quads, &b.quads}, {"plate6", "plate6_deformed"}));
}

TEST(CastingLayout, SectorsReplayRefusesHolesInAnotherOrder) {
  TriMesh ref = test::makeFlatPlateSixLoops(36);
  FamilyLayout f = layoutReference(ref, request(), "plate6");
  FamilyLayout g = f;
  auto& holes = g.record.region_sectors[0].holes;
  std::swap(holes[1], holes[2]);
  TriMesh other = test::makeFlatPlateSixLoops(36);
  const std::string e = test::replayError(other, g, "plate6_b.stl");
  EXPECT_NE(e.find("plate6_b.stl"), std::string::npos) << e;
  EXPECT_NE(e.find("in another order than on the reference"), std::string::npos) << e;
}

// Seen from a corner hole, the bore and the opposite hole lie at one angle: no radial fits
// between them, and the error says which holes.
TEST(CastingLayout, SectorsNeedTheHolesAtDisjointAngles) {
  TriMesh m = test::makeFlatPlateSixLoops(36);
  auto loops = boundary_loops(m);
  ASSERT_EQ(loops.size(), 6u);
  auto length = [&](const std::vector<int>& l) {
    double s = 0;
    for (size_t i = 0; i < l.size(); ++i) s += (m.point(VertexHandle(l[i])) - m.point(VertexHandle(l[(i + 1) % l.size()]))).norm();
    return s;
  };
  std::sort(loops.begin(), loops.end(), [&](auto& a, auto& b) { return length(a) > length(b); });
  // loops[0]: the outer square, [1]: the bore, [2..5]: the holes.
  std::vector<std::vector<int>> holes{loops[1], loops[3], loops[4], loops[5]};
  auto r = sectorRadials(m, loops[2], loops[0], holes, "plate6");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error.find("overlap in angle round the inner loop"), std::string::npos) << r.error;
  auto good = sectorRadials(m, loops[1], loops[0], {loops[2], loops[3], loops[4], loops[5]}, "plate6");
  ASSERT_TRUE(good) << good.error;
  EXPECT_EQ(good.value.radials.size(), 4u);
  EXPECT_EQ(good.value.hole_order[0], 0);
}

// A sphere with holes on four cube faces: seen round any hole's axis the others are not at
// disjoint angles inside a flat face, so the reference falls back to pants and says why.
TEST(CastingLayout, SectorsFallBackToPantsWhereTheyDoNotApply) {
  TriMesh m = test::makeSphereWithHoles(8, test::centredHoles(8, 4));
  std::vector<std::string> regions;
  FamilyLayout f = layoutReference(m, request(), "sphere4", &regions);
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_NE(regions[0].find("(sectors do not apply: "), std::string::npos) << regions[0];
  EXPECT_NE(regions[0].find("; pants instead)"), std::string::npos) << regions[0];
  EXPECT_EQ(f.record.region_schemes, std::vector<LoopsScheme>{LoopsScheme::Pants});
  EXPECT_TRUE(f.record.region_sectors.empty());
  LayoutRequest strict = request();
  strict.options.templates.loops.fallback = std::nullopt;
  strict.candidates = false;  // sectors refused without a fallback, not replaced by the pants candidate
  TriMesh again = test::makeSphereWithHoles(8, test::centredHoles(8, 4));
  try {
    layoutReference(again, strict, "sphere4");
    ADD_FAILURE() << "sectors without a fallback laid out a sphere with four holes";
  } catch (const LayoutError& e) {
    EXPECT_NE(std::string(e.what()).find("sectors round"), std::string::npos) << e.what();
  }
}

TEST(CastingLayout, PantsTemplateGetsFourPantsAndAValidLayout) {
  TriMesh m = test::makeFlatPlateSixLoops(36);
  std::vector<std::string> regions;
  FamilyLayout f = layoutReference(m, pantsRequest(), "plate6", &regions);
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_NE(regions[0].find("loops-6"), std::string::npos) << regions[0];
  EXPECT_EQ(f.record.region_schemes, std::vector<LoopsScheme>{LoopsScheme::Pants});
  ASSERT_EQ(f.record.region_pants.size(), 1u);
  EXPECT_EQ(f.record.region_pants[0].steps.size(), 3u);  // 6 loops -> 4 pants, 3 cycles
  ASSERT_EQ(f.record.pant_hubs.size(), 4u);
  for (int h : f.record.pant_hubs) EXPECT_LT(h, 9) << "a hub is one of the 6 loops or the 3 cycles";
  for (auto& s : f.record.pant_schemes) EXPECT_EQ(s, PantScheme::FourCuboid);
  LayoutCheckOptions o;
  o.expected_euler = 2 - 6;  // a sphere with six holes
  EXPECT_TRUE(checkLayout(f.layout, o).empty());
  EXPECT_EQ(layoutEulerCharacteristic(f.layout), -4);
  // Every loop ends with 4 nodes: the 6 boundary loops hold 24 of the layout's nodes.
  size_t on_boundary = 0;
  for (auto& n : f.layout.nodes) on_boundary += n.on_boundary;
  EXPECT_EQ(on_boundary, 24u);
}

// The pants layout round-trips through layout.json; meshing it folds quads along the smooth
// hubs' junction squares (the thin strips beside the cycles), and a folded mesh is refused by
// name, never written. When the fold is fixed this test fails: assert pure, unfolded quads then.
TEST(CastingLayout, PantsLayoutRoundTripsAndFoldedQuadsAreRefused) {
  TriMesh ref = test::makeFlatPlateSixLoops(36);
  FamilyLayout f = layoutReference(ref, pantsRequest(), "plate6");
  const std::string path = std::string(ISOQUAD_TEST_OUT) + "/decompose_plate6_layout.json";
  saveFamilyLayout(f, path);
  FamilyLayout g = loadFamilyLayout(path);
  ASSERT_EQ(g.record.region_pants.size(), 1u);
  EXPECT_EQ(g.record.region_schemes, std::vector<LoopsScheme>{LoopsScheme::Pants});
  EXPECT_EQ(g.options.templates.loops.scheme, LoopsScheme::Pants);  // the family's templates travel with it
  EXPECT_FALSE(g.options.templates.loops.fallback.has_value());
  EXPECT_EQ(g.record.pant_hubs, f.record.pant_hubs);
  EXPECT_EQ(g.record.pant_levels, f.record.pant_levels);
  TriMesh again = test::makeFlatPlateSixLoops(36);
  try {
    meshInstance(again, g, "plate6");
    ADD_FAILURE() << "the six-loop plate meshed without folds: strengthen this test";
  } catch (const LayoutError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("plate6: "), std::string::npos) << what;
    EXPECT_NE(what.find("quads are inverted (scaled Jacobian <= 0): the layout folds on this instance"), std::string::npos) << what;
  }
}

TEST(CastingLayout, ReplayOnAnotherTopologyNamesTheInstance) {
  TriMesh ref = test::makeFlatPlateSixLoops(36);
  FamilyLayout f = layoutReference(ref, pantsRequest(), "plate6");
  FamilyLayout g = f;
  g.record.region_pants.clear();
  TriMesh other = test::makeFlatPlateSixLoops(36);
  const std::string e = test::replayError(other, g, "plate6_b.stl");
  EXPECT_NE(e.find("plate6_b.stl"), std::string::npos) << e;
  EXPECT_NE(e.find("records no pants decomposition"), std::string::npos) << e;
  g.record.region_schemes.clear();
  const std::string e2 = test::replayError(other, g, "plate6_b.stl");
  EXPECT_NE(e2.find("1 loops-n regions, the layout records the schemes of 0"), std::string::npos) << e2;
}

// Layouts written before the sectors scheme (no region_schemes) replay as pants; a sectors
// record naming no mesh loop is refused.
TEST(CastingLayout, RecordSchemesDefaultToPantsAndSectorLoopsAreChecked) {
  TriMesh ref = test::makeFlatPlateSixLoops(36);
  FamilyLayout p = layoutReference(ref, pantsRequest(), "plate6");
  nlohmann::json j = recordToJson(p.record);
  j.erase("region_schemes");
  j.erase("region_sectors");
  auto old = recordFromJson(j, "old.json");
  ASSERT_TRUE(old) << old.error;
  EXPECT_EQ(old.value.region_schemes, std::vector<LoopsScheme>{LoopsScheme::Pants});
  FamilyLayout s = layoutReference(ref, request(), "plate6");
  nlohmann::json k = recordToJson(s.record);
  auto back = recordFromJson(k, "s.json");
  ASSERT_TRUE(back) << back.error;
  EXPECT_EQ(back.value.region_sectors[0].holes, s.record.region_sectors[0].holes);
  k["region_sectors"][0]["inner"] = 6;  // 6 loops: ids 0..5
  auto bad = recordFromJson(k, "s.json");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error.find("s.json: a sectors record names loop 6, not a mesh loop"), std::string::npos) << bad.error;
  k["region_schemes"] = {"sectors", "sectors"};
  auto twice = recordFromJson(k, "s.json");
  ASSERT_FALSE(twice);
  EXPECT_NE(twice.error.find("region_schemes names 2 sector"), std::string::npos) << twice.error;
}

TEST(CastingLayout, RecordWithAHubBeyondTheCyclesIsRefused) {
  TriMesh ref = test::makeFlatPlateSixLoops(36);
  FamilyLayout f = layoutReference(ref, pantsRequest(), "plate6");
  nlohmann::json j = recordToJson(f.record);
  j["pant_hubs"][0] = 9;  // 6 loops + 3 cycles: ids 0..8
  auto r = recordFromJson(j, "x.json");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error.find("x.json: pant hub 9 names no loop or pants cycle"), std::string::npos) << r.error;
  j["pant_hubs"][0] = 8;
  EXPECT_TRUE(recordFromJson(j, "x.json"));
}

TEST(CastingLayout, ConcentricLoopsMatchByCentroidAndLength) {
  const Vec3 c(1, 2, 3);  // a rim around a bore: one centroid, two sizes
  auto m = matchByCentroidAndLength({c, c}, {10.0, 20.0}, {c + Vec3(0.1, 0, 0), c}, {20.5, 10.2});
  ASSERT_TRUE(m) << m.error;
  EXPECT_EQ(m.value, (std::vector<int>{1, 0}));
  auto bad = matchByCentroidAndLength({c, c + Vec3(50, 0, 0)}, {10.0, 10.0}, {c, c}, {10.0, 11.0});
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error.find("loop 0 (centroid 1 2 3, length 10) is the nearest to both reference loops 0 and 1"), std::string::npos)
      << bad.error;
}

TEST(CastingLayout, CoaxialRimsThatShiftMatchOneToOne) {
  // Two rims on one axis, 2 apart, radius about 3 (a recess's top and floor): on the instance both
  // sit 1.5 higher, so the lower one is nearest to both reference rims; the one-to-one matching
  // of least cost pairs them in order.
  const Vec3 a(0, 0, 0), b(0, 0, 2), up(0, 0, 1.5);
  auto m = matchByCentroidAndLength({a + up, b + up}, {18.0, 19.0}, {a, b}, {18.5, 18.5});
  ASSERT_TRUE(m) << m.error;
  EXPECT_EQ(m.value, (std::vector<int>{0, 1}));
  // The same with the candidates given the other way round.
  auto swapped = matchByCentroidAndLength({b + up, a + up}, {19.0, 18.0}, {a, b}, {18.5, 18.5});
  ASSERT_TRUE(swapped) << swapped.error;
  EXPECT_EQ(swapped.value, (std::vector<int>{1, 0}));
}

}  // namespace
}  // namespace isoquad
