// Writes the CLI test inputs into the folder given as argv[1]: good meshes in every format,
// one file per defect, and small families (good and bad params.csv).
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>

#include "support/shapes.h"

using namespace isoquad;

namespace {

std::string dir;
bool ok = true;

void write(const TriMesh& m, const std::string& name, bool binary = true) {
  ok = test::writeMesh(m, dir + "/" + name, binary) && ok;
}
void bytes(const std::string& name, const std::string& content) {
  ok = test::writeBytes(dir + "/" + name, content) && ok;
}
std::string slurp(const std::string& name) {
  std::ifstream in(dir + "/" + name, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}
TriMesh scaled(TriMesh m, double s) {
  for (auto v : m.vertices()) m.point(v) *= s;
  return m;
}

// Two unit tetrahedra as OBJ text; `second` lists the second one's four corners.
const char* kTetra = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n";

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_fixtures DIR\n");
    return 2;
  }
  dir = argv[1];
  // Good inputs.
  write(test::makeCube(4), "cube.stl");
  write(test::makeCube(4), "cube_ascii.stl", false);
  write(test::makeTorus(24, 12), "torus.obj");
  write(test::makePants(8), "pants.ply");
  write(test::makeGenus2Plate(2), "plate.off", false);
  write(test::makeCube(3), "cube.glb");
  write(test::makeCube(3), "cube.gltf");
  bytes("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  // Unreadable / truncated.
  std::string stl = slurp("cube.stl");
  bytes("truncated.stl", stl.substr(0, stl.size() - 120));
  std::string astl = slurp("cube_ascii.stl");
  bytes("truncated_ascii.stl", astl.substr(0, astl.size() / 2));
  std::string glb = slurp("cube.glb");
  bytes("truncated.glb", glb.substr(0, glb.size() - 40));
  bytes("empty.obj", "");
  bytes("garbage.ply", "ply\nformat ascii 1.0\nelement vertex 99999999\nproperty float x\nproperty float y\n"
                       "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n1 2 3\n");
  bytes("bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
  bytes("mesh.xyz", "0 0 0\n");
  // One defect each.
  bytes("nan.off", "OFF\n4 4 0\n0 0 0\nnan 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n");
  {
    TriMesh m = test::makeCube(1);
    m.point(TriMesh::VertexHandle(3))[2] = std::numeric_limits<double>::infinity();
    write(m, "inf.stl");  // binary STL stores the float infinity as is
  }
  // A square fanned from a point on its bottom edge, plus the flat sliver (face 3) along it.
  bytes("zero_area.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0 0\nf 1 5 4\nf 5 2 3\nf 5 3 4\nf 5 1 2\n");
  bytes("duplicate_faces.obj", std::string(kTetra) + "f 2 3 4\n");
  bytes("duplicate_vertices.obj",
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 0 0 0\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 5 4 3\n");
  bytes("non_manifold_edge.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n");
  // Two tetrahedra sharing only vertex 4.
  bytes("non_manifold_vertex.obj", std::string(kTetra) +
                                       "v 0 0 2\nv 1 0 2\nv 0 1 2\nf 4 6 5\nf 4 5 7\nf 5 6 7\nf 4 7 6\n");
  bytes("flipped.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 3 4\n");
  bytes("two_components.obj", std::string(kTetra) +
                                  "v 5 0 0\nv 6 0 0\nv 5 1 0\nv 5 0 1\nf 5 7 6\nf 5 6 8\nf 6 7 8\nf 5 8 7\n");
  {
    TriMesh m = test::makeCube(2);
    for (auto v : m.vertices())
      if (m.point(v) == Vec3(0.5, 0.5, 1.0)) m.point(v) = Vec3(0.5, 0.5, -0.5);
    write(m, "self_intersecting.obj");
  }
  // Families.
  write(scaled(test::makeCube(3), 1.0), "fam_a.stl");
  write(scaled(test::makeCube(3), 1.5), "fam_b.stl");
  write(scaled(test::makeCube(4), 2.0), "fam_c.obj");
  write(test::makeGenus2Plate(1), "fam_plate.stl");
  bytes("family.csv", "mesh,size,ratio\nfam_a.stl,1,0.5\nfam_b.stl,1.5,0.5\n# a comment\n\nfam_c.obj,2,0.25\n");
  bytes("family_differs.csv", "mesh,size\nfam_a.stl,1\nfam_plate.stl,2\nfam_b.stl,3\n");
  bytes("family_bad_number.csv", "mesh,size\nfam_a.stl,1\nfam_b.stl,abc\n");
  bytes("family_bad_cells.csv", "mesh,size,ratio\nfam_a.stl,1\n");
  bytes("family_bad_header.csv", "file,size\nfam_a.stl,1\n");
  bytes("family_missing.csv", "mesh,size\nfam_a.stl,1\nnot_there.stl,2\n");
  if (!ok) std::fprintf(stderr, "make_fixtures: could not write into %s\n", dir.c_str());
  return ok ? 0 : 1;
}
