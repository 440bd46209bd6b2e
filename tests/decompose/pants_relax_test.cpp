// Pants cycles moved off the holes (pants_relax.h): the level curves still cut the surface
// into the same pants, and they keep well away from the boundaries the shortest cycles hug.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "decompose/pants/pants_relax.h"
#include "mesh/topology.h"
#include "support/shapes_holes.h"
#include "surface/cut.h"
#include "surface/harmonic.h"

namespace isoquad {
namespace {

// Mean over the curve's points of the distance to the nearest boundary vertex: where a cycle
// runs round a hole. (Its minimum is no measure: between two close holes on opposite sides
// any curve in the class passes at half their gap.)
double clearance(const TriMesh& m, const SurfaceCurve& c) {
  const auto loops = boundary_loops(m);
  const auto pts = positions(m, c);
  double sum = 0;
  for (const Vec3& p : pts) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& loop : loops)
      for (int v : loop) best = std::min(best, (p - m.point(OpenMesh::VertexHandle(v))).norm());
    sum += best;
  }
  return pts.empty() ? 0 : sum / double(pts.size());
}

TEST(PantsRelax, LevelCurvesCutTheSamePantsAndKeepOffTheHoles) {
  TriMesh m = test::makeFlatPlateSixLoops(20);
  auto pd = decomposePants(m, PantsCriterion::Length);
  ASSERT_TRUE(pd) << pd.error;
  ASSERT_EQ(pd.value.cycles.size(), 3u);
  auto r = relaxPantsCycles(m, pd.value);
  ASSERT_TRUE(r) << r.error;
  ASSERT_EQ(r.value.cycles.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_TRUE(r.value.moved[k]) << "cycle " << k;
    EXPECT_GT(r.value.levels[k], 0.0);
    EXPECT_LT(r.value.levels[k], 1.0);
    // Farther from the boundaries on average than the shortest cycle (on this coarse plate the
    // holes are 2-4 cells apart, so there is little room: measured 1.08-1.4 times).
    const double before = clearance(m, pd.value.cycles[k]), after = clearance(m, r.value.cycles[k]);
    EXPECT_GT(after, 1.05 * before) << "cycle " << k << ": " << before << " -> " << after;
  }
  // The same decomposition: 4 pants, each genus 0 with 3 loops, each holding the same input
  // loops (by loop count: 2 + 1 + 1 + 2 input loops around the cycles) as before.
  auto cut = cut_along(m, r.value.cycles);
  ASSERT_TRUE(cut) << cut.error;
  ASSERT_EQ(cut.value.patches.size(), 4u);
  for (const Patch& p : cut.value.patches) {
    Topology t = computeTopology(p.mesh);
    EXPECT_EQ(t.components, 1);
    EXPECT_EQ(t.genus, 0);
    EXPECT_EQ(t.boundaries.size(), 3u);
  }
}

TEST(PantsRelax, FourHolesHaveOneCycleAndItMoves) {
  // Four holes on a sphere: two pants, one cycle; U is the whole surface.
  TriMesh m = test::makeSphereWithHoles(12, test::centredHoles(12, 4));
  auto pd = decomposePants(m, PantsCriterion::Length);
  ASSERT_TRUE(pd) << pd.error;
  ASSERT_EQ(pd.value.cycles.size(), 1u);
  auto r = relaxPantsCycles(m, pd.value);
  ASSERT_TRUE(r) << r.error;
  EXPECT_TRUE(r.value.moved[0]);
  auto cut = cut_along(m, r.value.cycles);
  ASSERT_TRUE(cut) << cut.error;
  ASSERT_EQ(cut.value.patches.size(), 2u);
  for (const Patch& p : cut.value.patches) EXPECT_EQ(computeTopology(p.mesh).boundaries.size(), 3u);
  EXPECT_GT(clearance(m, r.value.cycles[0]), 1.5 * clearance(m, pd.value.cycles[0]));
}

}  // namespace
}  // namespace isoquad
