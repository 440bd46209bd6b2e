// Every reader on the same fixture gives the same surface; STL merging is reported.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "mesh/load_mesh.h"
#include "mesh/mesh_error.h"
#include "mesh/read_mesh.h"
#include "mesh/topology.h"
#include "support/shapes.h"

using namespace isoquad;

namespace {
std::string tmp(const std::string& name) { return testing::TempDir() + "read_test_" + name; }
}  // namespace

TEST(ReadMesh, EveryFormatGivesTheSameTorus) {
  TriMesh torus = test::makeTorus(16, 8);
  for (std::string name : {"t.stl", "t.obj", "t.off", "t.ply", "t.glb", "t.gltf"}) {
    for (bool binary : {true, false}) {
      if (binary && name == "t.off") continue;  // binary OFF is refused, see below
      std::string path = tmp((binary ? "b" : "a") + name);
      ASSERT_TRUE(test::writeMesh(torus, path, binary)) << path;
      LoadedMesh m = loadMesh(path, {});
      ASSERT_TRUE(m.mesh.has_value()) << path;
      EXPECT_TRUE(m.checks.ok()) << path << ": " << (m.checks.issues.empty() ? "" : m.checks.issues[0].what);
      Topology t = computeTopology(*m.mesh);
      EXPECT_EQ(t.vertices, torus.n_vertices()) << path;
      EXPECT_EQ(t.faces, torus.n_faces()) << path;
      EXPECT_EQ(t.genus, 1) << path;
      std::remove(path.c_str());
    }
  }
}

TEST(ReadMesh, StlMergesExactDuplicatesAndReportsThem) {
  TriMesh cube = test::makeCube(2);
  std::string path = tmp("cube.stl");
  ASSERT_TRUE(test::writeMesh(cube, path));
  ReadReport report;
  PolygonSoup soup = readMesh(path, {}, report);
  EXPECT_EQ(report.format, "stl-binary");
  EXPECT_EQ(report.file_vertices, 3 * cube.n_faces());
  EXPECT_EQ(soup.points.size(), cube.n_vertices());
  EXPECT_EQ(report.merged_vertices, 3 * cube.n_faces() - cube.n_vertices());
  std::remove(path.c_str());
}

TEST(ReadMesh, ToleranceMergesNearlyEqualVertices) {
  // An ASCII STL where one corner is written 1e-7 off: exact merging leaves a crack.
  TriMesh cube = test::makeCube(1);
  std::string path = tmp("crack.stl");
  ASSERT_TRUE(test::writeMesh(cube, path, false));
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), {}), from = "vertex 1 1 1";
  auto at = text.find(from);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, from.size(), "vertex 1.0000001 1 1");
  ASSERT_TRUE(test::writeBytes(path, text));
  ReadReport exact, loose;
  PolygonSoup a = readMesh(path, {}, exact);
  ReadOptions tol;
  tol.merge_tolerance = 1e-5;
  PolygonSoup b = readMesh(path, tol, loose);
  EXPECT_EQ(a.points.size(), 9u);
  EXPECT_EQ(b.points.size(), 8u);
  EXPECT_EQ(loose.merged_vertices, exact.merged_vertices + 1);
  std::remove(path.c_str());
}

TEST(ReadMesh, QuadsAreTriangulatedOrRefused) {
  std::string path = tmp("quad.obj");
  ASSERT_TRUE(test::writeBytes(path, "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n"));
  LoadedMesh m = loadMesh(path, {});
  EXPECT_EQ(m.triangulated_polygons, 1u);
  ASSERT_TRUE(m.mesh.has_value());
  EXPECT_EQ(m.mesh->n_faces(), 2u);
  ASSERT_NE(m.checks.find("non_triangle"), nullptr);
  EXPECT_FALSE(m.checks.find("non_triangle")->error);
  LoadOptions strict;
  strict.strict = true;
  LoadedMesh s = loadMesh(path, strict);
  EXPECT_FALSE(s.mesh.has_value());
  ASSERT_NE(s.checks.find("non_triangle"), nullptr);
  EXPECT_TRUE(s.checks.find("non_triangle")->error);
  std::remove(path.c_str());
}

TEST(ReadMesh, UnreadableFilesThrowNamingTheFile) {
  std::string trunc = tmp("trunc.stl");
  TriMesh cube = test::makeCube(2);
  ASSERT_TRUE(test::writeMesh(cube, trunc));
  std::ifstream in(trunc, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  ASSERT_TRUE(test::writeBytes(trunc, bytes.substr(0, bytes.size() - 70)));
  ReadReport r;
  try {
    readMesh(trunc, {}, r);
    FAIL() << "truncated STL accepted";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find(trunc), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("truncated binary STL"), std::string::npos) << e.what();
  }
  EXPECT_THROW(readMesh(tmp("missing.obj"), {}, r), MeshError);
  std::string unknown = tmp("x.xyz");
  ASSERT_TRUE(test::writeBytes(unknown, "1 2 3\n"));
  EXPECT_THROW(readMesh(unknown, {}, r), MeshError);
  std::remove(trunc.c_str());
  std::remove(unknown.c_str());
}

TEST(ReadMesh, BinaryOffIsRefusedClearly) {
  std::string path = tmp("b.off");
  ASSERT_TRUE(test::writeMesh(test::makeCube(1), path, true));
  ReadReport r;
  try {
    readMesh(path, {}, r);
    FAIL() << "binary OFF accepted";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("binary OFF is not supported"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

TEST(ReadMesh, ZeroAreaFacesSkipTheSelfIntersectionCheck) {
  std::string path = tmp("zero.obj");
  // A unit square fanned from a point on its bottom edge, plus the flat sliver along that edge.
  ASSERT_TRUE(test::writeBytes(path, "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0 0\n"
                                     "f 1 5 4\nf 5 2 3\nf 5 3 4\nf 5 1 2\n"));
  LoadedMesh m = loadMesh(path, {});
  ASSERT_TRUE(m.mesh.has_value());
  ASSERT_NE(m.checks.find("zero_area"), nullptr);
  EXPECT_TRUE(m.checks.find("zero_area")->error);
  ASSERT_NE(m.checks.find("self_intersections_skipped"), nullptr);
  EXPECT_FALSE(m.checks.find("self_intersections_skipped")->error);
  EXPECT_EQ(m.checks.find("self_intersections"), nullptr);
  std::remove(path.c_str());
}
