// Chords, counts from an edge length or a face count, and replaying the reference's counts.
#include "analytic_layouts.h"
#include "layout/arc_counts.h"
#include "layout/arc_geometry.h"
#include "layout/layout_checks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace isoquad {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(ArcGeometry, SamplesByArcLength) {
  std::vector<Vec3> poly = {{0, 0, 0}, {1, 0, 0}, {1, 3, 0}};  // length 4
  EXPECT_DOUBLE_EQ(polylineLength(poly), 4.0);
  std::vector<Vec3> s = sampleByArcLength(poly, 4);
  ASSERT_EQ(s.size(), 5u);
  EXPECT_NEAR((s[1] - Vec3(1, 0, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((s[2] - Vec3(1, 1, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((s[4] - Vec3(1, 3, 0)).norm(), 0, 1e-12);
  EXPECT_THROW(sampleByArcLength({Vec3(0, 0, 0)}, 3), LayoutError);
}

TEST(ArcCounts, CubeHasThreeChordsOfFourArcs) {
  QuadLayout l = test::cubeLayout().layout;
  Chords c = computeChords(l);
  ASSERT_EQ(c.arcs.size(), 3u);  // the x, y and z edges
  for (const auto& chord : c.arcs) {
    ASSERT_EQ(chord.size(), 4u);
    Vec3 d0 = l.arcs[chord[0]].polyline.back() - l.arcs[chord[0]].polyline.front();
    for (int a : chord) {
      Vec3 d = l.arcs[a].polyline.back() - l.arcs[a].polyline.front();
      EXPECT_NEAR(std::abs(OpenMesh::dot(d, d0)), 1.0, 1e-12);  // all parallel unit edges
    }
  }
}

TEST(ArcCounts, CylinderChordsAreRingsAndRulings) {
  QuadLayout l = test::cylinderLayout().layout;
  Chords c = computeChords(l);
  // Around: each patch's bottom and top arc (quarter circles) form a chord with nothing
  // else; the 4 vertical arcs form one chord.
  EXPECT_EQ(c.arcs.size(), 5u);
  // Max rule, h = 0.25: quarter circle (pi/2) -> round(6.28) = 6; height 2 -> 8.
  std::vector<int> counts = countsForEdgeLength(l, 0.25);
  setCounts(l, counts);
  EXPECT_TRUE(checkLayout(l).empty());
  for (const LayoutArc& a : l.arcs) {
    bool vertical = std::abs(a.polyline.front()[2] - a.polyline.back()[2]) > 1;
    EXPECT_EQ(a.count, vertical ? 8 : static_cast<int>(std::round(kPi / 2 / 0.25)));
  }
  EXPECT_EQ(quadCount(l, counts), 4u * 6u * 8u);
}

TEST(ArcCounts, MaxAndMeanRulesDifferOnUnequalChord) {
  // Stretch one x edge of the cube (only its length matters here): the x chord then has
  // arcs of lengths 2, 1, 1, 1.
  test::AnalyticLayout a = test::cubeLayout();
  QuadLayout& l = a.layout;
  for (LayoutArc& arc : l.arcs) {
    const Vec3 d = arc.polyline.back() - arc.polyline.front();
    if (std::abs(d[0]) > 0.5 && arc.polyline.front()[1] > 0.5 && arc.polyline.front()[2] > 0.5) {
      for (Vec3& p : arc.polyline) p[0] *= 2;
      break;
    }
  }
  std::vector<int> mx = countsForEdgeLength(l, 0.5, ChordLength::Max);
  std::vector<int> mean = countsForEdgeLength(l, 0.5, ChordLength::Mean);
  Chords c = computeChords(l);
  int stretched_chord = -1;
  for (size_t e = 0; e < l.arcs.size(); ++e)
    if (std::abs(polylineLength(l.arcs[e].polyline) - 2.0) < 1e-9) stretched_chord = c.chord_of_arc[e];
  ASSERT_GE(stretched_chord, 0);
  int arc = c.arcs[stretched_chord][0];
  EXPECT_EQ(mx[arc], 4);    // max length 2 / 0.5
  EXPECT_EQ(mean[arc], 3);  // mean length 1.25 / 0.5 = 2.5 -> 3
}

TEST(ArcCounts, FaceCountTargetIsMetClosely) {
  QuadLayout l = test::cubeLayout().layout;
  for (size_t target : {6u, 24u, 600u, 6000u}) {
    std::vector<int> counts = countsForFaceCount(l, target);
    // Cube: n x n per face, so 6 n^2 with n = round(1/h): 6, 24, 600 and 6000 ~ 6 * 31.6^2.
    size_t faces = quadCount(l, counts);
    EXPECT_LE(std::abs(double(faces) - double(target)), 0.07 * target) << target;
    std::set<int> distinct(counts.begin(), counts.end());
    EXPECT_EQ(distinct.size(), 1u);
  }
  EXPECT_EQ(quadCount(l, countsForFaceCount(l, 1)), 6u);  // never below one quad per patch
  EXPECT_THROW(countsForEdgeLength(l, 0.0), LayoutError);
  l.arcs[3].polyline[1][0] = NAN;
  EXPECT_THROW(countsForEdgeLength(l, 0.1), LayoutError);
}

TEST(ArcCounts, ReferenceCountsReplayOnAnInstance) {
  QuadLayout ref = test::torusLayout().layout;
  setCounts(ref, countsForEdgeLength(ref, 0.1));
  // Another instance: same graph, different geometry (a fatter torus sampled differently).
  QuadLayout inst = test::torusLayout().layout;
  for (LayoutArc& a : inst.arcs)
    for (Vec3& p : a.polyline) p *= 1.5;
  applyReferenceCounts(ref, inst, "fat.obj");
  for (size_t a = 0; a < ref.arcs.size(); ++a) EXPECT_EQ(inst.arcs[a].count, ref.arcs[a].count);
}

TEST(ArcCounts, ReplayFailureNamesInstanceAndFirstMismatch) {
  QuadLayout ref = test::cubeLayout().layout;
  setCounts(ref, countsForEdgeLength(ref, 0.25));
  QuadLayout inst = test::cubeLayout().layout;
  std::swap(inst.arcs[5].from, inst.arcs[5].to);
  try {
    applyReferenceCounts(ref, inst, "instance_07.stl");
    FAIL() << "expected a LayoutError";
  } catch (const LayoutError& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("instance_07.stl"), std::string::npos) << m;
    EXPECT_NE(m.find("arc 5: reference joins nodes"), std::string::npos) << m;
  }
  inst = test::cubeLayout().layout;
  inst.patches[4].sides[1].forward = !inst.patches[4].sides[1].forward;
  auto m = firstGraphMismatch(ref, inst);
  ASSERT_TRUE(m);
  EXPECT_NE(m->find("patch 4 right side"), std::string::npos) << *m;
  inst = test::cylinderLayout().layout;
  m = firstGraphMismatch(ref, inst);
  ASSERT_TRUE(m);
  EXPECT_EQ(*m, "patches: reference has 6, instance has 4");
}

}  // namespace
}  // namespace isoquad
