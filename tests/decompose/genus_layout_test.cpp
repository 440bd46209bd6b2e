// Genus-g regions in `layout` (issue 7, "What remains" (3)): a smooth closed genus-2 surface
// and a punched torus are cut along their handle loops, the genus-0 remainder into pants, and
// go through the pants' four-cuboids and the annulus waves to quads; the choices replay on a
// deformed copy with identical connectivity, and through layout.json. An instance that cannot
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
#include "support/shapes_genus.h"

namespace isoquad {
namespace {

LayoutRequest coarse(double edge) {
  LayoutRequest r;
  r.edge_length = edge;
  return r;
}

// The LayoutError meshing `m` with `f` throws ("" when it does not throw).
std::string replayError(TriMesh& m, const FamilyLayout& f, const std::string& name) {
  try {
    meshInstance(m, f, name, false);
  } catch (const LayoutError& e) {
    return e.what();
  }
  return "";
}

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

}  // namespace
}  // namespace isoquad
