// Writes the decompose CLI tests' meshes: a smooth pant and the same pant slightly stretched
// (same feature graph, another geometry) as STL, into the folder given as argv[1].
#include <cstdio>
#include <string>

#include "support/shapes.h"

int main(int argc, char** argv) {
  if (argc != 2) return std::fprintf(stderr, "usage: write_shapes DIR\n"), 2;
  const std::string dir = argv[1];
  isoquad::TriMesh pants = isoquad::test::makePants(8);
  bool ok = isoquad::test::writeMesh(pants, dir + "/pants.stl");
  for (auto v : pants.vertices()) {
    auto p = pants.point(v);
    pants.set_point(v, isoquad::Vec3(1.1 * p[0], 0.95 * p[1], p[2] + 0.05 * p[0]));
  }
  ok = ok && isoquad::test::writeMesh(pants, dir + "/pants_stretched.stl");
  ok = ok && isoquad::test::writeMesh(isoquad::test::makeCylinder(24, 8), dir + "/cylinder.stl");
  return ok ? 0 : 1;
}
