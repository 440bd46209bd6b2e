// Pants decomposition (Algorithms 1-3) on generated genus-0 surfaces with 4-6 holes.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include <nlohmann/json.hpp>

#include "decompose/pants/pants_decomposition.h"
#include "mesh/topology.h"
#include "support/shapes.h"
#include "support/shapes_holes.h"
#include "surface/cut.h"
#include "surface/harmonic.h"

namespace isoquad {
namespace {

using test::centredHoles;
using test::makeSphereWithHoles;

// Re-checks every piece independently of the library's own check.
void expectPants(const PantsDecomposition& d, size_t pants) {
  ASSERT_EQ(d.cut.patches.size(), pants);
  EXPECT_EQ(d.cycles.size(), pants - 1);
  EXPECT_EQ(d.record.steps.size(), pants - 1);
  for (const Patch& p : d.cut.patches) {
    Topology t = computeTopology(p.mesh);
    EXPECT_EQ(t.components, 1);
    EXPECT_EQ(t.genus, 0);
    EXPECT_EQ(t.boundaries.size(), 3u);
  }
  // Every input face lands in exactly one pant.
  std::vector<int> count(d.cut.refined.face_origin.size(), 0);
  for (const Patch& p : d.cut.patches)
    for (int f : p.face_refined) ++count[f];
  for (int c : count) EXPECT_EQ(c, 1);
}

// Which input boundary loops (by index in `loops`) each piece of cutting `mesh` along `cycle` holds.
std::vector<std::set<int>> loopsPerPiece(const TriMesh& mesh, const SurfaceCurve& cycle, CutMesh& cut) {
  auto loops = boundary_loops(mesh);
  auto c = cut_along(mesh, {cycle});
  EXPECT_TRUE(c.ok()) << c.error;
  cut = c.value;
  std::vector<std::set<int>> out;
  for (const Patch& p : cut.patches) {
    std::set<int> held;
    for (size_t v = 0; v < p.vertex_refined.size(); ++v) {
      const SurfacePoint& o = cut.refined.vertex_origin[p.vertex_refined[v]];
      if (!o.is_vertex()) continue;
      for (size_t k = 0; k < loops.size(); ++k)
        if (std::find(loops[k].begin(), loops[k].end(), o.index) != loops[k].end()) held.insert(int(k));
    }
    out.push_back(held);
  }
  return out;
}

void expectSeparates(const TriMesh& mesh, const SurfaceCurve& cycle, int i, int j) {
  CutMesh cut;
  auto pieces = loopsPerPiece(mesh, cycle, cut);
  ASSERT_EQ(pieces.size(), 2u);
  const int n = int(boundary_loops(mesh).size());
  int pair_piece = pieces[0].count(i) ? 0 : 1;
  EXPECT_EQ(pieces[pair_piece], (std::set<int>{i, j}));
  EXPECT_EQ(pieces[1 - pair_piece].size(), size_t(n - 2));
  EXPECT_FALSE(pieces[1 - pair_piece].count(i) || pieces[1 - pair_piece].count(j));
  Topology t = computeTopology(cut.patches[pair_piece].mesh);
  EXPECT_EQ(t.genus, 0);
  EXPECT_EQ(t.boundaries.size(), 3u);
}

TEST(PantsDecomposition, SphereWithFourHolesGivesTwoPants) {
  TriMesh m = makeSphereWithHoles(8, centredHoles(8, 4));
  ASSERT_EQ(boundary_loops(m).size(), 4u);
  auto d = decomposePants(m);
  ASSERT_TRUE(d.ok()) << d.error;
  expectPants(d.value, 2);
  EXPECT_GT(d.value.cycle_lengths[0], 0.0);
}

TEST(PantsDecomposition, SphereWithFiveHolesGivesThreePantsForBothCriteria) {
  TriMesh m = makeSphereWithHoles(8, centredHoles(8, 5));
  for (PantsCriterion c : {PantsCriterion::Length, PantsCriterion::Balance}) {
    auto d = decomposePants(m, c);
    ASSERT_TRUE(d.ok()) << criterionName(c) << ": " << d.error;
    expectPants(d.value, 3);
    // Each pant's three boundaries: the first pant holds two input loops, the last the final cycle.
    std::set<int> all;
    for (const auto& ids : d.value.pant_loops) all.insert(ids.begin(), ids.end());
    EXPECT_EQ(all, (std::set<int>{0, 1, 2, 3, 4, 5, 6}));
  }
}

double patchArea(const TriMesh& m) {
  double a = 0;
  for (auto f : m.faces()) a += m.calc_face_area(f);
  return a;
}

TEST(PantsDecomposition, CriteriaRankDifferently) {
  // Two small holes (+x, +y) and two large ones (-x, -y): the shortest cycle separates the
  // small pair from the large pair close to the small holes; the balanced one splits the area
  // more evenly (possibly in another class of cycles).
  std::vector<test::SphereHole> holes{{0, 5, 5, 2}, {1, 5, 5, 2}, {3, 2, 2, 8}, {4, 2, 2, 8}};
  TriMesh m = makeSphereWithHoles(12, holes);
  auto len = decomposePants(m, PantsCriterion::Length);
  auto bal = decomposePants(m, PantsCriterion::Balance);
  ASSERT_TRUE(len.ok()) << len.error;
  ASSERT_TRUE(bal.ok()) << bal.error;
  const auto& s = len.value.record.steps[0];
  EXPECT_TRUE((s.a == 0 && s.b == 1) || (s.a == 2 && s.b == 3)) << s.a << " " << s.b;
  auto imbalance = [](const PantsDecomposition& d) {
    return std::abs(patchArea(d.cut.patches[0].mesh) - patchArea(d.cut.patches[1].mesh));
  };
  EXPECT_LT(imbalance(bal.value), imbalance(len.value));
  EXPECT_GT(bal.value.cycle_lengths[0], len.value.cycle_lengths[0]);
}

TEST(PantsDecomposition, HomotopicCycleSeparatesThePair) {
  TriMesh m = makeSphereWithHoles(8, centredHoles(8, 5));
  for (auto [i, j] : {std::pair{0, 1}, std::pair{0, 3}, std::pair{2, 4}}) {
    auto c = homotopicCycle(m, i, j);
    ASSERT_TRUE(c.ok()) << c.error;
    EXPECT_TRUE(c.value.closed);
    expectSeparates(m, c.value, i, j);
  }
}

TEST(PantsDecomposition, FeatureCyclePassesThroughItsPoints) {
  TriMesh m = makeSphereWithHoles(8, centredHoles(8, 4));  // holes +x, +y, +z, -x
  auto nearest = [&](Vec3 dir) {
    dir.normalize();
    int best = -1;
    double bd = 1e9;
    for (auto v : m.vertices()) {
      double d = (m.point(v) - dir).norm();
      if (d < bd) bd = d, best = v.idx();
    }
    return best;
  };
  // Around +x and +y: points below each of the two holes, away from the slicing paths.
  std::vector<int> pts{nearest(Vec3(1, -0.2, -0.9)), nearest(Vec3(-0.2, 1, -0.9))};
  auto c = featureCycle(m, 0, 1, pts);
  ASSERT_TRUE(c.ok()) << c.error;
  const double tol = 1e-9;
  for (int p : pts) {
    double best = 1e9;
    for (const auto& q : c.value.points) best = std::min(best, (position(m, q) - m.point(OpenMesh::VertexHandle(p))).norm());
    EXPECT_LT(best, tol) << "feature vertex " << p;
  }
  expectSeparates(m, c.value, 0, 1);
}

TEST(PantsDecomposition, ForcedFirstStepPassesThroughItsPointsAndReplays) {
  // Holes +x, +y, +z, -x, -y; the first pant {+x, +y} is forced through two points below them.
  auto nearestOn = [](const TriMesh& m, Vec3 dir) {
    dir.normalize();
    int best = -1;
    double bd = 1e9;
    for (auto v : m.vertices()) {
      Vec3 p = m.point(v);
      double d = (p / p.norm() - dir).norm();
      if (d < bd) bd = d, best = v.idx();
    }
    return best;
  };
  auto featuresOn = [&](const TriMesh& m) {
    return std::vector<int>{nearestOn(m, Vec3(1, -0.2, -0.9)), nearestOn(m, Vec3(-0.2, 1, -0.9))};
  };
  TriMesh m = makeSphereWithHoles(10, centredHoles(10, 5));
  std::vector<ForcedCycle> forced{{0, 1, featuresOn(m)}};
  auto d = decomposePants(m, PantsCriterion::Length, forced);
  ASSERT_TRUE(d.ok()) << d.error;
  expectPants(d.value, 3);
  ASSERT_TRUE(d.value.record.steps[0].forced);
  EXPECT_EQ(d.value.record.steps[0].a, 0);
  EXPECT_EQ(d.value.record.steps[0].b, 1);
  for (int p : forced[0].vertices) {
    double best = 1e9;
    for (const auto& q : d.value.cycles[0].points)
      best = std::min(best, (position(m, q) - m.point(OpenMesh::VertexHandle(p))).norm());
    EXPECT_LT(best, 1e-9) << "feature vertex " << p;
  }
  EXPECT_TRUE(std::count(d.value.pant_loops.begin(), d.value.pant_loops.end(), std::vector<int>{0, 1, 5}) == 1);
  // The same choices on a perturbed instance, through its own corresponding points.
  TriMesh inst = makeSphereWithHoles(10, centredHoles(10, 5, 1), Vec3(1.2, 0.9, 1.1));
  auto r = replayPants(inst, d.value.record, "instance 2", {featuresOn(inst)});
  ASSERT_TRUE(r.ok()) << r.error;
  expectPants(r.value, 3);
  EXPECT_EQ(r.value.pant_loops, d.value.pant_loops);
  auto missing = replayPants(inst, d.value.record, "instance 2");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error.find("instance 2: "), std::string::npos) << missing.error;
  EXPECT_NE(missing.error.find("this instance's points were not given"), std::string::npos) << missing.error;
}

TEST(PantsDecomposition, FeatureCycleRefusesAPointOnABoundary) {
  TriMesh m = makeSphereWithHoles(8, centredHoles(8, 4));
  auto loops = boundary_loops(m);
  auto c = featureCycle(m, 0, 1, {loops[2][0]});
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error.find("lies on a boundary or on the slicing paths"), std::string::npos) << c.error;
}

TEST(PantsDecomposition, ReplayOnPerturbedInstanceMakesTheSameChoices) {
  TriMesh ref = makeSphereWithHoles(10, centredHoles(10, 5));
  auto d = decomposePants(ref);
  ASSERT_TRUE(d.ok()) << d.error;
  // Scaled per axis and every hole moved by one cell: the boundaries come out of boundary_loops
  // in a different mesh, matched back by centroid.
  TriMesh inst = makeSphereWithHoles(10, centredHoles(10, 5, 1), Vec3(1.2, 0.9, 1.1));
  auto r = replayPants(inst, d.value.record, "instance 7");
  ASSERT_TRUE(r.ok()) << r.error;
  expectPants(r.value, 3);
  ASSERT_EQ(r.value.record.steps.size(), d.value.record.steps.size());
  for (size_t k = 0; k < r.value.record.steps.size(); ++k) {
    EXPECT_EQ(r.value.record.steps[k].a, d.value.record.steps[k].a);
    EXPECT_EQ(r.value.record.steps[k].b, d.value.record.steps[k].b);
  }
  EXPECT_EQ(r.value.pant_loops, d.value.pant_loops);
}

TEST(PantsDecomposition, RecordRoundTripsThroughJsonAndBadRecordsAreRefused) {
  TriMesh ref = makeSphereWithHoles(8, centredHoles(8, 5));
  auto d = decomposePants(ref, PantsCriterion::Balance);
  ASSERT_TRUE(d.ok()) << d.error;
  nlohmann::json j = pantsRecordToJson(d.value.record);
  auto back = pantsRecordFromJson(nlohmann::json::parse(j.dump()), "layout.json");
  ASSERT_TRUE(back.ok()) << back.error;
  EXPECT_EQ(back.value.criterion, PantsCriterion::Balance);
  auto r = replayPants(ref, back.value, "same mesh");
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.value.pant_loops, d.value.pant_loops);
  // A step that reuses a boundary already cut off.
  nlohmann::json bad = j;
  bad["steps"][1][0] = bad["steps"][0][0];
  auto e = pantsRecordFromJson(bad, "layout.json");
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error.find("layout.json: pants record step 2"), std::string::npos) << e.error;
  bad = j;
  bad.erase("boundaries");
  e = pantsRecordFromJson(bad, "layout.json");
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error.find("layout.json: bad pants record"), std::string::npos) << e.error;
}

TEST(PantsDecomposition, ReplayRefusesADifferentBoundaryCount) {
  auto d = decomposePants(makeSphereWithHoles(8, centredHoles(8, 5)));
  ASSERT_TRUE(d.ok()) << d.error;
  auto r = replayPants(makeSphereWithHoles(8, centredHoles(8, 4)), d.value.record, "instance 3 (row 4, b.stl)");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error.find("instance 3 (row 4, b.stl)"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("pants replay: 4 boundary loops, reference has 5"), std::string::npos) << r.error;
}

TEST(PantsDecomposition, FlatPlateWithSixLoopsGivesFourPants) {
  TriMesh m = test::makeFlatPlateSixLoops(32);
  ASSERT_EQ(boundary_loops(m).size(), 6u);
  auto d = decomposePants(m);
  ASSERT_TRUE(d.ok()) << d.error;
  expectPants(d.value, 4);
}

TEST(PantsDecomposition, CoarsePlateIsDecomposedOnItsSubdivision) {
  // At 20 cells the last cycles find no interior vertex between the holes: the run retries on
  // the midpoint subdivision and cuts the input itself along the mapped-back cycles.
  TriMesh m = test::makeFlatPlateSixLoops(20);
  auto d = decomposePants(m);
  ASSERT_TRUE(d.ok()) << d.error;
  EXPECT_GE(d.value.subdivisions, 1);
  expectPants(d.value, 4);
  for (const auto& c : d.value.cycles) EXPECT_EQ(first_broken_segment(m, c), -1);
}

TEST(PantsDecomposition, ReplayTellsConcentricLoopsApartBySize) {
  // The plate's outer rim and central bore share a centroid (as a casting's rim and bore do).
  TriMesh ref = test::makeFlatPlateSixLoops(32);
  auto d = decomposePants(ref);
  ASSERT_TRUE(d.ok()) << d.error;
  TriMesh inst = ref;
  for (auto v : inst.vertices()) inst.set_point(v, Vec3(1.1 * inst.point(v)[0], 0.95 * inst.point(v)[1], 0.0));
  auto r = replayPants(inst, d.value.record, "plate 2");
  ASSERT_TRUE(r.ok()) << r.error;
  expectPants(r.value, 4);
  EXPECT_EQ(r.value.pant_loops, d.value.pant_loops);
  for (size_t k = 0; k < d.value.record.steps.size(); ++k) {
    EXPECT_EQ(r.value.record.steps[k].a, d.value.record.steps[k].a);
    EXPECT_EQ(r.value.record.steps[k].b, d.value.record.steps[k].b);
  }
}

TEST(PantsDecomposition, RefusesSurfacesWithoutPants) {
  auto d = decomposePants(test::makeCylinder(16, 4));
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.error.find(">= 3 boundaries, got 1 components, genus 0, 2 boundaries"), std::string::npos) << d.error;
  auto t = decomposePants(test::makeTorus(16, 8));
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error.find("genus 1"), std::string::npos) << t.error;
}

}  // namespace
}  // namespace isoquad
