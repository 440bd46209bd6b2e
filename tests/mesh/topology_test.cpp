#include <gtest/gtest.h>

#include "mesh/soup_topology.h"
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

// The soup-level counts the family's first pass uses agree with the half-edge topology.
TEST(SoupTopology, MatchesTheMeshTopology) {
  for (const TriMesh& m : {test::makeCube(4), test::makeTorus(24, 12), test::makePants(8), test::makeDisk(24, 6),
                           test::makeCylinder(24, 8)}) {
    const Topology t = computeTopology(m);
    const SoupTopology s = soupTopology(test::soupOf(m));
    EXPECT_EQ(s.vertices, t.vertices);
    EXPECT_EQ(s.edges, t.edges);
    EXPECT_EQ(s.faces, t.faces);
    EXPECT_EQ(s.euler, t.euler);
    EXPECT_EQ(s.components, t.components);
    EXPECT_EQ(s.boundary_loops, t.boundaries.size());
    EXPECT_EQ(s.nonmanifold_edges, 0u);
  }
}

TEST(SoupTopology, CountsDefectsInsteadOfFailing) {
  PolygonSoup s = test::soupOf(test::makeDisk(8, 2));
  const size_t n = s.points.size();
  s.faces.push_back({0, 1, int(n) + 5});          // an index outside the points
  s.faces.push_back(s.faces[0]);                  // a third face on the first face's edges
  s.faces.push_back(s.faces[0]);
  s.points.push_back(Vec3(5, 5, 5));              // unused
  const SoupTopology t = soupTopology(s);
  EXPECT_EQ(t.invalid_faces, 1u);
  EXPECT_GE(t.nonmanifold_edges, 3u);
  EXPECT_EQ(t.vertices, n);
}
