#include <gtest/gtest.h>

#include "family/family_check.h"
#include "support/shapes.h"

using namespace isoquad;

namespace {

TriMesh scaled(TriMesh m, double sx, double sz) {
  for (auto v : m.vertices()) m.point(v) = Vec3(m.point(v)[0] * sx, m.point(v)[1], m.point(v)[2] * sz);
  return m;
}

std::string dir() { return testing::TempDir(); }

InspectOptions fast() {
  InspectOptions o;
  o.curvature = false;
  return o;
}

}  // namespace

TEST(FamilyCheck, BoxesOfDifferentSizesAgree) {
  ASSERT_TRUE(test::writeMesh(scaled(test::makeCube(3), 1, 1), dir() + "fc_a.stl"));
  ASSERT_TRUE(test::writeMesh(scaled(test::makeCube(3), 2, 0.5), dir() + "fc_b.obj"));
  ASSERT_TRUE(test::writeMesh(scaled(test::makeCube(5), 1.5, 3), dir() + "fc_c.ply"));
  ASSERT_TRUE(test::writeBytes(dir() + "fc.csv", "mesh,w,h\nfc_a.stl,1,1\nfc_b.obj,2,0.5\nfc_c.ply,1.5,3\n"));
  Progress quiet;
  FamilyReport r = checkFamily(dir() + "fc.csv", fast(), quiet);
  ASSERT_EQ(r.instances.size(), 3u);
  EXPECT_EQ(r.reference, 0);
  EXPECT_TRUE(r.consistent());
  for (const auto& i : r.instances) EXPECT_TRUE(i.ok()) << i.instance.mesh;
  EXPECT_EQ(toJson(r)["consistent"], true);
}

TEST(FamilyCheck, DifferingAndUnreadableInstancesAreNamed) {
  ASSERT_TRUE(test::writeMesh(test::makeCube(2), dir() + "fd_a.stl"));
  ASSERT_TRUE(test::writeMesh(test::makeTorus(16, 8), dir() + "fd_torus.stl"));
  ASSERT_TRUE(test::writeMesh(test::makeGenus2Plate(1), dir() + "fd_plate.stl"));
  ASSERT_TRUE(test::writeBytes(dir() + "fd.csv", "mesh,t\nfd_a.stl,0\nfd_torus.stl,1\nfd_missing.stl,2\nfd_plate.stl,3\n"));
  Progress quiet;
  FamilyReport r = checkFamily(dir() + "fd.csv", fast(), quiet);
  ASSERT_EQ(r.instances.size(), 4u);
  EXPECT_FALSE(r.consistent());
  EXPECT_TRUE(r.instances[0].ok());
  const auto& torus = r.instances[1].differences;
  EXPECT_NE(std::find(torus.begin(), torus.end(), "genus 1, reference has 0"), torus.end());
  EXPECT_NE(std::find(torus.begin(), torus.end(), "feature corners 0, reference has 8"), torus.end());
  EXPECT_NE(r.instances[2].error.find("fd_missing.stl: cannot open"), std::string::npos);
  const auto& plate = r.instances[3].differences;
  EXPECT_NE(std::find(plate.begin(), plate.end(), "genus 2, reference has 0"), plate.end());
  EXPECT_NE(std::find(plate.begin(), plate.end(), "feature corners 24, reference has 8"), plate.end());
}

TEST(FamilyCheck, FeatureDegreesAreCompared) {
  FamilySignature a, b;
  a.corner_degrees = {{3, 8}};
  b.corner_degrees = {{3, 6}, {4, 2}};
  b.corners = a.corners = 8;
  auto d = signatureDifferences(a, b);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0], "corner degrees {6x degree 3, 2x degree 4}, reference has {8x degree 3}");
}
