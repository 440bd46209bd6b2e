#include <gtest/gtest.h>

#include <cmath>

#include "mesh/curvature.h"
#include "support/shapes.h"

using namespace isoquad;

namespace {
struct Props {
  OpenMesh::VPropHandleT<double> k1, k2;
  OpenMesh::VPropHandleT<Vec3> d1, d2;
  explicit Props(const TriMesh& m) {
    EXPECT_TRUE(m.get_property_handle(k1, kPropK1));
    EXPECT_TRUE(m.get_property_handle(k2, kPropK2));
    EXPECT_TRUE(m.get_property_handle(d1, kPropD1));
    EXPECT_TRUE(m.get_property_handle(d2, kPropD2));
  }
};
}  // namespace

TEST(Curvature, UnitSphereHasCurvatureOne) {
  TriMesh m = test::makePants(12);  // points on the unit sphere, outward faces
  CurvatureSummary s = computePrincipalCurvatures(m);
  EXPECT_EQ(s.failed, 0u);
  Props p(m);
  size_t checked = 0;
  for (auto v : m.vertices()) {
    if (m.is_boundary(v)) continue;
    EXPECT_NEAR(m.property(p.k1, v), 1.0, 0.05);
    EXPECT_NEAR(m.property(p.k2, v), 1.0, 0.05);
    ++checked;
  }
  EXPECT_GT(checked, 500u);
}

TEST(Curvature, CylinderDirectionsFollowTheAxis) {
  TriMesh m = test::makeCylinder(48, 16);
  computePrincipalCurvatures(m);
  Props p(m);
  for (auto v : m.vertices()) {
    const double z = m.point(v)[2];
    if (z < 0.4 || z > 1.6) continue;  // away from the rims, where the fit is one-sided
    EXPECT_NEAR(m.property(p.k1, v), 1.0, 0.03);
    EXPECT_NEAR(m.property(p.k2, v), 0.0, 0.03);
    EXPECT_NEAR(std::abs(m.property(p.d2, v)[2]), 1.0, 1e-3) << "min direction along the axis";
    EXPECT_NEAR(m.property(p.d1, v)[2], 0.0, 1e-3);
  }
}

TEST(Curvature, NoisyPlaneStaysNearlyFlat) {
  // Jet fitting over two rings must average out noise a one-ring estimate would amplify.
  TriMesh m = test::makeDisk(32, 10);
  unsigned seed = 12345;
  for (auto v : m.vertices()) {
    seed = seed * 1103515245u + 12345u;
    double noise = ((seed >> 8) % 1000 / 1000.0 - 0.5) * 2e-3;
    m.point(v)[2] += noise;
  }
  computePrincipalCurvatures(m);
  Props p(m);
  double worst = 0;
  for (auto v : m.vertices())
    if (!m.is_boundary(v)) worst = std::max(worst, std::abs(m.property(p.k1, v)));
  EXPECT_LT(worst, 2.0);
}
