// `--param global` (param/global_layout_maps.h) against the per-patch maps on small generated
// meshes: the same connectivity, a fold-free seamless parameterization, and grid lines that
// kink less where they cross the arcs.
#include <gtest/gtest.h>

#include "family/build_instance.h"
#include "quads/grid_kink.h"
#include "support/shapes.h"

namespace isoquad {
namespace {

struct Both {
  InstanceQuads patch, global;
};

Both meshBoth(TriMesh& mesh, const LayoutRequest& request, const std::string& name) {
  FamilyLayout f = layoutReference(mesh, request, name);
  Both b;
  b.patch = meshInstance(mesh, f, name, false);
  f.param = "global";
  b.global = meshInstance(mesh, f, name, false);
  return b;
}

void expectSameConnectivity(const Both& b) {
  EXPECT_EQ(b.global.param, "global");
  EXPECT_EQ(b.patch.param, "patch-maps");
  EXPECT_EQ(b.global.quads.positions.size(), b.patch.quads.positions.size());
  EXPECT_EQ(b.global.quads.quads, b.patch.quads.quads);
  EXPECT_EQ(b.global.quads.quad_patch, b.patch.quads.quad_patch);
}

TEST(GlobalLayoutMaps, PantsSameConnectivityNoFoldsFewerKinks) {
  TriMesh m = test::makePants(12);
  LayoutRequest r;
  r.edge_length = 0.1;
  Both b = meshBoth(m, r, "pants");
  expectSameConnectivity(b);
  EXPECT_EQ(b.global.param_folds, 0u);
  EXPECT_EQ(b.global.quality.inverted, 0u);
  EXPECT_GT(b.global.param_cones, 0u);  // the irregular nodes
  const GridKinks kp = gridKinks(b.patch.quads), kg = gridKinks(b.global.quads);
  EXPECT_FALSE(kg.vertices.empty());
  EXPECT_LT(kg.max, kp.max) << "patch maps p99 " << kp.p99 << " max " << kp.max << ", global p99 " << kg.p99;
  EXPECT_GT(b.global.quality.sj_min, 0.0);
}

// Every node a feature corner (index 1/4 each), every arc sharp: flat square patches.
TEST(GlobalLayoutMaps, CubeSameConnectivityNoFolds) {
  TriMesh m = test::makeCube(4);
  LayoutRequest r;
  r.edge_length = 0.125;
  Both b = meshBoth(m, r, "cube");
  expectSameConnectivity(b);
  EXPECT_EQ(b.global.param_folds, 0u);
  EXPECT_EQ(b.global.quality.inverted, 0u);
  EXPECT_EQ(b.global.param_cones, 8u);
  EXPECT_GT(b.global.quality.sj_min, 0.9);
}

// Genus 1, no cone: the translations across the two handle loops come from the patch maps.
TEST(GlobalLayoutMaps, TorusSameConnectivityNoFolds) {
  TriMesh m = test::makeTorus(32, 16);
  LayoutRequest r;
  r.edge_length = 0.15;
  Both b = meshBoth(m, r, "torus");
  expectSameConnectivity(b);
  EXPECT_EQ(b.global.param_folds, 0u);
  EXPECT_EQ(b.global.quality.inverted, 0u);
  EXPECT_EQ(b.global.param_cones, 0u);
}

// global-opt: the embedding optimization runs (its report filled), the layout graph and so the
// quads' connectivity stay those of the per-patch maps, and a kept iteration lowered the energy.
// The pants meshed with the patch maps and with `param`, one family layout; the two must have
// the same quads' connectivity and no inverted quad.
InstanceQuads pantsWithSameConnectivity(const std::string& param) {
  TriMesh m = test::makePants(12);
  LayoutRequest r;
  r.edge_length = 0.1;
  FamilyLayout f = layoutReference(m, r, "pants");
  const InstanceQuads patch = meshInstance(m, f, "pants", false);
  f.param = param;
  InstanceQuads q = meshInstance(m, f, "pants", false);
  EXPECT_EQ(q.param, param);
  EXPECT_EQ(q.quads.quads, patch.quads.quads);
  EXPECT_EQ(q.quads.quad_patch, patch.quads.quad_patch);
  EXPECT_EQ(q.quality.inverted, 0u);
  return q;
}

TEST(GlobalLayoutMaps, PantsOptimizedEmbeddingKeepsConnectivity) {
  const InstanceQuads opt = pantsWithSameConnectivity("global-opt");
  ASSERT_FALSE(opt.embedding.history.empty());
  EXPECT_GT(opt.embedding.initial_energy, 0);
  if (opt.embedding.iterations > 0) EXPECT_LT(opt.embedding.final_energy, opt.embedding.initial_energy);
  else EXPECT_EQ(opt.embedding.final_energy, opt.embedding.initial_energy);
}

// global-refined: the triangles round the cones refined before the solve; same connectivity.
TEST(GlobalLayoutMaps, PantsRefinedRoundConesKeepsConnectivity) {
  const InstanceQuads refined = pantsWithSameConnectivity("global-refined");
  EXPECT_EQ(refined.param_folds, 0u);
  EXPECT_GT(refined.param_cones, 0u);
}

TEST(GlobalLayoutMaps, UnknownParameterizationIsRefusedByName) {
  TriMesh m = test::makeCube(4);
  LayoutRequest r;
  r.edge_length = 0.25;
  r.param = "mips";
  try {
    layoutReference(m, r, "cube");
    FAIL() << "no error";
  } catch (const LayoutError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown parameterization \"mips\""), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace isoquad
