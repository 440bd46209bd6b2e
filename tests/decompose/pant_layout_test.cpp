// The whole chain on a smooth pant (no sharp features): layout chosen on the reference,
// replayed on a deformed instance (identical connectivity), refused on another topology;
// layout.json round trip; design centre.
#include <gtest/gtest.h>

#include "family/build_family.h"
#include "family/build_instance.h"
#include "layout/arc_counts.h"
#include "layout/layout_checks.h"
#include "quads/family_checks.h"
#include "support/shapes.h"

namespace isoquad {
namespace {

LayoutRequest coarse() {
  LayoutRequest r;
  r.edge_length = 0.1;
  r.options.templates.pant.scheme = PantScheme::HubRing;  // these tests are about hub-ring (the default is four-cuboid)
  r.candidates = false;  // the template's scheme, not the better-scoring four-cuboid (family/candidate_layouts.h)
  return r;
}

TEST(PantLayout, SmoothPantGetsAValidLayout) {
  TriMesh m = test::makePants(8);
  std::vector<std::string> regions;
  FamilyLayout f = layoutReference(m, coarse(), "pants", &regions);
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_NE(regions[0].find("pant"), std::string::npos);
  // hub-ring: 4 hub nodes + 3 arc ends per half; two patches per hub side + one per ring side
  EXPECT_EQ(f.layout.nodes.size(), 10u);
  EXPECT_EQ(f.layout.patches.size(), 6u);
  LayoutCheckOptions o;
  o.expected_euler = -1;
  EXPECT_TRUE(checkLayout(f.layout, o).empty());
  EXPECT_EQ(layoutEulerCharacteristic(f.layout), -1);
  size_t irregular = 0;
  for (auto& n : f.layout.nodes) irregular += n.irregular;
  EXPECT_EQ(irregular, 2u);  // the two ring ends, valence 5 on the hub boundary
}

TEST(PantLayout, ReplayGivesIdenticalConnectivityAndGoodQuads) {
  TriMesh ref = test::makePants(12);
  FamilyLayout f = layoutReference(ref, coarse(), "pants");
  TriMesh other = test::stretched(test::makePants(12));
  InstanceQuads a = meshInstance(ref, f, "pants");
  InstanceQuads b = meshInstance(other, f, "pants_stretched");
  EXPECT_EQ(a.quality.pure_quad_ratio, 1.0);
  EXPECT_EQ(a.quality.inverted, 0u);
  EXPECT_EQ(b.quality.inverted, 0u);
  EXPECT_EQ(a.flipped, 0u);
  EXPECT_EQ(b.flipped, 0u);
  // No folded quad, good on average; the worst quads sit at the ring ends, whose corner arcs
  // meet at acute angles on this coarse sphere-pant (a known weakness of the hub-ring scheme).
  EXPECT_GT(a.quality.sj_min, 0.0);
  EXPECT_GT(b.quality.sj_min, 0.0);
  EXPECT_GT(a.quality.sj_mean, 0.8);
  EXPECT_EQ(a.irregular.interior.size() + a.irregular.boundary.size(), a.irregular_nodes);
  EXPECT_LT(a.distance.max, 0.01);
  EXPECT_FALSE(firstConnectivityDifference({&a.quads, &b.quads}, {"pants", "pants_stretched"}));
  EXPECT_EQ(a.quads.quads.size(), quadCount(f.layout, [&] {
              std::vector<int> c;
              for (auto& arc : f.layout.arcs) c.push_back(arc.count);
              return c;
            }()));
}

TEST(PantLayout, ReplayOnAnotherFeatureGraphNamesTheInstance) {
  TriMesh ref = test::makePants(8);
  FamilyLayout f = layoutReference(ref, coarse(), "pants");
  TriMesh cyl = test::makeCylinder();
  try {
    meshInstance(cyl, f, "inst_07.stl");
    FAIL() << "a cylinder replayed a pant layout";
  } catch (const LayoutError& e) {
    EXPECT_NE(std::string(e.what()).find("inst_07.stl: layout replay failed"), std::string::npos) << e.what();
  }
}

TEST(PantLayout, HubFromConfigChangesTheChoiceAndIsReplayed) {
  TriMesh ref = test::makePants(8);
  LayoutRequest r = coarse();
  r.options.hub_near = Vec3(0, 0, 1);  // the hole centred on +z
  FamilyLayout f = layoutReference(ref, r, "pants");
  ASSERT_EQ(f.record.pant_hubs.size(), 1u);
  const Vec3 c = f.record.loops[f.record.pant_hubs[0]].centroid;
  EXPECT_GT(c[2], 0.5);
  r.options.hub_near = Vec3(1, 0, 0);
  FamilyLayout g = layoutReference(ref, r, "pants");
  EXPECT_GT(g.record.loops[g.record.pant_hubs[0]].centroid[0], 0.5);
  TriMesh other = test::stretched(test::makePants(8));
  EXPECT_NO_THROW(meshInstance(other, g, "pants_stretched", false));
}

TEST(PantLayout, FamilyLayoutFileRoundTrip) {
  TriMesh ref = test::makePants(8);
  FamilyLayout f = layoutReference(ref, coarse(), "pants.stl");
  const std::string path = std::string(ISOQUAD_TEST_OUT) + "/decompose_roundtrip_layout.json";
  saveFamilyLayout(f, path);
  FamilyLayout g = loadFamilyLayout(path);
  EXPECT_FALSE(firstGraphMismatch(f.layout, g.layout));
  EXPECT_EQ(g.reference, "pants.stl");
  EXPECT_DOUBLE_EQ(g.edge_length, 0.1);
  EXPECT_EQ(g.record.pant_hubs, f.record.pant_hubs);
  EXPECT_EQ(g.record.region_kinds, f.record.region_kinds);
  for (size_t i = 0; i < f.layout.arcs.size(); ++i) EXPECT_EQ(g.layout.arcs[i].count, f.layout.arcs[i].count);
  InstanceQuads a = meshInstance(ref, f, "a", false), b = meshInstance(ref, g, "b", false);
  EXPECT_EQ(a.quads.positions, b.quads.positions);
}

TEST(PantLayout, DesignCentreIsTheRowNearestTheBoxCentre) {
  FamilyTable t;
  t.parameter_names = {"a", "b"};
  for (auto p : std::vector<std::vector<double>>{{0, 0}, {10, 100}, {4, 60}, {6, 45}, {10, 0}}) {
    FamilyInstance i;
    i.params = p;
    t.instances.push_back(i);
  }
  EXPECT_EQ(designCentre(t), 3u);
}

}  // namespace
}  // namespace isoquad
