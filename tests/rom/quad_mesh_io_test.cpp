#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "quads/quad_mesh_io.h"
#include "rom_test_families.h"

using namespace isoquad;

namespace {
std::string out(const std::string& name) { return std::string(ISOQUAD_TEST_OUT) + "/rom_io_" + name; }

void expectSame(const QuadMesh& a, const QuadMesh& b) {
  ASSERT_EQ(a.positions.size(), b.positions.size());
  for (size_t i = 0; i < a.positions.size(); ++i) EXPECT_EQ(a.positions[i], b.positions[i]) << "vertex " << i;
  EXPECT_EQ(a.quads, b.quads);
  EXPECT_EQ(a.triangles, b.triangles);
}

void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string errorOf(const std::string& path) {
  try {
    readQuadMesh(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(QuadMeshIo, ObjAndPlyRoundTripExactly) {
  QuadMesh m = rom::fam::cylinder(1.2345678901234, 2.5);
  m.triangles.push_back({0, 1, 13});
  for (const char* ext : {"obj", "ply"}) {
    const std::string p = out(std::string("cyl.") + ext);
    writeQuadMesh(p, m);
    expectSame(m, readQuadMesh(p));
  }
}

// `isoquad rom` on a quads folder must see what `isoquad build` had in memory, patches too.
TEST(QuadMeshIo, ObjKeepsTheLayoutPatchOfEveryQuad) {
  QuadMesh m = rom::fam::cylinder(1.5, 2.0);
  for (size_t q = 0; q < m.quads.size(); ++q) m.quad_patch.push_back(uint32_t(q / 7 % 3));
  m.triangles.push_back({0, 1, 13});
  writeQuadMesh(out("patches.obj"), m);
  const QuadMesh r = readQuadMesh(out("patches.obj"));
  expectSame(m, r);
  EXPECT_EQ(r.quad_patch, m.quad_patch);
  writeText(out("some_patches.obj"), "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\n"
                                     "f 1 2 3 4\ng patch_4\nf 2 5 6 3\n");
  EXPECT_TRUE(readQuadMesh(out("some_patches.obj")).quad_patch.empty());  // not every quad has one
}

TEST(QuadMeshIo, ReadsBinaryPlyAndObjWithTextureIndices) {
  const std::string p = out("bin.ply");
  {
    std::ofstream f(p, std::ios::binary);
    f << "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
         "property float z\nproperty uchar red\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
    const float xyz[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0.5f}};
    for (auto& v : xyz) {
      f.write(reinterpret_cast<const char*>(v), sizeof v);
      f.put(char(200));
    }
    f.put(4);
    const int32_t idx[4] = {0, 1, 2, 3};
    f.write(reinterpret_cast<const char*>(idx), sizeof idx);
  }
  QuadMesh m = readQuadMesh(p);
  ASSERT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.positions[3][2], 0.5);
  ASSERT_EQ(m.quads.size(), 1u);
  EXPECT_EQ(m.quads[0], (std::array<uint32_t, 4>{0, 1, 2, 3}));

  const std::string o = out("vt.obj");
  writeText(o, "# c\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nf 1/1/1 2/1/1 3/1/1 -1/1/1\n");
  m = readQuadMesh(o);
  EXPECT_EQ(m.quads.at(0), (std::array<uint32_t, 4>{0, 1, 2, 3}));
}

TEST(QuadMeshIo, BadFilesNameTheFileAndTheProblem) {
  EXPECT_NE(errorOf(out("missing.obj")).find("missing.obj: cannot open"), std::string::npos);
  writeText(out("pent.obj"), "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 2 0\nf 1 2 3 4 5\n");
  EXPECT_NE(errorOf(out("pent.obj")).find("line 6: face with 5 vertices"), std::string::npos);
  writeText(out("range.obj"), "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 9\n");
  EXPECT_NE(errorOf(out("range.obj")).find("out of range"), std::string::npos);
  writeText(out("short.ply"), "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                              "property float z\nend_header\n0 0 0\n1 0\n");
  EXPECT_NE(errorOf(out("short.ply")).find("unexpected end"), std::string::npos);
  writeText(out("mesh.stl"), "solid");
  EXPECT_NE(errorOf(out("mesh.stl")).find("unknown mesh format"), std::string::npos);
}
