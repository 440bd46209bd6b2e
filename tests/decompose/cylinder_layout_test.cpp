// An open cylinder (no node on either loop) gets 4 nodes per rim by the loop-node rule and 4
// annulus arcs: a layout of 4 patches meshed with no irregular vertex, the same connectivity
// on a moved, stretched and tilted copy; the rule's directions survive layout.json and an old
// layout without them is refused naming the loop.
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "decompose/decompose.h"
#include "family/build_instance.h"
#include "family/replay_layout.h"
#include "quads/family_checks.h"
#include "support/shapes.h"

namespace isoquad {
namespace {

TriMesh deformed(TriMesh m) {
  for (auto v : m.vertices()) {
    Vec3 p = m.point(v);
    // Stretched across, shifted, and the top rim tilted (its plane leans by ~8°).
    m.set_point(v, Vec3(1.3 * p[0] + 0.5, 0.9 * p[1] - 0.2, p[2] * (1.0 + 0.07 * p[0]) + 0.3));
  }
  return m;
}

LayoutRequest coarse() {
  LayoutRequest r;
  r.edge_length = 0.2;
  return r;
}

TEST(CylinderLayout, OpenCylinderMeshesWithoutIrregularVertices) {
  TriMesh ref = test::makeCylinder(32, 12);
  std::vector<std::string> regions;
  FamilyLayout f = layoutReference(ref, coarse(), "cylinder", &regions);
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_NE(regions[0].find("annulus"), std::string::npos) << regions[0];
  EXPECT_EQ(f.layout.nodes.size(), 8u);
  EXPECT_EQ(f.layout.patches.size(), 4u);
  for (auto& n : f.layout.nodes) EXPECT_FALSE(n.irregular);
  // The first rim's nodes sit at the world axes (+x, +y, -x, -y) around it.
  ASSERT_EQ(f.record.loop_directions.size(), 2u);
  size_t with = 0;
  for (auto& d : f.record.loop_directions) with += d.size() == 4;
  EXPECT_EQ(with, 2u);

  TriMesh other = deformed(test::makeCylinder(32, 12));
  InstanceQuads a = meshInstance(ref, f, "cylinder");
  InstanceQuads b = meshInstance(other, f, "cylinder_deformed");
  for (const InstanceQuads* q : {&a, &b}) {
    EXPECT_EQ(q->quality.pure_quad_ratio, 1.0) << q->name;
    EXPECT_EQ(q->quality.inverted, 0u) << q->name;
    EXPECT_EQ(q->flipped, 0u) << q->name;
    EXPECT_EQ(q->irregular.interior.size() + q->irregular.boundary.size(), 0u) << q->name;
    EXPECT_GT(q->quality.sj_min, 0.5) << q->name;
    EXPECT_LT(q->distance.max, 0.01) << q->name;
  }
  EXPECT_FALSE(firstConnectivityDifference({&a.quads, &b.quads}, {"cylinder", "cylinder_deformed"}));
  // The rule keeps the nodes at their world directions: on the deformed copy the lower-id
  // rim's four nodes (the first four) lie at +x, then the axes in the loop's turning sense
  // (the bottom boundary runs clockwise seen from +z: -y, -x, +y) of its centroid.
  auto curves = decomposeReplay(other, f.options, f.record);
  ASSERT_TRUE(curves) << curves.error;
  const Vec3 c = curves.value.record.loops[0].centroid;
  ASSERT_LT(c[2], 1.0);  // loop 0 is the bottom rim, left planar (z = 0.3) by the deformation
  const Vec3 axes[4] = {Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0)};
  for (int k = 0; k < 4; ++k) {
    Vec3 d = position(other, curves.value.nodes[size_t(k)]) - c;
    EXPECT_NEAR((d.normalized() - axes[k]).norm(), 0.0, 1e-9) << "node " << k;
  }
}

TEST(CylinderLayout, DirectionsRoundTripAndOldLayoutsAreRefused) {
  TriMesh ref = test::makeCylinder(24, 8);
  FamilyLayout f = layoutReference(ref, coarse(), "cylinder.stl");
  const std::string path = std::string(ISOQUAD_TEST_OUT) + "/decompose_cylinder_layout.json";
  saveFamilyLayout(f, path);
  FamilyLayout g = loadFamilyLayout(path);
  ASSERT_EQ(g.record.loop_directions.size(), f.record.loop_directions.size());
  for (size_t l = 0; l < f.record.loop_directions.size(); ++l)
    for (size_t k = 0; k < f.record.loop_directions[l].size(); ++k)
      EXPECT_NEAR((g.record.loop_directions[l][k] - f.record.loop_directions[l][k]).norm(), 0.0, 1e-12);
  InstanceQuads a = meshInstance(ref, f, "a", false), b = meshInstance(ref, g, "b", false);
  EXPECT_EQ(a.quads.positions, b.quads.positions);
  // A layout written before the rule has no directions: the replay names the loop.
  g.record.loop_directions.clear();
  try {
    meshInstance(ref, g, "inst_03.stl", false);
    FAIL() << "replayed without the loop-node directions";
  } catch (const LayoutError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("inst_03.stl"), std::string::npos) << what;
    EXPECT_NE(what.find("loop 0 (boundary)"), std::string::npos) << what;
    EXPECT_NE(what.find("rerun 'isoquad layout'"), std::string::npos) << what;
  }
}

TEST(CylinderLayout, RecordRefusesBadDirections) {
  TriMesh ref = test::makeCylinder(24, 8);
  FamilyLayout f = layoutReference(ref, coarse(), "cylinder.stl");
  nlohmann::json j = recordToJson(f.record);
  auto ok = recordFromJson(j, "layout.json");
  ASSERT_TRUE(ok) << ok.error;
  EXPECT_EQ(ok.value.loop_directions.size(), 2u);
  j["loop_node_directions"][0][0] = {2.0, 0.0, 0.0};
  auto bad = recordFromJson(j, "layout.json");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error.find("layout.json: bad \"decomposition\" record: loop_node_directions: not a unit vector"), std::string::npos)
      << bad.error;
  j["loop_node_directions"] = nlohmann::json::array();
  auto short_list = recordFromJson(j, "layout.json");
  ASSERT_FALSE(short_list);
  EXPECT_NE(short_list.error.find("not one list per loop"), std::string::npos) << short_list.error;
}

}  // namespace
}  // namespace isoquad
