// Writes the decompose CLI tests' meshes: a smooth pant and the same pant slightly stretched
// (same feature graph, another geometry), a cylinder, and the direct-layout shapes (disk,
// torus and deformed copies), a six-loop flat plate, and a smooth closed genus-2 surface with a
// stretched copy as STL, into the folder given as argv[1].
#include <cstdio>
#include <string>

#include "support/shapes.h"
#include "support/shapes_holes.h"
#include "support/shapes_genus.h"

int main(int argc, char** argv) {
  if (argc != 2) return std::fprintf(stderr, "usage: write_shapes DIR\n"), 2;
  const std::string dir = argv[1];
  isoquad::TriMesh pants = isoquad::test::makePants(8);
  bool ok = isoquad::test::writeMesh(pants, dir + "/pants.stl");
  ok = ok && isoquad::test::writeMesh(isoquad::test::stretched(pants), dir + "/pants_stretched.stl");
  ok = ok && isoquad::test::writeMesh(isoquad::test::makeCylinder(24, 8), dir + "/cylinder.stl");
  // Direct layouts (no pants): a disk and a bent, stretched copy; a torus and a scaled copy.
  isoquad::TriMesh disk = isoquad::test::makeDisk(24, 6);
  ok = ok && isoquad::test::writeMesh(disk, dir + "/disk.stl");
  for (auto v : disk.vertices()) {
    auto p = disk.point(v);
    disk.set_point(v, isoquad::Vec3(1.2 * p[0], 0.9 * p[1], 0.4 * (p[0] * p[0] + p[1] * p[1])));
  }
  ok = ok && isoquad::test::writeMesh(disk, dir + "/disk_bent.stl");
  isoquad::TriMesh torus = isoquad::test::makeTorus(32, 16);
  ok = ok && isoquad::test::writeMesh(torus, dir + "/torus.stl");
  for (auto v : torus.vertices()) {
    auto p = torus.point(v);
    torus.set_point(v, isoquad::Vec3(1.2 * p[0], 0.9 * p[1], 1.1 * p[2]));
  }
  ok = ok && isoquad::test::writeMesh(torus, dir + "/torus_scaled.stl");
  // A flat plate with six loops (a loops-6 region: four pants), as in casting_layout_test.cpp.
  ok = ok && isoquad::test::writeMesh(isoquad::test::makeFlatPlateSixLoops(36), dir + "/plate6.stl");
  isoquad::TriMesh genus2 = isoquad::test::makeSmoothGenus2();
  ok = ok && isoquad::test::writeMesh(genus2, dir + "/genus2.stl");
  ok = ok && isoquad::test::writeMesh(isoquad::test::stretched(genus2), dir + "/genus2_stretched.stl");
  return ok ? 0 : 1;
}
