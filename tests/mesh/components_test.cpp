// A mesh of two bodies (an assembly in one file): refused naming both, or one kept by rank.
#include <gtest/gtest.h>

#include <cstdio>

#include "mesh/components.h"
#include "mesh/load_mesh.h"
#include "mesh/mesh_error.h"
#include "mesh/topology.h"
#include "support/shapes.h"

using namespace isoquad;

namespace {

// A cube of side 2 at the origin and a unit torus beside it, in one mesh.
TriMesh assembly() {
  TriMesh m = test::makeCube(3);
  for (auto v : m.vertices()) m.point(v) *= 2.0;
  TriMesh torus = test::makeTorus(16, 8);
  std::vector<TriMesh::VertexHandle> at;
  for (auto v : torus.vertices()) at.push_back(m.add_vertex(torus.point(v) + Vec3(5, 0, 0)));
  for (auto f : torus.faces()) {
    std::vector<TriMesh::VertexHandle> vs;
    for (auto v : torus.fv_range(f)) vs.push_back(at[size_t(v.idx())]);
    m.add_face(vs);
  }
  return m;
}

std::string tmp(const std::string& name) { return testing::TempDir() + "components_test_" + name; }

}  // namespace

TEST(Components, RankedByAreaAndNamed) {
  TriMesh m = assembly();
  std::vector<int> comp;
  const auto ranked = rankedComponents(m, comp);
  ASSERT_EQ(ranked.size(), 2u);
  EXPECT_NEAR(ranked[0].area, 24.0, 1e-9);  // the cube first: 6 faces of area 4
  EXPECT_EQ(ranked[0].faces, 6u * 3 * 3 * 2);
  EXPECT_EQ(ranked[1].faces, 16u * 8 * 2);
  const std::string text = describeComponents(ranked);
  EXPECT_NE(text.find("1: 108 triangles, area 24, box (0, 0, 0)-(2, 2, 2)"), std::string::npos) << text;
  EXPECT_NE(text.find("2: 256 triangles"), std::string::npos) << text;
  TriMesh torus = extractComponent(m, comp, ranked[1].id);
  EXPECT_EQ(torus.n_faces(), 256u);
  EXPECT_EQ(computeTopology(torus).genus, 1);
}

TEST(Components, RefusedOrChosenOnLoad) {
  const std::string path = tmp("two.off");
  ASSERT_TRUE(test::writeMesh(assembly(), path, false));
  LoadedMesh all = loadMesh(path, {});
  const CheckIssue* c = all.checks.find("components");
  ASSERT_NE(c, nullptr);
  EXPECT_TRUE(c->error);
  EXPECT_NE(c->what.find("2 connected components"), std::string::npos) << c->what;
  EXPECT_NE(c->what.find("--component largest|N"), std::string::npos) << c->what;
  EXPECT_NE(c->what.find("2: 256 triangles"), std::string::npos) << c->what;

  for (const auto& [which, faces, genus] : {std::tuple{"largest", 108u, 0L}, std::tuple{"2", 256u, 1L}}) {
    LoadOptions o;
    std::string error;
    ASSERT_TRUE(parseComponentChoice(which, o.component, error)) << error;
    LoadedMesh one = loadMesh(path, o);
    ASSERT_TRUE(one.mesh.has_value());
    EXPECT_TRUE(one.checks.ok()) << which;
    EXPECT_EQ(one.mesh->n_faces(), faces) << which;
    EXPECT_EQ(computeTopology(*one.mesh).genus, genus) << which;
    ASSERT_NE(one.checks.find("component_chosen"), nullptr);
    EXPECT_FALSE(one.checks.find("component_chosen")->error);
  }
  LoadOptions third;
  third.component.rank = 3;
  EXPECT_THROW(loadMesh(path, third), MeshError);
  std::remove(path.c_str());
}

TEST(Components, ChoiceParsing) {
  ComponentChoice c;
  std::string error;
  EXPECT_TRUE(parseComponentChoice("largest", c, error));
  EXPECT_EQ(componentChoiceText(c), "largest");
  EXPECT_TRUE(parseComponentChoice("3", c, error));
  EXPECT_EQ(c.rank, 3);
  for (const char* bad : {"", "0", "-1", "2x", "smallest"}) EXPECT_FALSE(parseComponentChoice(bad, c, error)) << bad;
}
