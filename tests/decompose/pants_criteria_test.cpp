// The curvature and symmetry criteria of the pants decomposition (pants_criteria.h): total
// turning of a space curve, mirror planes, and on a sphere with two large and two small holes
// (mirror-symmetric about x = 0, y = 0, z = 0) the choices they make differ from length's.
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "decompose/pants/pants_criteria.h"
#include "decompose/pants/pants_decomposition.h"
#include "mesh/topology.h"
#include "support/shapes.h"
#include "support/shapes_holes.h"
#include "surface/harmonic.h"

namespace isoquad {
namespace {

std::vector<Vec3> loopOf(int n, const std::function<Vec3(double)>& at) {
  std::vector<Vec3> p;
  for (int i = 0; i < n; ++i) p.push_back(at(2.0 * M_PI * i / n));
  return p;
}

TEST(PantsCriteria, TotalTurningIsTwoPiForAPlanarLoopAndMoreForASaddle) {
  auto circle = loopOf(64, [](double t) { return Vec3(std::cos(t), std::sin(t), 0); });
  EXPECT_NEAR(totalTurning(circle, 0.1), 2 * M_PI, 0.01);
  // An edge path's zig-zag (radius 1 and 1.05 in turn) is smoothed away at three edges.
  std::vector<Vec3> zigzag;
  for (int i = 0; i < 240; ++i) {
    const double t = 2.0 * M_PI * i / 240, r = i % 2 ? 1.05 : 1.0;
    zigzag.push_back(Vec3(r * std::cos(t), r * std::sin(t), 0));
  }
  EXPECT_GT(totalTurning(zigzag, 1e-3), 20 * M_PI);  // no smoothing: every vertex turns
  double edge = 0;
  for (size_t i = 0; i < zigzag.size(); ++i) edge += (zigzag[(i + 1) % zigzag.size()] - zigzag[i]).norm() / double(zigzag.size());
  EXPECT_NEAR(totalTurning(zigzag, 3 * edge), 2 * M_PI, 0.1 * 2 * M_PI);
  auto saddle = loopOf(128, [](double t) { return Vec3(std::cos(t), std::sin(t), 0.5 * std::cos(2 * t)); });
  EXPECT_GT(totalTurning(saddle, 0.05), 1.2 * 2 * M_PI);
}

TEST(PantsCriteria, MirrorPlanesOfThePlateAndNoneOfATaperedOne) {
  TriMesh plate = test::makeGenus2Plate(2);  // [0,5] x [0,3] x [0,1], holes side by side along x
  auto planes = mirrorPlanes(plate);
  ASSERT_EQ(planes.size(), 3u);
  for (const MirrorPlane& p : planes) {
    EXPECT_LT(p.error, 0.05);
    EXPECT_NEAR(p.point[0], 2.5, 1e-9);
    EXPECT_NEAR(p.point[1], 1.5, 1e-9);
    EXPECT_NEAR(p.point[2], 0.5, 1e-9);
  }
  // A plane maps a curve lying in it onto itself, a curve beside it onto another place.
  auto in_plane = loopOf(48, [](double t) { return Vec3(2.5, 1.5 + std::cos(t), 0.5 + 0.4 * std::sin(t)); });
  auto beside = loopOf(48, [](double t) { return Vec3(1.5, 1.5 + std::cos(t), 0.5 + 0.4 * std::sin(t)); });
  const MirrorPlane x_plane{Vec3(2.5, 1.5, 0.5), Vec3(1, 0, 0), 0};
  EXPECT_LT(mirrorAsymmetry(in_plane, x_plane, 0.1), 1e-9);
  EXPECT_NEAR(mirrorAsymmetry(beside, x_plane, 0.1), 2.0, 1e-6);
  TriMesh tapered = plate;
  for (auto v : tapered.vertices()) {
    Vec3 p = tapered.point(v);
    tapered.set_point(v, Vec3(p[0], p[1] * (1 + 0.2 * p[0]), p[2] + 0.1 * p[0] * p[1]));
  }
  EXPECT_TRUE(mirrorPlanes(tapered).empty());
}

// Holes: 0 at +x and 2 at -x large, 1 at +y and 3 at -y small.
TriMesh fourHoles(Vec3 scale = Vec3(1, 1, 1)) {
  std::vector<test::SphereHole> holes{{0, 3, 3, 6}, {1, 5, 5, 2}, {3, 3, 3, 6}, {4, 5, 5, 2}};
  return test::makeSphereWithHoles(12, holes, scale);
}

std::vector<Vec3> firstCycle(const TriMesh& m, const PantsDecomposition& d) {
  std::vector<Vec3> pts;
  for (const SurfacePoint& p : d.cycles[0].points) pts.push_back(position(m, p));
  return pts;
}

TEST(PantsCriteria, CurvatureAndSymmetryChooseOtherCyclesThanLength) {
  TriMesh m = fourHoles();
  auto planes = mirrorPlanes(m);
  ASSERT_EQ(planes.size(), 3u);
  auto len = decomposePants(m, PantsCriterion::Length);
  auto cur = decomposePants(m, PantsCriterion::Curvature);
  auto sym = decomposePants(m, PantsCriterion::Symmetry);
  for (auto* d : {&len, &cur, &sym}) {
    ASSERT_TRUE(d->ok()) << d->error;
    ASSERT_EQ(d->value.cut.patches.size(), 2u);
    for (const Patch& p : d->value.cut.patches) {
      Topology t = computeTopology(p.mesh);
      EXPECT_TRUE(t.components == 1 && t.genus == 0 && t.boundaries.size() == 3u);
    }
  }
  const double h = 0.3;  // about three edges of this sphere
  auto asym = [&](const std::vector<Vec3>& c) {
    double a = 0;
    for (const MirrorPlane& p : planes) a += mirrorAsymmetry(c, p, h);
    return a;
  };
  const auto lc = firstCycle(m, len.value), cc = firstCycle(m, cur.value), sc = firstCycle(m, sym.value);
  // Curvature: a flatter cycle than the shortest one, nearly planar (Fenchel: 2 pi).
  EXPECT_LT(totalTurning(cc, h), totalTurning(lc, h) - 0.5);
  EXPECT_LT(totalTurning(cc, h), 1.1 * 2 * M_PI);
  // Symmetry: the two small opposite holes together (x = 0 maps the cycle onto itself), where
  // length takes a large and a small neighbouring hole.
  const auto& s = sym.value.record.steps[0];
  EXPECT_EQ(std::make_pair(s.a, s.b), std::make_pair(1, 3));
  const auto& l = len.value.record.steps[0];
  EXPECT_NE(std::make_pair(l.a, l.b), std::make_pair(1, 3));
  EXPECT_LT(asym(sc), 0.5 * asym(lc));
  EXPECT_EQ(criterionName(PantsCriterion::Symmetry), "symmetry");
  PantsCriterion back;
  ASSERT_TRUE(parseCriterion("curvature", back));
  EXPECT_EQ(back, PantsCriterion::Curvature);
}

TEST(PantsCriteria, SymmetryReplaysOnASymmetricInstanceAndStopsOnAnAsymmetricOne) {
  auto ref = decomposePants(fourHoles(), PantsCriterion::Symmetry);
  ASSERT_TRUE(ref.ok()) << ref.error;
  auto json = pantsRecordToJson(ref.value.record);
  EXPECT_EQ(json.at("criterion"), "symmetry");
  auto record = pantsRecordFromJson(json, "layout.json");
  ASSERT_TRUE(record.ok()) << record.error;
  auto wide = replayPants(fourHoles(Vec3(1.2, 1, 0.9)), record.value, "wide.stl");
  ASSERT_TRUE(wide.ok()) << wide.error;
  EXPECT_EQ(wide.value.record.steps[0].a, ref.value.record.steps[0].a);
  EXPECT_EQ(wide.value.record.steps[0].b, ref.value.record.steps[0].b);
  TriMesh skew = fourHoles();
  for (auto v : skew.vertices()) {
    Vec3 p = skew.point(v);
    skew.set_point(v, Vec3(p[0] + 0.15 * p[1] * p[1], p[1] + 0.1 * p[0] * p[2], p[2] * (1 + 0.2 * p[0])));
  }
  auto bad = replayPants(skew, record.value, "skew.stl");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error.find("skew.stl"), std::string::npos) << bad.error;
  EXPECT_NE(bad.error.find("no mirror plane"), std::string::npos) << bad.error;
}

}  // namespace
}  // namespace isoquad
