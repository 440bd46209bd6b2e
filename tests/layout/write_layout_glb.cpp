// Writes the analytic layouts as GLB files for the glTF validator test (argv[1] = directory).
#include "analytic_layouts.h"
#include "layout/arc_counts.h"
#include "layout/layout_export.h"

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: write_layout_glb DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  isoquad::QuadLayout cube = isoquad::test::cubeLayout().layout;
  cube.arcs[0].sharp = true;
  isoquad::writeLayoutGltf(cube, dir + "/layout_cube.glb");
  isoquad::writeLayoutGltf(isoquad::test::diskLayout().layout, dir + "/layout_disk.glb");
  return 0;
}
