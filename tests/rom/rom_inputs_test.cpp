#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "quads/quad_mesh_io.h"
#include "rom/param_table.h"
#include "rom/sha256.h"
#include "rom/snapshots.h"
#include "rom_test_families.h"

using namespace isoquad;
using namespace isoquad::rom;

namespace {
std::string out(const std::string& name) { return std::string(ISOQUAD_TEST_OUT) + "/rom_in_" + name; }
void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }
std::string tableError(const std::string& text) {
  writeText(out("bad.csv"), text);
  try {
    readParamTable(out("bad.csv"));
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Sha256, KnownVectors) {
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  std::string million(1000000, 'a');
  EXPECT_EQ(sha256Hex(million), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  writeText(out("abc.txt"), "abc");
  EXPECT_EQ(sha256File(out("abc.txt")), sha256Hex("abc"));
}

TEST(ParamTable, ReadsHeaderRowsAndResolvesPathsAgainstTheCsv) {
  writeText(out("p.csv"), "mesh, radius ,height\r\n# comment\n\na.obj,1.5,2\n/abs/b.ply,2e0,\"3\"\n");
  ParamTable t = readParamTable(out("p.csv"));
  ASSERT_EQ(t.names, (std::vector<std::string>{"radius", "height"}));
  ASSERT_EQ(t.meshes.size(), 2u);
  EXPECT_EQ(t.meshes[0], std::string(ISOQUAD_TEST_OUT) + "/a.obj");
  EXPECT_EQ(t.meshes[1], "/abs/b.ply");
  EXPECT_EQ(t.values(1, 0), 2.0);
  EXPECT_EQ(t.values(1, 1), 3.0);
}

TEST(ParamTable, ErrorsNameLineAndColumn) {
  // The messages are those of the one params.csv reader (util/params_csv.h).
  EXPECT_NE(tableError("file,a\nx.obj,1\n").find("bad.csv: line 1: header must start with 'mesh'"), std::string::npos);
  EXPECT_NE(tableError("mesh,a,b\nx.obj,1\n").find("bad.csv: line 2: 2 cells, the header has 3"), std::string::npos);
  EXPECT_NE(tableError("mesh,a,b\nx.obj,1,zz\n").find("bad.csv: line 2: column 3 (b): 'zz' is not a finite number"),
            std::string::npos);
  EXPECT_NE(tableError("mesh,a,a\n").find("repeated"), std::string::npos);
  EXPECT_NE(tableError("mesh,a\n").find("no instances"), std::string::npos);
  EXPECT_NE(tableError("mesh\nx.obj\n").find("bad.csv: line 1: no parameter columns"), std::string::npos);
}

TEST(Snapshots, ColumnsKeepVertexOrderAndConnectivityIsChecked) {
  Eigen::MatrixXd P(3, 2);
  P << 1, 1, 2, 1, 1, 3;
  Snapshots s = fam::snapshotsOf(P, [](const Eigen::VectorXd& p) { return fam::cylinder(p(0), p(1)); });
  ASSERT_EQ(s.matrix.cols(), 3);
  EXPECT_EQ(s.matrix.col(1), fam::flatPositions(fam::cylinder(2, 1)));

  QuadMesh a = fam::cylinder(1, 1), b = a;
  std::swap(b.quads[7][1], b.quads[7][2]);
  const std::string pa = out("a.obj"), pb = out("b.obj");
  writeQuadMesh(pa, a);
  writeQuadMesh(pb, b);
  Progress quiet;
  try {
    readSnapshots({pa, pa, pb}, quiet);
    FAIL() << "no error for a different connectivity";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("instance 2 (" + pb + ")"), std::string::npos) << msg;
    EXPECT_NE(msg.find("quad 7 is"), std::string::npos) << msg;
  }
  QuadMesh c = fam::cylinder(1, 1, 12, 4);
  writeQuadMesh(out("c.obj"), c);
  EXPECT_THROW(readSnapshots({pa, out("c.obj")}, quiet), std::runtime_error);
}
