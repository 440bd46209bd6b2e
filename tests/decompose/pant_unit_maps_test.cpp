// The paper-maps construction of the four-cuboid pant (pant_unit_maps.h, pant_feature_curves.h)
// on smooth pants: P_T3, P_T1, P_T2 are cylinders with unflipped maps (also the open ones, fill
// removed), C maps into U_Tk and back onto itself, W_S1 / W_S2 from the leg maps pass through
// their points of C and bound P_1 / P_2 with unflipped U_1 / U_2, C out of hub order is refused,
// the layout is the four-cuboid's, replay keeps connectivity, and layout.json carries the construction.
// Sharp hub (C on the hub loop): the flanged pant is still a pant with C inside, its W_S1 / W_S2
// pass through C and stay off the flange, its U_1 / U_2 have no folds, C out of order or off
// the pant is refused, and a pant whose hub is a sharp rim (a collar on one hole) lays out as
// the four-cuboid and replays on a stretched copy with identical connectivity.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "decompose/decompose.h"
#include "decompose/cuboid/pant_branch_arcs.h"
#include "decompose/cuboid/pant_feature_curves.h"
#include "decompose/cuboid/pant_four_cuboid.h"
#include "decompose/cuboid/pant_unit_maps.h"
#include "family/build_instance.h"
#include "family/replay_layout.h"
#include "layout/layout_checks.h"
#include "quads/family_checks.h"
#include "support/shapes.h"
#include "surface/curve_intersection.h"
#include "surface/harmonic.h"
#include "surface/point_location.h"

namespace isoquad {
namespace {

LayoutRequest paperRequest() {
  LayoutRequest r;
  r.edge_length = 0.1;
  r.options.templates.pant.scheme = PantScheme::FourCuboid;
  r.options.templates.pant.construction = CuboidConstruction::PaperMaps;
  return r;
}

TEST(PantUnitMaps, TheTemporaryCylinderIsACylinderAndItsSquareMapHasNoFlips) {
  TriMesh m = test::makePants(8);
  auto loops = boundary_loops(m);
  ASSERT_EQ(loops.size(), 3u);
  auto r = hubCylinderMap(m, loops[0], loops[1], loops[2]);
  ASSERT_TRUE(r.ok()) << r.error;
  const TriMesh& c = r.value.cylinder;
  EXPECT_EQ(boundary_loops(c).size(), 2u);
  EXPECT_EQ(long(c.n_vertices()) - long(c.n_edges()) + long(c.n_faces()), 0);
  EXPECT_TRUE(r.value.map.map.flipped.empty());
  EXPECT_EQ(r.value.map.cut.patches.size(), 1u);
  // the seeds lie on B1 and B2, and the seam between them runs through the filled hub
  EXPECT_LT(interpolate(c, r.value.map.u, r.value.seed_b1), 1e-9);
  EXPECT_GT(interpolate(c, r.value.map.u, r.value.seed_b2), 1 - 1e-9);
  size_t in_fill = 0;
  for (auto& p : r.value.map.seam.points) in_fill += !onCore(r.value, p);
  EXPECT_GT(in_fill, 0u);
}

TEST(PantUnitMaps, FeaturePointsMapIntoTheSquareAndBackOntoThemselves) {
  TriMesh m = test::makePants(8);
  auto loops = boundary_loops(m);
  auto lines = fourCuboid(m, loops[0], loops[1], loops[2], true);  // C: the quarter-length corners
  ASSERT_TRUE(lines.ok()) << lines.error;
  auto r = hubCylinderMap(m, loops[0], loops[1], loops[2]);
  ASSERT_TRUE(r.ok()) << r.error;
  UvLocator locator(r.value.map.cut.patches[0].mesh, r.value.map.map.uv);
  for (int i = 0; i < 4; ++i) {
    auto im = cylinderSquareImages(r.value, lines.value.nodes[size_t(i)]);
    ASSERT_TRUE(im.ok()) << "c" << i << ": " << im.error;
    ASSERT_EQ(im.value.size(), 1u) << "c" << i << " on the seam";
    const Eigen::Vector2d uv = im.value[0];
    EXPECT_TRUE(uv.x() > 0 && uv.x() < 1 && uv.y() > 0 && uv.y() < 1) << "c" << i;
    auto back = locator.locate(uv);
    ASSERT_TRUE(back.ok()) << back.error;
    const SurfacePoint p = to_original(r.value.cylinder, r.value.map.cut, 0, back.value);
    EXPECT_LT((position(r.value.cylinder, p) - position(m, lines.value.nodes[size_t(i)])).norm(), 1e-9) << "c" << i;
  }
}

TEST(PantUnitMaps, FreeSidesStartAtTheirFeaturePointsAndDifferFromTheHarmonicLines) {
  TriMesh m = test::makePants(8);
  auto loops = boundary_loops(m);
  FourCuboidOptions o;
  o.construction = CuboidConstruction::PaperMaps;
  for (bool sharp : {true, false}) {
    auto paper = fourCuboid(m, loops[0], loops[1], loops[2], sharp, o);
    ASSERT_TRUE(paper.ok()) << paper.error;
    auto lines = fourCuboid(m, loops[0], loops[1], loops[2], sharp);
    ASSERT_TRUE(lines.ok()) << lines.error;
    // 12 cuboid edges and the branch arcs (Step 3 [B]) to the points of D on the legs (and a smooth hub's loop)
    const size_t nd = sharp ? 8 : 12;
    ASSERT_EQ(paper.value.arcs.size(), 12 + nd);
    ASSERT_EQ(paper.value.branch_nodes.size(), nd);
    auto node = [&](int i) { return i < 8 ? paper.value.nodes[size_t(i)] : paper.value.branch_nodes[size_t(i - 8)]; };
    std::vector<int> degree(8 + nd, 0);
    for (auto& a : paper.value.arcs) {
      ++degree[size_t(a.from)], ++degree[size_t(a.to)];
      ASSERT_GE(a.curve.points.size(), 2u);
      EXPECT_EQ(first_broken_segment(m, a.curve), -1);
      // every edge starts and ends at its nodes: the W_S pieces pass through the points of C
      EXPECT_LT((position(m, a.curve.points.front()) - position(m, node(a.from))).norm(), 1e-9);
      EXPECT_LT((position(m, a.curve.points.back()) - position(m, node(a.to))).norm(), 1e-9);
    }
    for (int i = 0; i < int(8 + nd); ++i) EXPECT_EQ(degree[size_t(i)], i < 4 ? (sharp ? 4 : 5) : i < 8 ? 4 : 1) << "node " << i;
    for (int i = 0; i < 4; ++i)  // same feature points C ...
      EXPECT_LT((position(m, paper.value.nodes[size_t(i)]) - position(m, lines.value.nodes[size_t(i)])).norm(), 1e-12);
    double moved = 0;  // ... but other curves between them
    for (int i = 4; i < 8; ++i)
      moved = std::max(moved, (position(m, paper.value.nodes[size_t(i)]) - position(m, lines.value.nodes[size_t(i)])).norm());
    EXPECT_GT(moved, 1e-4) << (sharp ? "sharp" : "smooth") << " hub";
  }
}

TEST(PantUnitMaps, LegCylindersAreCylindersWithUnflippedSquareMapsHoldingC) {
  TriMesh m = test::makePants(8);
  auto loops = boundary_loops(m);
  auto lines = fourCuboid(m, loops[0], loops[1], loops[2], false);  // smooth hub: C inside the pant
  ASSERT_TRUE(lines.ok()) << lines.error;
  const std::vector<SurfacePoint> C(lines.value.nodes.begin(), lines.value.nodes.begin() + 4);
  std::array<std::array<Eigen::Vector2d, 4>, 3> image;
  for (int k : {1, 2}) {
    auto r = branchCylinderMap(m, loops[size_t(k)], loops[0], loops[size_t(3 - k)], C, k);
    ASSERT_TRUE(r.ok()) << "k=" << k << ": " << r.error;
    const HubCylinderMap& cm = r.value.map;
    EXPECT_EQ(boundary_loops(cm.cylinder).size(), 2u) << "P_T" << k;
    EXPECT_EQ(long(cm.cylinder.n_vertices()) - long(cm.cylinder.n_edges()) + long(cm.cylinder.n_faces()), 0) << "P_T" << k;
    EXPECT_TRUE(cm.map.map.flipped.empty()) << "U_T" << k;
    // the paper's U_Tk (fill triangles removed): the piece opened into one disk, no folded face
    EXPECT_TRUE(check_disk(r.value.open.cut.patches[0].mesh).ok()) << "open U_T" << k;
    EXPECT_TRUE(r.value.open.map.flipped.empty()) << "open U_T" << k;
    EXPECT_GT(r.value.level, 0.0);
    EXPECT_LT(r.value.level, 1.0);
    size_t in_fill = 0;
    for (auto& p : cm.map.seam.points) in_fill += !onCore(cm, p);
    EXPECT_GT(in_fill, 0u) << "the seam of U_T" << k << " misses the filled W_T" << k;
    // W_Tk passes through the point of C where f_k is least (its segments are straight in their faces)
    double nearest = 1e300;
    const auto& w = r.value.w_t.points;
    for (auto& c : C)
      for (size_t i = 0; i < w.size(); ++i) {
        const Vec3 a = position(m, w[i]), d = position(m, w[(i + 1) % w.size()]) - a, x = position(m, c);
        const double t = d.sqrnorm() > 0 ? std::clamp((x - a).dot(d) / d.sqrnorm(), 0.0, 1.0) : 0.0;
        nearest = std::min(nearest, (a + t * d - x).norm());
      }
    EXPECT_LT(nearest, 1e-9) << "W_T" << k;
    // every point of C maps into U_Tk and back onto itself
    UvLocator locator(cm.map.cut.patches[0].mesh, cm.map.map.uv);
    for (size_t i = 0; i < C.size(); ++i) {
      auto uv = branchSquareImage(m, r.value, C[i]);
      ASSERT_TRUE(uv.ok()) << "k=" << k << " c" << i << ": " << uv.error;
      EXPECT_TRUE(uv.value.x() >= 0 && uv.value.x() <= 1 && uv.value.y() >= 0 && uv.value.y() <= 1) << "c" << i;
      image[size_t(k)][i] = uv.value;
      auto back = locator.locate(uv.value);
      ASSERT_TRUE(back.ok()) << back.error;
      const SurfacePoint onPiece = to_original(cm.cylinder, cm.map.cut, 0, back.value);
      const SurfacePoint onPant = to_original(m, r.value.pieces, r.value.piece, onPiece);
      EXPECT_LT((position(m, onPant) - position(m, C[i])).norm(), 1e-9) << "k=" << k << " c" << i;
    }
  }
  // The generated pant is mirror-symmetric (B1 <-> B2, c0 <-> c1, c3 <-> c2): so are U_T1 and
  // U_T2, up to the direction of v.
  const int mirror[4] = {1, 0, 3, 2};
  for (size_t i = 0; i < 4; ++i) {
    const Eigen::Vector2d a = image[1][i], b = image[2][size_t(mirror[i])];
    EXPECT_NEAR(a.x(), b.x(), 1e-3) << "c" << i;
    EXPECT_NEAR(a.y(), 1 - b.y(), 1e-3) << "c" << i;
  }
}

// The hub-square corners and pieces of the paper-maps construction on a smooth hub (on the pant).
FourCuboid hubPart(const TriMesh& m, const std::vector<std::vector<int>>& loops) {
  FourCuboidOptions o;
  o.construction = CuboidConstruction::PaperMaps;
  auto r = fourCuboid(m, loops[0], loops[1], loops[2], false, o);
  EXPECT_TRUE(r.ok()) << r.error;
  FourCuboid h;
  if (!r.ok()) return h;
  h.nodes = r.value.nodes;
  for (auto& a : r.value.arcs)
    if (a.on_hub) h.arcs.push_back(a);
  return h;
}

bool passesThrough(const TriMesh& m, const SurfaceCurve& c, const SurfacePoint& p) {
  for (auto& q : c.points)
    if ((position(m, q) - position(m, p)).norm() < 1e-12) return true;
  return false;
}

// The hub-square corners and pieces of a sharp hub (the hub loop itself), with C by the quarter-length rule.
FourCuboid sharpHubPart(const TriMesh& m, const std::vector<std::vector<int>>& loops) {
  auto r = fourCuboid(m, loops[0], loops[1], loops[2], true);  // the corners and hub pieces do not depend on the construction
  EXPECT_TRUE(r.ok()) << r.error;
  FourCuboid h;
  if (!r.ok()) return h;
  h.nodes = r.value.nodes;
  for (auto& a : r.value.arcs)
    if (a.on_hub) h.arcs.push_back(a);
  return h;
}

TEST(PantUnitMaps, LegFeatureCurvesPassThroughCAndBoundLegCylindersWithUnflippedMaps) {
  TriMesh m = test::makePants(8);
  auto loops = boundary_loops(m);
  FourCuboid h = hubPart(m, loops);
  ASSERT_EQ(h.arcs.size(), 4u);
  auto L = legFeatureCurves(m, loops[0], loops[1], loops[2], h, {1.0 / 3, 2.0 / 3});
  ASSERT_TRUE(L.ok()) << L.error;
  const SurfaceCurve* w[2] = {&L.value.w_s1, &L.value.w_s2};
  const int through[2][2] = {{0, 3}, {1, 2}};
  for (int s = 0; s < 2; ++s) {
    EXPECT_TRUE(w[s]->closed);
    EXPECT_EQ(first_broken_segment(m, *w[s]), -1) << "W_S" << s + 1;
    for (int i : through[s]) EXPECT_TRUE(passesThrough(m, *w[s], h.nodes[size_t(i)])) << "W_S" << s + 1 << " misses c" << i;
  }
  EXPECT_TRUE(passesThrough(m, L.value.w_s1, L.value.n4) && passesThrough(m, L.value.w_s1, L.value.n5));
  EXPECT_TRUE(passesThrough(m, L.value.w_s2, L.value.n6) && passesThrough(m, L.value.w_s2, L.value.n7));
  // Step 2: P_k = the pant cut along W_Sk without B_k's branch, filled: a cylinder whose
  // square map U_k has no flipped face; the other piece holds B_k alone (W_Sk goes round it).
  for (int k : {1, 2}) {
    auto P = cylinderBeyond(m, *w[k - 1], loops[0], loops[size_t(3 - k)], std::to_string(k));
    ASSERT_TRUE(P.ok()) << "P_" << k << ": " << P.error;
    const TriMesh& c = P.value.map.cylinder;
    EXPECT_EQ(boundary_loops(c).size(), 2u) << "P_" << k;
    EXPECT_EQ(long(c.n_vertices()) - long(c.n_edges()) + long(c.n_faces()), 0) << "P_" << k;
    EXPECT_TRUE(P.value.map.map.map.flipped.empty()) << "U_" << k;
    EXPECT_TRUE(P.value.open.map.flipped.empty()) << "open U_" << k;
    ASSERT_EQ(P.value.pieces.patches.size(), 2u) << "P_" << k;
    EXPECT_EQ(boundary_loops(P.value.pieces.patches[size_t(1 - P.value.piece)].mesh).size(), 2u) << "B_" << k << "'s branch";
  }
  // The generated pant is mirror-symmetric (B1 <-> B2): so are the two free sides.
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(length(m, L.value.x_plus[size_t(i)]), length(m, L.value.x_minus[size_t(i)]), 1e-3) << "free-side piece " << i;
}

TEST(PantUnitMaps, LegFeatureCurvesRefuseCOutOfHubOrderAlongV) {
  TriMesh m = test::makePants(8);
  auto loops = boundary_loops(m);
  FourCuboid h = hubPart(m, loops);
  std::swap(h.nodes[1], h.nodes[3]);  // C no longer in hub-loop order
  auto L = legFeatureCurves(m, loops[0], loops[1], loops[2], h, {1.0 / 3, 2.0 / 3});
  ASSERT_FALSE(L.ok());
  EXPECT_NE(L.error.find("not in the order"), std::string::npos) << L.error;
}

TEST(PantUnitMaps, LegConstructionHoldsOverHubSquareLevelsAndRefusesALowOneByItsClassification) {
  for (int n : {8, 12}) {
    TriMesh m = test::makePants(n);
    auto loops = boundary_loops(m);
    FourCuboidOptions o;
    o.construction = CuboidConstruction::PaperMaps;
    for (double level : {0.25, 0.3, 0.35}) {
      o.hub_square_level = level;
      auto r = fourCuboid(m, loops[0], loops[1], loops[2], false, o);
      ASSERT_TRUE(r.ok()) << "makePants(" << n << ") level " << level << ": " << r.error;
      EXPECT_EQ(r.value.arcs.size(), 24u);
      for (auto& a : r.value.arcs) EXPECT_EQ(first_broken_segment(m, a.curve), -1);
    }
    // Near the hub, U_T1's seam crosses the hub square off its B1 quarter: refused by name.
    o.hub_square_level = 0.15;
    auto low = fourCuboid(m, loops[0], loops[1], loops[2], false, o);
    ASSERT_FALSE(low.ok());
    EXPECT_NE(low.error.find("not in the order c0, c1, c2, c3 along v"), std::string::npos) << low.error;
  }
}

TEST(PantUnitMaps, LegCylindersRefuseFeaturePointsOnTheLoops) {
  TriMesh m = test::makePants(8);
  auto loops = boundary_loops(m);
  auto lines = fourCuboid(m, loops[0], loops[1], loops[2], true);  // sharp hub: C on the hub loop
  ASSERT_TRUE(lines.ok()) << lines.error;
  const std::vector<SurfacePoint> C(lines.value.nodes.begin(), lines.value.nodes.begin() + 4);
  auto r = branchCylinderMap(m, loops[1], loops[0], loops[2], C, 1);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error.find("C must lie inside the pant"), std::string::npos) << r.error;
}

TEST(PantUnitMaps, SharpHubRefusesFeaturePointsOutOfHubOrderAndOffThePant) {
  TriMesh m = test::makePants(8);
  auto loops = boundary_loops(m);
  FourCuboid h = sharpHubPart(m, loops);
  FourCuboid swapped = h;
  std::swap(swapped.nodes[1], swapped.nodes[3]);  // C no longer in hub-loop order
  auto r = paperMapsSharpHub(m, loops[0], loops[1], loops[2], swapped, {1.0 / 3, 2.0 / 3});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error.find("not in the order"), std::string::npos) << r.error;
  // a point of C that is not a point of the pant
  FourCuboid off = h;
  off.nodes[3] = SurfacePoint::in_face(OpenMesh::FaceHandle(int(m.n_faces()) + 5), {0.3, 0.3, 0.4});
  auto o = paperMapsSharpHub(m, loops[0], loops[1], loops[2], off, {1.0 / 3, 2.0 / 3});
  ASSERT_FALSE(o.ok());
  EXPECT_NE(o.error.find("c3"), std::string::npos) << o.error;
}

TEST(PantUnitMaps, LayoutIsTheFourCuboidsAndReplaysWithIdenticalConnectivity) {
  TriMesh ref = test::makePants(12);
  FamilyLayout f = layoutReference(ref, paperRequest(), "pants");
  EXPECT_EQ(f.layout.nodes.size(), 20u);
  EXPECT_EQ(f.layout.patches.size(), 15u);
  LayoutCheckOptions o;
  o.expected_euler = -1;
  auto problems = checkLayout(f.layout, o);
  EXPECT_TRUE(problems.empty()) << problems.front();
  size_t v5 = 0;
  for (auto& n : f.layout.nodes) v5 += !n.on_boundary && n.valence == 5;
  EXPECT_EQ(v5, 4u);
  InstanceQuads a = meshInstance(ref, f, "pants");
  TriMesh other = test::stretched(test::makePants(12));
  InstanceQuads b = meshInstance(other, f, "pants_stretched");
  EXPECT_EQ(a.quality.pure_quad_ratio, 1.0);
  EXPECT_EQ(b.quality.pure_quad_ratio, 1.0);
  EXPECT_EQ(a.flipped + b.flipped + a.quality.inverted + b.quality.inverted, 0u);
  EXPECT_GT(a.quality.sj_min, 0.0);
  EXPECT_FALSE(firstConnectivityDifference({&a.quads, &b.quads}, {"pants", "pants_stretched"}));
  // the legs' nodes are the pant's own D (Step 3 [B]), not the annulus template's: each of the
  // fourCuboid's D points on this mesh is a layout node
  auto loops = boundary_loops(ref);
  auto recordId = [&](const std::vector<int>& l) {  // the record's loop with this loop's centroid
    Vec3 c(0, 0, 0);
    for (int v : l) c += ref.point(OpenMesh::VertexHandle(v)) / double(l.size());
    int best = 0;
    for (size_t i = 1; i < f.record.loops.size(); ++i)
      if ((f.record.loops[i].centroid - c).norm() < (f.record.loops[size_t(best)].centroid - c).norm()) best = int(i);
    return best;
  };
  ASSERT_EQ(f.record.pant_hubs.size(), 1u);
  std::vector<std::pair<int, size_t>> legs;
  size_t hub = 0;
  for (size_t i = 0; i < 3; ++i) {
    if (recordId(loops[i]) == f.record.pant_hubs[0]) hub = i;
    else legs.emplace_back(recordId(loops[i]), i);
  }
  ASSERT_EQ(legs.size(), 2u);
  std::sort(legs.begin(), legs.end());  // B1: the lower loop id
  FourCuboidOptions fo;
  fo.construction = CuboidConstruction::PaperMaps;
  auto fc = fourCuboid(ref, loops[hub], loops[legs[0].second], loops[legs[1].second], false, fo);
  ASSERT_TRUE(fc.ok()) << fc.error;
  for (auto& d : fc.value.branch_nodes) {
    double nearest = 1e300;
    for (auto& n : f.layout.nodes) nearest = std::min(nearest, (n.position - position(ref, d)).norm());
    EXPECT_LT(nearest, 1e-6);
  }
  // a layout whose record lacks D's directions on a leg cannot be replayed: refused by name
  FamilyLayout stale = f;
  stale.record.loop_directions[size_t(legs[0].first)].clear();
  try {
    meshInstance(other, stale, "pants_stale");
    ADD_FAILURE() << "a layout without D's directions was replayed";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("records 0 directions of D on"), std::string::npos) << e.what();
  }
  // layout.json records the construction, so a replay from the file uses it
  const std::string path = std::string(ISOQUAD_TEST_OUT) + "/decompose_paper_maps_layout.json";
  saveFamilyLayout(f, path);
  EXPECT_EQ(loadFamilyLayout(path).options.templates.pant.construction, CuboidConstruction::PaperMaps);
}

TEST(PantUnitMaps, SharpHubLegCurvesPassThroughCAndStayOffTheFlange) {
  TriMesh m = test::makePants(8);
  auto loops = boundary_loops(m);
  FourCuboid h = sharpHubPart(m, loops);
  ASSERT_EQ(h.arcs.size(), 4u);
  auto F = hubFlange(m, loops[0], kHubFlangeScale);
  ASSERT_TRUE(F.ok()) << F.error;
  // the flange keeps every pant handle and turns the hub into an interior curve: still a pant
  EXPECT_EQ(boundary_loops(F.value.mesh).size(), 3u);
  EXPECT_EQ(long(F.value.mesh.n_vertices()) - long(F.value.mesh.n_edges()) + long(F.value.mesh.n_faces()), -1);
  for (int v : loops[0]) EXPECT_FALSE(F.value.mesh.is_boundary(OpenMesh::VertexHandle(v)));
  // C lies inside the flanged pant: f1, f2 at C below 1, so W_T1, W_T2 are iso-curves (Step 1 [B])
  const std::vector<SurfacePoint> C(h.nodes.begin(), h.nodes.begin() + 4);
  for (int k : {1, 2}) {
    auto T = branchCylinderMap(F.value.mesh, loops[size_t(k)], F.value.rim, loops[size_t(3 - k)], C, k);
    ASSERT_TRUE(T.ok()) << "k=" << k << ": " << T.error;
    EXPECT_GT(T.value.level, 0.0);
    EXPECT_LT(T.value.level, 1.0);
    EXPECT_TRUE(T.value.open.map.flipped.empty()) << "open U_T" << k;
  }
  auto L = legFeatureCurves(F.value.mesh, F.value.rim, loops[1], loops[2], h, {1.0 / 3, 2.0 / 3});
  ASSERT_TRUE(L.ok()) << L.error;
  const SurfaceCurve* w[2] = {&L.value.w_s1, &L.value.w_s2};
  const int through[2][2] = {{0, 3}, {1, 2}};
  for (int s = 0; s < 2; ++s) {
    EXPECT_TRUE(w[s]->closed);
    EXPECT_EQ(first_broken_segment(m, *w[s]), -1) << "W_S" << s + 1 << " on the pant";
    for (auto& p : w[s]->points) EXPECT_TRUE(onPant(F.value, p)) << "W_S" << s + 1 << " enters the flange";
    for (int i : through[s]) EXPECT_TRUE(passesThrough(m, *w[s], h.nodes[size_t(i)])) << "W_S" << s + 1 << " misses c" << i;
  }
  // Step 2 on the flanged pant: U_1, U_2 without folds
  for (int k : {1, 2}) {
    auto P = cylinderBeyond(F.value.mesh, *w[k - 1], F.value.rim, loops[size_t(3 - k)], std::to_string(k));
    ASSERT_TRUE(P.ok()) << "P_" << k << ": " << P.error;
    EXPECT_TRUE(P.value.map.map.map.flipped.empty()) << "U_" << k;
    EXPECT_TRUE(P.value.open.map.flipped.empty()) << "open U_" << k;
  }
  // mirror-symmetric pant (B1 <-> B2): so are the two free sides, up to the flange's diagonals
  // (every flange quad split the same way round, which the mirror does not keep: 4% here; a
  // fan per quad kept the symmetry but its slivers folded U_T1)
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(length(m, L.value.x_plus[size_t(i)]) / length(m, L.value.x_minus[size_t(i)]), 1.0, 0.06) << "free-side piece " << i;
}

TEST(PantUnitMaps, SharpHubRefusesAFlangeOnALoopThatIsNotABoundary) {
  TriMesh m = test::makePants(8);
  auto loops = boundary_loops(m);
  auto F = hubFlange(m, loops[0], kHubFlangeScale);
  ASSERT_TRUE(F.ok()) << F.error;
  auto again = hubFlange(F.value.mesh, loops[0], kHubFlangeScale);  // the hub is interior now
  ASSERT_FALSE(again.ok());
  EXPECT_NE(again.error.find("not a boundary loop"), std::string::npos) << again.error;
  EXPECT_FALSE(hubFlange(m, loops[0], 1.0).ok());
}

// makePants(n) with a vertical collar (2 rows, height 0.3) on the hole centred on +z: the rim
// becomes a sharp closed curve (the sphere meets the collar at ~65 degrees), the hub of a
// pant region whose third branch is the collar, as the T-shape's junction curve is.
TriMesh collaredPants(int n) {
  TriMesh m = test::makePants(n);
  auto loops = boundary_loops(m);
  size_t top = 0;
  auto cz = [&](const std::vector<int>& l) {
    double z = 0;
    for (int v : l) z += m.point(OpenMesh::VertexHandle(v))[2];
    return z / double(l.size());
  };
  for (size_t i = 1; i < loops.size(); ++i)
    if (cz(loops[i]) > cz(loops[top])) top = i;
  std::vector<int> ring = loops[top];
  // the rim (the block's square on the sphere) rounded onto one circle of latitude, so that
  // the collar's walls meet at small angles (square corners would make them sharp creases)
  double polar = 0;
  for (int v : ring) polar += std::acos(std::clamp(double(m.point(OpenMesh::VertexHandle(v))[2]), -1.0, 1.0)) / double(ring.size());
  for (int v : ring) {
    const Vec3 p = m.point(OpenMesh::VertexHandle(v));
    const double az = std::atan2(p[1], p[0]);
    m.set_point(OpenMesh::VertexHandle(v), Vec3(std::sin(polar) * std::cos(az), std::sin(polar) * std::sin(az), std::cos(polar)));
  }
  for (int row = 1; row <= 2; ++row) {
    std::vector<int> next;
    for (int v : ring) next.push_back(m.add_vertex(m.point(OpenMesh::VertexHandle(v)) + Vec3(0, 0, 0.15)).idx());
    for (size_t i = 0; i < ring.size(); ++i) {
      const size_t j = (i + 1) % ring.size();
      OpenMesh::VertexHandle a(ring[i]), b(ring[j]), a2(next[i]), b2(next[j]);
      auto h = m.find_halfedge(a, b);
      if (!h.is_valid() || !m.is_boundary(h)) std::swap(a, b), std::swap(a2, b2);
      m.add_face(a, b, b2), m.add_face(a, b2, a2);
    }
    ring = next;
  }
  return m;
}

TEST(PantUnitMaps, SharpHubLayoutIsTheFourCuboidsAndReplaysWithIdenticalConnectivity) {
  TriMesh ref = collaredPants(12);
  LayoutRequest r = paperRequest();
  r.options.features.corner_turn_deg = 170;  // the square-ish rim's turns are not corners
  std::vector<std::string> regions;
  FamilyLayout f = layoutReference(ref, r, "collared", &regions);
  ASSERT_EQ(regions.size(), 2u);  // the pant (hub: the sharp rim) and the collar annulus
  EXPECT_EQ(f.layout.nodes.size(), 20u);
  EXPECT_EQ(f.layout.patches.size(), 15u);
  LayoutCheckOptions o;
  o.expected_euler = -1;
  auto problems = checkLayout(f.layout, o);
  EXPECT_TRUE(problems.empty()) << problems.front();
  size_t v5 = 0;
  for (auto& n : f.layout.nodes) v5 += !n.on_boundary && n.valence == 5;
  EXPECT_EQ(v5, 4u);
  InstanceQuads a = meshInstance(ref, f, "collared");
  TriMesh other = test::stretched(collaredPants(12));
  InstanceQuads b = meshInstance(other, f, "collared_stretched");
  EXPECT_EQ(a.quality.pure_quad_ratio, 1.0);
  EXPECT_EQ(b.quality.pure_quad_ratio, 1.0);
  EXPECT_EQ(a.flipped + b.flipped + a.quality.inverted + b.quality.inverted, 0u);
  EXPECT_GT(a.quality.sj_min, 0.0);
  EXPECT_GT(b.quality.sj_min, 0.0);
  EXPECT_FALSE(firstConnectivityDifference({&a.quads, &b.quads}, {"collared", "collared_stretched"}));
  // the free sides differ from the harmonic-lines construction's (same nodes 0-3, other curves)
  LayoutRequest lines = r;
  lines.options.templates.pant.construction = CuboidConstruction::HarmonicLines;
  TriMesh ref2 = collaredPants(12);
  FamilyLayout g = layoutReference(ref2, lines, "collared");
  ASSERT_EQ(g.layout.nodes.size(), f.layout.nodes.size());
  double moved = 0;
  for (size_t i = 0; i < f.layout.nodes.size(); ++i) moved = std::max(moved, (f.layout.nodes[i].position - g.layout.nodes[i].position).norm());
  EXPECT_GT(moved, 1e-3);
}

// The real branch glued across a sharp hub (hubArm, used by the builder instead of a flange when
// the region across the hub is an annulus): a collar made as its own mesh on the pant's hub
// loop. The glued mesh is the paper's pant (genus 0, 3 loops), the pant's elements keep their
// indices, the rim is the collar's far loop; a collar off the hub loop is refused by name.
TEST(PantUnitMaps, TheRealBranchGluesOnTheHubAndKeepsThePantsIndices) {
  TriMesh pant = test::makePants(12);
  auto loops = boundary_loops(pant);
  const std::vector<int>& hub = loops[0];
  TriMesh collar;
  std::vector<int> foot, top;
  for (int v : hub) foot.push_back(collar.add_vertex(pant.point(OpenMesh::VertexHandle(v))).idx());
  for (int v : hub) top.push_back(collar.add_vertex(pant.point(OpenMesh::VertexHandle(v)) * 1.2).idx());
  // Along the shared loop the collar's faces take the pant's face-less halfedges.
  const auto h0 = pant.find_halfedge(OpenMesh::VertexHandle(hub[0]), OpenMesh::VertexHandle(hub[1]));
  const bool along = h0.is_valid() && pant.is_boundary(h0);
  for (size_t i = 0; i < hub.size(); ++i) {
    const size_t j = (i + 1) % hub.size();
    OpenMesh::VertexHandle a(foot[i]), b(foot[j]), a2(top[i]), b2(top[j]);
    if (along) collar.add_face(a, b, b2), collar.add_face(a, b2, a2);  // the face-less halfedge a -> b
    else collar.add_face(b, a, a2), collar.add_face(b, a2, b2);
  }
  auto glued = hubArm(pant, hub, collar, foot);
  ASSERT_TRUE(glued.ok()) << glued.error;
  const TriMesh& g = glued.value.mesh;
  EXPECT_EQ(int(g.n_vertices()) - int(g.n_edges()) + int(g.n_faces()), -1);  // genus 0, 3 boundaries
  EXPECT_EQ(boundary_loops(g).size(), 3u);
  EXPECT_EQ(glued.value.pant_faces, pant.n_faces());
  for (auto v : pant.vertices()) EXPECT_EQ((g.point(v) - pant.point(v)).norm(), 0.0);
  ASSERT_EQ(glued.value.rim.size(), hub.size());
  for (size_t i = 0; i < hub.size(); ++i)
    EXPECT_LT((g.point(OpenMesh::VertexHandle(glued.value.rim[i])) - pant.point(OpenMesh::VertexHandle(hub[i])) * 1.2).norm(), 1e-12) << i;
  TriMesh off = collar;
  for (int v : foot) off.set_point(OpenMesh::VertexHandle(v), off.point(OpenMesh::VertexHandle(v)) + Vec3(0.01, 0, 0));
  auto refused = hubArm(pant, hub, off, foot);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error.find("does not lie on the hub loop"), std::string::npos) << refused.error;
}

double distanceToLoop(const TriMesh& m, const std::vector<int>& loop, const Vec3& x) {
  double best = 1e300;
  for (size_t i = 0; i < loop.size(); ++i) {
    const Vec3 a = m.point(OpenMesh::VertexHandle(loop[i])), d = m.point(OpenMesh::VertexHandle(loop[(i + 1) % loop.size()])) - a;
    const double t = d.sqrnorm() > 0 ? std::clamp((x - a).dot(d) / d.sqrnorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * d - x).norm());
  }
  return best;
}

// Step 3 [B]: each branch's 4 arcs run from its junction square's corners (X-: c0, n4, n5, c3;
// X+: c1, n6, n7, c2; a smooth hub's square: c2, c3, c0, c1) to the points of D on its loop,
// and no two of the arcs meet except at a node they share; D placed again at its own recorded
// directions is the same D.
TEST(PantUnitMaps, BranchArcsJoinTheirCornersToDOnTheirLoopsWithoutCrossings) {
  TriMesh m = test::makePants(8);
  auto loops = boundary_loops(m);
  FourCuboidOptions o;
  o.construction = CuboidConstruction::PaperMaps;
  for (bool sharp : {true, false}) {
    const std::string hub = sharp ? "sharp hub" : "smooth hub";
    auto r = fourCuboid(m, loops[0], loops[1], loops[2], sharp, o);
    ASSERT_TRUE(r.ok()) << hub << ": " << r.error;
    const FourCuboid& f = r.value;
    const int branches = sharp ? 2 : 3;  // a sharp hub's branch is not the pant's
    ASSERT_EQ(f.branch_nodes.size(), size_t(4 * branches));
    EXPECT_EQ(f.branch_directions[2].empty(), sharp);
    auto node = [&](int i) { return position(m, i < 8 ? f.nodes[size_t(i)] : f.branch_nodes[size_t(i - 8)]); };
    for (int b = 0; b < branches; ++b) {
      const std::vector<int>& own = loops[size_t(b < 2 ? 1 + b : 0)];
      const std::vector<int>& other = loops[size_t(b < 2 ? 2 - b : 1)];
      ASSERT_EQ(f.branch_directions[size_t(b)].size(), 4u) << hub;
      for (int i = 0; i < 4; ++i) {
        const int d = 8 + 4 * b + i;
        EXPECT_LT(distanceToLoop(m, own, node(d)), 1e-9) << hub << ": D node " << d << " off its loop";
        EXPECT_GT(distanceToLoop(m, other, node(d)), 0.1) << hub << ": D node " << d;
        size_t found = 0;
        for (auto& a : f.arcs) found += a.from == kBranchCorners[size_t(b)][size_t(i)] && a.to == d;
        EXPECT_EQ(found, 1u) << hub << ": the arc from node " << kBranchCorners[size_t(b)][size_t(i)] << " to D node " << d;
      }
    }
    for (size_t a = 0; a < f.arcs.size(); ++a)
      for (size_t b = a + 1; b < f.arcs.size(); ++b) {
        const FourCuboidArc &A = f.arcs[a], &B = f.arcs[b];
        for (const CurveCrossing& c : intersect_curves(m, A.curve, B.curve)) {
          bool shared = false;
          for (int na : {A.from, A.to})
            for (int nb : {B.from, B.to}) shared = shared || (na == nb && (position(m, c.point) - node(na)).norm() < 1e-9);
          EXPECT_TRUE(shared) << hub << ": arcs " << A.from << "-" << A.to << " and " << B.from << "-" << B.to << " cross";
        }
      }
    // replay: D at the recorded directions is D again
    FourCuboidOptions again = o;
    again.branch_directions = f.branch_directions;
    auto r2 = fourCuboid(m, loops[0], loops[1], loops[2], sharp, again);
    ASSERT_TRUE(r2.ok()) << hub << ": " << r2.error;
    ASSERT_EQ(r2.value.branch_nodes.size(), f.branch_nodes.size());
    for (size_t i = 0; i < f.branch_nodes.size(); ++i)
      EXPECT_LT((position(m, r2.value.branch_nodes[i]) - node(int(8 + i))).norm(), 1e-9) << hub;
    if (!sharp)  // the smooth pant is mirror-symmetric (B1 <-> B2): so are the two legs' arcs
      for (size_t i = 0; i < 4; ++i) {
        double len[2] = {0, 0};
        for (auto& a : f.arcs)
          for (int k = 0; k < 2; ++k)
            if (a.to == int(8 + 4 * k + i)) len[k] = length(m, a.curve);
        EXPECT_NEAR(len[0] / len[1], 1.0, 0.03) << "branch arc " << i;
      }
  }
}

TEST(PantUnitMaps, BranchArcsRefuseRecordedDirectionsOutOfOrderOrMissing) {
  TriMesh m = test::makePants(8);
  auto loops = boundary_loops(m);
  FourCuboidOptions o;
  o.construction = CuboidConstruction::PaperMaps;
  auto r = fourCuboid(m, loops[0], loops[1], loops[2], false, o);
  ASSERT_TRUE(r.ok()) << r.error;
  for (int b : {0, 2}) {  // a leg in U_3, the hub's branch in U_2
    FourCuboidOptions swapped = o;
    swapped.branch_directions = r.value.branch_directions;
    std::swap(swapped.branch_directions[size_t(b)][1], swapped.branch_directions[size_t(b)][2]);  // two D exchanged
    auto s = fourCuboid(m, loops[0], loops[1], loops[2], false, swapped);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error.find(std::string(b ? "the hub's branch" : "B1") + ": the points of D are not in the order of their corners along v in " +
                           (b ? "U_2" : "U_3")),
              std::string::npos)
        << s.error;
  }
  FourCuboidOptions three = o;
  three.branch_directions = r.value.branch_directions;
  three.branch_directions[1].pop_back();
  auto t = fourCuboid(m, loops[0], loops[1], loops[2], true, three);
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error.find("B2: the layout records 3 directions for D"), std::string::npos) << t.error;
}

TEST(PantUnitMaps, TemplatesSelectTheConstructionAndRefuseUnknownOnes) {
  auto doc = nlohmann::json::parse(builtinTemplatesJson());
  auto t = parseTemplates(doc, "built-in");
  ASSERT_TRUE(t.ok()) << t.error;
  EXPECT_EQ(t.value.pant.construction, CuboidConstruction::HarmonicLines);
  doc["templates"][0]["construction"] = "paper-maps";
  t = parseTemplates(doc, "mine.json");
  ASSERT_TRUE(t.ok()) << t.error;
  EXPECT_EQ(t.value.pant.construction, CuboidConstruction::PaperMaps);
  doc["templates"][0]["construction"] = "zeng";
  t = parseTemplates(doc, "mine.json");
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error.find("mine.json: templates[0].construction 'zeng' is unknown"), std::string::npos) << t.error;
}

}  // namespace
}  // namespace isoquad
