#include <gtest/gtest.h>

#include "fixtures.h"
#include "support/shapes.h"
#include "surface/harmonic.h"
#include "surface/hole_fill.h"

using namespace isoquad;

TEST(HoleFill, FillingOneRimMakesACylinderADiskAndRemovingItRestoresTheMesh) {
  TriMesh m = test::makeCylinder(24, 8);
  TriMesh before = m;
  OpenMesh::HalfedgeHandle rim;
  for (auto h : m.halfedges())
    if (m.is_boundary(h) && std::abs(m.point(m.from_vertex_handle(h))[2]) < 1e-9) rim = h;
  auto fill = fill_hole(m, rim);
  ASSERT_TRUE(fill) << fill.error;
  EXPECT_EQ(fill.value.faces.size(), 24u);
  EXPECT_EQ(test::euler_characteristic(m), 1);
  EXPECT_EQ(boundary_loops(m).size(), 1u);
  EXPECT_LT((m.point(fill.value.centre) - Vec3(0, 0, 0)).norm(), 1e-9);
  // The cap is flat and consistently oriented (add_face rejects a flipped fan face anyway).
  m.request_face_normals();
  m.update_face_normals();
  double sign = m.normal(fill.value.faces.front())[2];
  for (auto f : fill.value.faces) EXPECT_NEAR(m.normal(f)[2] * sign, 1.0, 1e-9);
  ASSERT_TRUE(remove_fill(m, fill.value));
  EXPECT_EQ(m.n_vertices(), before.n_vertices());
  EXPECT_EQ(m.n_faces(), before.n_faces());
  EXPECT_EQ(m.n_edges(), before.n_edges());
  for (auto v : m.vertices()) EXPECT_EQ((m.point(v) - before.point(v)).norm(), 0.0);
  EXPECT_EQ(boundary_loops(m).size(), 2u);
}

TEST(HoleFill, AnInteriorHalfedgeIsAnError) {
  TriMesh m = test::makeCylinder(12, 4);
  OpenMesh::HalfedgeHandle inner;
  for (auto h : m.halfedges())
    if (!m.is_boundary(m.edge_handle(h))) inner = h;
  EXPECT_FALSE(fill_hole(m, inner));
}
