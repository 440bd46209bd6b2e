// Feature regions and their classes on generated shapes with known topology.
#include <gtest/gtest.h>

#include "decompose/decompose.h"
#include "decompose/feature_regions.h"
#include "support/shapes.h"

namespace isoquad {
namespace {

// A cylinder whose upper half flares out at 60 degrees: one closed sharp ring in the middle.
TriMesh flaredCylinder() {
  TriMesh m = test::makeCylinder(24, 8);
  for (auto v : m.vertices()) {
    Vec3 p = m.point(v);
    double z = p[2], zm = 1.0;  // the cylinder runs over z in [0, 2]
    if (z > zm + 1e-9) {
      double s = 1 + (z - zm) * std::tan(M_PI / 3);
      m.set_point(v, Vec3(s * p[0], s * p[1], z));
    }
  }
  return m;
}

TEST(FeatureRegions, SmoothPantIsOnePantRegion) {
  TriMesh m = test::makePants(6);
  FeatureGraph fg = detectSharpFeatures(m);
  auto loops = meshLoops(m, fg);
  ASSERT_TRUE(loops.ok()) << loops.error;
  ASSERT_EQ(loops.value.size(), 3u);
  auto r = featureRegions(m, loops.value, {});
  ASSERT_TRUE(r.ok()) << r.error;
  ASSERT_EQ(r.value.regions.size(), 1u);
  EXPECT_EQ(r.value.regions[0].kind.name(), "pant");
  for (auto& l : r.value.regions[0].loops) EXPECT_GE(l.mesh_loop, 0);
}

TEST(FeatureRegions, SharpRingSplitsFlaredCylinderIntoTwoAnnuli) {
  TriMesh m = flaredCylinder();
  FeatureGraph fg = detectSharpFeatures(m);
  auto loops = meshLoops(m, fg);
  ASSERT_TRUE(loops.ok()) << loops.error;
  ASSERT_EQ(loops.value.size(), 3u);  // two rims + the crease
  EXPECT_TRUE(loops.value[2].sharp);
  auto r = featureRegions(m, loops.value, {loopCurve(loops.value[2])});
  ASSERT_TRUE(r.ok()) << r.error;
  ASSERT_EQ(r.value.regions.size(), 2u);
  for (auto& g : r.value.regions) {
    EXPECT_EQ(g.kind.name(), "annulus");
    ASSERT_EQ(g.loops.size(), 2u);
    // each annulus is bounded by one rim and the crease
    EXPECT_TRUE(g.loops[0].mesh_loop == 2 || g.loops[1].mesh_loop == 2);
  }
  auto lines = describeRegions(r.value, loops.value);
  EXPECT_NE(lines[0].find("annulus"), std::string::npos);
  EXPECT_NE(lines[0].find("[sharp 2]"), std::string::npos);
}

TEST(FeatureRegions, LoopsMatchByCentroidAndRefuseAnotherGraph) {
  TriMesh m = test::makePants(6);
  auto ref = meshLoops(m, detectSharpFeatures(m)).value;
  std::vector<MeshLoop> shuffled{ref[2], ref[0], ref[1]};
  auto matched = matchLoops(shuffled, ref);
  ASSERT_TRUE(matched.ok()) << matched.error;
  for (size_t i = 0; i < ref.size(); ++i) EXPECT_EQ(matched.value[i].vertices, ref[i].vertices);
  TriMesh c = test::makeCylinder();
  auto other = meshLoops(c, detectSharpFeatures(c)).value;
  auto bad = matchLoops(other, ref);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error.find("2 boundary loops, reference has 3"), std::string::npos) << bad.error;
}

TEST(FeatureRegions, AnnulusWithoutFeaturePointsIsRefusedClearly) {
  // Two annuli and no pant: no node anywhere to start the gradient arcs from. The error must
  // say so instead of producing a layout.
  TriMesh m = flaredCylinder();
  auto r = decomposeReference(m, DecomposeOptions{});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error.find("has no node on either loop"), std::string::npos) << r.error;
}

}  // namespace
}  // namespace isoquad
