// The layout's validity checks and the discrete Gauss-Bonnet count (eq. (3) with boundaries).
#include "analytic_layouts.h"
#include "layout/arc_counts.h"
#include "layout/layout_checks.h"

#include <gtest/gtest.h>

namespace isoquad {
namespace {

using test::AnalyticLayout;

// The layout with every count set to n, which keeps opposite sides equal.
QuadLayout withCounts(QuadLayout l, int n = 2) {
  for (LayoutArc& a : l.arcs) a.count = n;
  return l;
}

bool mentions(const std::vector<std::string>& problems, const std::string& text) {
  for (const std::string& p : problems)
    if (p.find(text) != std::string::npos) return true;
  return false;
}

std::string joined(const std::vector<std::string>& problems) {
  std::string s;
  for (const std::string& p : problems) s += p + "\n";
  return s;
}

TEST(LayoutChecks, CubeIsValidWithEightValenceThreeNodes) {
  QuadLayout l = withCounts(test::cubeLayout().layout);
  EXPECT_EQ(l.nodes.size(), 8u);
  EXPECT_EQ(l.arcs.size(), 12u);
  for (const LayoutNode& n : l.nodes) {
    EXPECT_EQ(n.valence, 3);
    EXPECT_FALSE(n.on_boundary);
    EXPECT_TRUE(n.irregular);
  }
  LayoutCheckOptions o;
  o.expected_euler = 2;
  EXPECT_TRUE(checkLayout(l, o).empty()) << joined(checkLayout(l, o));
  EXPECT_EQ(gaussBonnetSumTimes4(l), 8);
}

TEST(LayoutChecks, GaussBonnetWithBoundaryOnDisksAndCylinder) {
  // One-quad disk: four boundary corners of valence 2, each (3 - 2)/4.
  QuadLayout square = withCounts(test::squareLayout().layout);
  EXPECT_EQ(gaussBonnetSumTimes4(square), 4);
  // O-grid disk: interior valence-3 nodes give 1/4 each, boundary valence-3 nodes 0.
  QuadLayout disk = withCounts(test::diskLayout().layout);
  ASSERT_EQ(disk.nodes.size(), 8u);
  int interior3 = 0, boundary3 = 0;
  for (const LayoutNode& n : disk.nodes) {
    EXPECT_EQ(n.valence, 3);
    (n.on_boundary ? boundary3 : interior3)++;
  }
  EXPECT_EQ(interior3, 4);
  EXPECT_EQ(boundary3, 4);
  EXPECT_EQ(gaussBonnetSumTimes4(disk), 4);
  // Cylinder: eight regular boundary nodes, chi = 0.
  QuadLayout cyl = withCounts(test::cylinderLayout().layout);
  EXPECT_EQ(cyl.nodes.size(), 8u);
  EXPECT_EQ(gaussBonnetSumTimes4(cyl), 0);
  for (const LayoutNode& n : cyl.nodes) EXPECT_FALSE(n.irregular);

  LayoutCheckOptions o;
  o.expected_euler = 1;
  EXPECT_TRUE(checkLayout(square, o).empty()) << joined(checkLayout(square, o));
  EXPECT_TRUE(checkLayout(disk, o).empty()) << joined(checkLayout(disk, o));
  o.expected_euler = 0;
  EXPECT_TRUE(checkLayout(cyl, o).empty()) << joined(checkLayout(cyl, o));
}

TEST(LayoutChecks, TorusHasNoIrregularNode) {
  QuadLayout l = withCounts(test::torusLayout().layout);
  EXPECT_EQ(l.nodes.size(), 4u);
  EXPECT_EQ(l.arcs.size(), 8u);
  for (const LayoutNode& n : l.nodes) EXPECT_FALSE(n.irregular);
  LayoutCheckOptions o;
  o.expected_euler = 0;
  EXPECT_TRUE(checkLayout(l, o).empty()) << joined(checkLayout(l, o));
}

TEST(LayoutChecks, WrongSurfaceEulerCharacteristicIsEquationThree) {
  QuadLayout cyl = withCounts(test::cylinderLayout().layout);
  LayoutCheckOptions o;
  o.expected_euler = 2;  // as if the layout claimed to cover a sphere
  auto problems = checkLayout(cyl, o);
  ASSERT_EQ(problems.size(), 1u) << joined(problems);
  EXPECT_NE(problems[0].find("eq. (3)"), std::string::npos);
  EXPECT_NE(problems[0].find("chi = 2"), std::string::npos);
}

TEST(LayoutChecks, MissingPatchLeavesBoundaryThatEquationThreeCatches) {
  // A cube without its top face: still a consistent layout, but of a disk, not a sphere.
  AnalyticLayout a = test::cubeLayout();
  a.layout.patches.pop_back();
  annotateLayout(a.layout);
  QuadLayout l = withCounts(a.layout);
  EXPECT_TRUE(checkLayout(l).empty()) << joined(checkLayout(l));
  LayoutCheckOptions o;
  o.expected_euler = 2;
  EXPECT_TRUE(mentions(checkLayout(l, o), "eq. (3): the valence sum gives chi = 1"));
}

TEST(LayoutChecks, OppositeCountsMustMatchAndBePositive) {
  QuadLayout l = withCounts(test::cubeLayout().layout);
  l.arcs[l.patches[0].sides[2].arc].count = 5;  // top of patch 0 differs from its bottom
  auto problems = checkLayout(l);
  EXPECT_TRUE(mentions(problems, "patch 0 (id 0): opposite sides bottom")) << joined(problems);
  l = withCounts(test::cubeLayout().layout, 0);
  EXPECT_TRUE(mentions(checkLayout(l), "has subdivision count 0"));
  LayoutCheckOptions no_counts;
  no_counts.require_counts = false;
  EXPECT_TRUE(checkLayout(l, no_counts).empty());
}

TEST(LayoutChecks, BrokenChainAndRepeatedCornerAreNamed) {
  QuadLayout l = withCounts(test::cubeLayout().layout);
  std::swap(l.patches[2].sides[1], l.patches[2].sides[2]);
  auto problems = checkLayout(l);
  EXPECT_TRUE(mentions(problems, "patch 2 (id 2): right side")) << joined(problems);

  l = withCounts(test::cubeLayout().layout);
  const int a = l.patches[2].sides[0].arc;
  l.patches[2].sides = {{{a, true}, {a, false}, {a, true}, {a, false}}};
  problems = checkLayout(l);
  EXPECT_TRUE(mentions(problems, "are not 4 distinct nodes")) << joined(problems);
}

TEST(LayoutChecks, FlippedPatchIsInconsistentOrientation) {
  QuadLayout l = withCounts(test::cubeLayout().layout);
  // Walk patch 3 clockwise: reverse the side order and every side's direction.
  LayoutPatch& p = l.patches[3];
  std::array<PatchSide, 4> s = p.sides;
  for (int k = 0; k < 4; ++k) p.sides[k] = {s[3 - k].arc, !s[3 - k].forward};
  auto problems = checkLayout(l);
  EXPECT_TRUE(mentions(problems, "inconsistent orientation")) << joined(problems);
}

TEST(LayoutChecks, ArcOnThreePatchesAndStaleFlagsAreReported) {
  QuadLayout l = withCounts(test::cubeLayout().layout);
  l.patches.push_back(l.patches[0]);
  l.patches.back().id = 99;
  auto problems = checkLayout(l);
  EXPECT_TRUE(mentions(problems, "borders 3 patch sides")) << joined(problems);

  l = withCounts(test::cubeLayout().layout);
  l.nodes[4].valence = 4;
  l.arcs[1].boundary = true;
  problems = checkLayout(l);
  EXPECT_TRUE(mentions(problems, "node 4: stored valence 4, its arcs give 3")) << joined(problems);
  EXPECT_TRUE(mentions(problems, "arc 1 is flagged boundary")) << joined(problems);
}

TEST(LayoutChecks, BadIndicesAndLoosePolylinesAreNamed) {
  QuadLayout l = withCounts(test::cubeLayout().layout);
  l.patches[1].sides[0].arc = 40;
  auto problems = checkLayout(l);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("patch 1 (id 1): bottom side names arc 40"), std::string::npos);

  l = withCounts(test::cubeLayout().layout);
  l.arcs[7].polyline.back() += Vec3(0.1, 0, 0);
  EXPECT_TRUE(mentions(checkLayout(l), "arc 7: polyline ends away from its end node"));
  EXPECT_THROW(requireValidLayout(l, "cube.json"), LayoutError);
  try {
    requireValidLayout(l, "cube.json");
  } catch (const LayoutError& e) {
    EXPECT_NE(std::string(e.what()).find("cube.json: invalid quad layout"), std::string::npos);
  }
}

}  // namespace
}  // namespace isoquad
