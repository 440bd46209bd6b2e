// Writes the small generated families of the first-pass and kill tests into DIR (argv[1]):
//   DIR/disks/params.csv   N bent disks (argv[2], default 12), parameters a (bend) and b (stretch)
//   DIR/bad.csv            one table with one of each input problem the first pass must name:
//                          a constant column, a repeated parameter point, the same mesh twice, two
//                          meshes with the same file name in different folders, a missing file,
//                          another topology (a torus) and a truncated STL
//   DIR/failing.csv        five disks and one with a zero-area face: passes the first pass (same
//                          counts and topology), fails when meshed
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "support/shapes.h"

using namespace isoquad;

namespace {

TriMesh bentDisk(double a, double b) {
  TriMesh disk = test::makeDisk(32, 8);
  for (auto v : disk.vertices()) {
    auto p = disk.point(v);
    disk.set_point(v, Vec3((1 + 0.3 * b) * p[0], p[1], a * (p[0] * p[0] + p[1] * p[1])));
  }
  return disk;
}

// A disk whose triangle (centre, p0, p1) has zero area: p0 moved onto the segment centre-p1.
TriMesh degenerateDisk() {
  TriMesh disk = bentDisk(0, 0);
  TriMesh::VertexHandle p0, p1;
  for (auto v : disk.vertices()) {
    const Vec3 p = disk.point(v);
    if (std::abs(p.norm() - 1.0 / 8) > 1e-9) continue;
    const double angle = std::atan2(p[1], p[0]);
    if (std::abs(angle) < 1e-9) p0 = v;
    if (std::abs(angle - 2 * M_PI / 32) < 1e-9) p1 = v;
  }
  disk.set_point(p0, 0.5 * disk.point(p1));
  return disk;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return std::fprintf(stderr, "usage: make_family_inputs DIR [N]\n"), 2;
  const std::string dir = argv[1];
  const int n = argc > 2 ? std::atoi(argv[2]) : 12;
  std::filesystem::create_directories(dir + "/disks");
  std::filesystem::create_directories(dir + "/a");
  std::filesystem::create_directories(dir + "/b");
  std::string csv = "mesh,a,b\n";
  bool ok = true;
  for (int i = 0; i < n; ++i) {
    // A deterministic scatter over [0, 0.5] x [0, 1] (golden-ratio sequence): no repeated point.
    const double a = 0.5 * std::fmod(0.5 + i * 0.6180339887498949, 1.0), b = double(i) / std::max(1, n - 1);
    char name[32], row[96];
    std::snprintf(name, sizeof name, "disk_%02d.stl", i);
    std::snprintf(row, sizeof row, "%s,%.17g,%.17g\n", name, a, b);
    ok = ok && test::writeMesh(bentDisk(a, b), dir + "/disks/" + name);
    csv += row;
  }
  ok = ok && test::writeBytes(dir + "/disks/params.csv", csv);
  ok = ok && test::writeMesh(bentDisk(0.1, 0.7), dir + "/a/part.stl");
  ok = ok && test::writeMesh(bentDisk(0.2, 0.8), dir + "/b/part.stl");
  ok = ok && test::writeMesh(test::makeTorus(16, 8), dir + "/torus.stl");
  ok = ok && test::writeBytes(dir + "/truncated.stl", std::string(80, 'x') + std::string("\x10\0\0\0", 4) + "short");
  ok = ok && test::writeBytes(dir + "/bad.csv",
                              "mesh,a,b,c\n"
                              "disks/disk_00.stl,0,0,1\n"
                              "disks/disk_01.stl,0.5,0.2,1\n"
                              "disks/disk_02.stl,0.5,0.2,1\n"
                              "disks/disk_00.stl,0.9,0.9,1\n"
                              "a/part.stl,0.1,0.7,1\n"
                              "b/part.stl,0.2,0.8,1\n"
                              "missing.stl,0.3,0.3,1\n"
                              "torus.stl,0.4,0.1,1\n"
                              "truncated.stl,0.6,0.6,1\n");
  ok = ok && test::writeMesh(degenerateDisk(), dir + "/degenerate.obj");
  ok = ok && test::writeBytes(dir + "/failing.csv",
                              "mesh,a,b\n"
                              "disks/disk_00.stl,0,0\n"
                              "disks/disk_01.stl,0.5,0.2\n"
                              "degenerate.obj,0.05,0.05\n"
                              "disks/disk_04.stl,0.25,0.5\n"
                              "disks/disk_02.stl,0.1,0.9\n"
                              "disks/disk_03.stl,0.4,1\n");
  return ok ? 0 : 1;
}
