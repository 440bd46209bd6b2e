// The fixtures themselves: Euler characteristic and boundary loops straight from OpenMesh
// (independent of builder/mesh/topology, which tests/mesh checks against these).
#include <gtest/gtest.h>

#include <cstdio>
#include <set>

#include "support/shapes.h"

using namespace isoquad;

namespace {

int euler(const TriMesh& m) {
  return int(m.n_vertices()) - int(m.n_edges()) + int(m.n_faces());
}

int boundaryLoops(const TriMesh& m) {
  std::set<int> seen;
  int loops = 0;
  for (auto h : m.halfedges()) {
    if (!m.is_boundary(h) || seen.count(h.idx())) continue;
    ++loops;
    for (auto g = h; !seen.count(g.idx()); g = m.next_halfedge_handle(g)) seen.insert(g.idx());
  }
  return loops;
}

}  // namespace

TEST(Shapes, CubeIsClosedSphere) {
  auto m = test::makeCube(3);
  EXPECT_EQ(m.n_faces(), 6u * 9 * 2);
  EXPECT_EQ(euler(m), 2);
  EXPECT_EQ(boundaryLoops(m), 0);
}

TEST(Shapes, TorusHasEulerZero) {
  auto m = test::makeTorus(16, 8);
  EXPECT_EQ(euler(m), 0);
  EXPECT_EQ(boundaryLoops(m), 0);
}

TEST(Shapes, PantsHasThreeBoundaries) {
  auto m = test::makePants(8);
  EXPECT_EQ(euler(m), -1);
  EXPECT_EQ(boundaryLoops(m), 3);
  for (auto vh : m.vertices()) EXPECT_NEAR(m.point(vh).norm(), 1.0, 1e-12);
}

TEST(Shapes, Genus2PlateHasEulerMinusTwo) {
  auto m = test::makeGenus2Plate(2);
  EXPECT_EQ(euler(m), -2);
  EXPECT_EQ(boundaryLoops(m), 0);
}

TEST(Shapes, CylinderAndDisk) {
  auto c = test::makeCylinder(12, 4);
  EXPECT_EQ(euler(c), 0);
  EXPECT_EQ(boundaryLoops(c), 2);
  auto d = test::makeDisk(12, 4);
  EXPECT_EQ(euler(d), 1);
  EXPECT_EQ(boundaryLoops(d), 1);
}

TEST(Shapes, SizesStaySmall) {
  EXPECT_LT(test::makePants(16).n_faces(), 4000u);
  EXPECT_LT(test::makeGenus2Plate(4).n_faces(), 4000u);
}

TEST(Shapes, WritersProduceReadableFiles) {
  auto m = test::makeCube(2);
  for (const char* name : {"shapes_cube.obj", "shapes_cube.off", "shapes_cube.ply"}) {
    std::string path = testing::TempDir() + name;
    ASSERT_TRUE(test::writeMesh(m, path, false)) << path;
    TriMesh back;
    ASSERT_TRUE(OpenMesh::IO::read_mesh(back, path)) << path;
    EXPECT_EQ(back.n_faces(), m.n_faces()) << path;
    std::remove(path.c_str());
  }
  std::string stl = testing::TempDir() + "shapes_cube.stl";
  ASSERT_TRUE(test::writeMesh(m, stl));
  FILE* f = std::fopen(stl.c_str(), "rb");
  ASSERT_NE(f, nullptr);
  std::fseek(f, 0, SEEK_END);
  EXPECT_EQ(std::ftell(f), 84 + 50 * long(m.n_faces()));
  std::fclose(f);
  std::remove(stl.c_str());
}
