// Tree–cotree homology generators on generated shapes of known genus.
#include <gtest/gtest.h>

#include <set>

#include "decompose/handles/homology.h"
#include "mesh/topology.h"
#include "support/shapes.h"

namespace isoquad {
namespace {

// Every consecutive pair (and the closing pair) of a loop must be a mesh edge, no vertex twice.
void expectSimpleEdgeCycle(const TriMesh& m, const std::vector<int>& loop) {
  ASSERT_GE(loop.size(), 3u);
  EXPECT_EQ(std::set<int>(loop.begin(), loop.end()).size(), loop.size()) << "a vertex repeats";
  for (size_t i = 0; i < loop.size(); ++i)
    EXPECT_TRUE(m.find_halfedge(OpenMesh::VertexHandle(loop[i]),
                                OpenMesh::VertexHandle(loop[(i + 1) % loop.size()])).is_valid());
}

TEST(Homology, TorusHasTwoNonSeparatingGenerators) {
  TriMesh m = test::makeTorus(24, 12);
  auto basis = homologyBasis(m, 0);
  ASSERT_TRUE(basis.ok()) << basis.error;
  EXPECT_EQ(basis.value.genus, 1);
  ASSERT_EQ(basis.value.loops.size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    const auto& loop = basis.value.loops[k];
    expectSimpleEdgeCycle(m, loop);
    EXPECT_TRUE(separates(m, loop).ok() && !separates(m, loop).value) << "generator " << k;
    // Generator k pairs with dual cycle k only: its class is exactly bit k.
    auto cls = cycleClass(m, basis.value.edge_class, loop);
    ASSERT_TRUE(cls.ok()) << cls.error;
    EXPECT_EQ(cls.value, uint64_t(1) << k);
    EXPECT_TRUE(basis.value.curves[k].closed);
    EXPECT_EQ(basis.value.curves[k].points.size(), loop.size());
  }
}

TEST(Homology, SeparatingCycleHasClassZero) {
  // A small loop around one vertex separates and must be class 0; a broken cycle is an error.
  TriMesh m = test::makeTorus(24, 12);
  auto basis = homologyBasis(m, 5);
  ASSERT_TRUE(basis.ok()) << basis.error;
  std::vector<int> ring;
  auto v = OpenMesh::VertexHandle(40);
  for (auto w : m.vv_range(v)) ring.push_back(w.idx());  // the one-ring, in rotation order
  EXPECT_TRUE(separates(m, ring).ok() && separates(m, ring).value);
  EXPECT_FALSE(separates(m, {0, 100, 200}).ok());
  auto cls = cycleClass(m, basis.value.edge_class, ring);
  ASSERT_TRUE(cls.ok()) << cls.error;
  EXPECT_EQ(cls.value, 0u);
  auto bad = cycleClass(m, basis.value.edge_class, {0, 100, 200});
  EXPECT_FALSE(bad.ok());
}

TEST(Homology, Genus2PlateHasFourIndependentGenerators) {
  TriMesh m = test::makeGenus2Plate(2);
  auto basis = homologyBasis(m, 0);
  ASSERT_TRUE(basis.ok()) << basis.error;
  EXPECT_EQ(basis.value.genus, 2);
  ASSERT_EQ(basis.value.loops.size(), 4u);
  for (const auto& loop : basis.value.loops) {
    expectSimpleEdgeCycle(m, loop);
    EXPECT_TRUE(separates(m, loop).ok() && !separates(m, loop).value);
  }
}

TEST(Homology, BoundariesAreFilledNotCounted) {
  // A cylinder: genus 0 with two boundaries has no generators (its one boundary class is a
  // boundary loop, not returned).
  TriMesh cyl = test::makeCylinder(16, 4);
  auto basis = homologyBasis(cyl, 3);
  ASSERT_TRUE(basis.ok()) << basis.error;
  EXPECT_EQ(basis.value.genus, 0);
  EXPECT_TRUE(basis.value.loops.empty());
}

TEST(Homology, BadInputIsAnError) {
  TriMesh m = test::makeTorus(12, 6);
  EXPECT_NE(homologyBasis(m, -1).error.find("not a vertex"), std::string::npos);
  EXPECT_NE(homologyBasis(TriMesh(), 0).error.find("no faces"), std::string::npos);
  // Two tori side by side: two components.
  TriMesh two = test::makeTorus(12, 6);
  std::vector<OpenMesh::VertexHandle> vs;
  for (auto v : m.vertices()) vs.push_back(two.add_vertex(m.point(v) + Vec3(5, 0, 0)));
  for (auto f : m.faces()) {
    std::vector<OpenMesh::VertexHandle> c;
    for (auto v : m.fv_range(f)) c.push_back(vs[v.idx()]);
    two.add_face(c);
  }
  EXPECT_NE(homologyBasis(two, 0).error.find("2 components"), std::string::npos);
}

}  // namespace
}  // namespace isoquad
