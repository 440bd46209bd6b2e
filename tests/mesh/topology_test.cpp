#include <gtest/gtest.h>

#include "mesh/topology.h"
#include "support/shapes.h"

using namespace isoquad;

TEST(Topology, CubeIsASphere) {
  Topology t = computeTopology(test::makeCube(4));
  EXPECT_EQ(t.euler, 2);
  EXPECT_EQ(t.genus, 0);
  EXPECT_EQ(t.components, 1);
  EXPECT_TRUE(t.boundaries.empty());
  EXPECT_EQ(t.faces, 6u * 16 * 2);
}

TEST(Topology, TorusHasGenusOne) {
  Topology t = computeTopology(test::makeTorus(24, 12));
  EXPECT_EQ(t.euler, 0);
  EXPECT_EQ(t.genus, 1);
  EXPECT_TRUE(t.boundaries.empty());
}

TEST(Topology, PantsHasGenusZeroAndThreeBoundaries) {
  Topology t = computeTopology(test::makePants(8));
  EXPECT_EQ(t.genus, 0);
  ASSERT_EQ(t.boundaries.size(), 3u);
  EXPECT_EQ(t.euler, -1);
  // Three equal square holes of (n/2) cells a side: 4 * 4 edges each.
  for (const auto& b : t.boundaries) EXPECT_EQ(b.edges, 16u);
  EXPECT_NEAR(t.boundaries[0].length, t.boundaries[2].length, 1e-9);
}

TEST(Topology, Genus2PlateHasGenusTwo) {
  Topology t = computeTopology(test::makeGenus2Plate(2));
  EXPECT_EQ(t.euler, -2);
  EXPECT_EQ(t.genus, 2);
}

TEST(Topology, CylinderAndDisk) {
  Topology c = computeTopology(test::makeCylinder(24, 6));
  EXPECT_EQ(c.genus, 0);
  ASSERT_EQ(c.boundaries.size(), 2u);
  EXPECT_NEAR(c.boundaries[0].length, 24 * 2 * std::sin(M_PI / 24), 1e-9);
  Topology d = computeTopology(test::makeDisk(16, 4));
  EXPECT_EQ(d.euler, 1);
  EXPECT_EQ(d.genus, 0);
  EXPECT_EQ(d.boundaries.size(), 1u);
}

TEST(Topology, TwoComponentsAreCounted) {
  TriMesh m = test::makeCube(2);
  TriMesh other = test::makeTorus(12, 6);
  std::vector<TriMesh::VertexHandle> map;
  for (auto v : other.vertices()) map.push_back(m.add_vertex(other.point(v) + Vec3(5, 0, 0)));
  for (auto f : other.faces()) {
    std::vector<TriMesh::VertexHandle> vs;
    for (auto v : other.fv_range(f)) vs.push_back(map[v.idx()]);
    m.add_face(vs);
  }
  Topology t = computeTopology(m);
  EXPECT_EQ(t.components, 2);
  EXPECT_EQ(t.euler, 2);
  EXPECT_EQ(t.genus, 1);  // 0 + 1 summed over the components
}
