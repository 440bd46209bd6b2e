// quad_distance QUADS.obj INPUT_MESH: two-sided distance between a quad mesh (e.g. a ROM
// evaluated with `isoquad eval -o x.obj` at an unseen instance's parameters) and that
// instance's own triangulation, relative to its bounding-box diagonal.
#include <cstdio>

#include "family/build_instance.h"
#include "quads/quad_mesh_io.h"
#include "quads/surface_distance.h"

int main(int argc, char** argv) {
  if (argc != 3) return std::fprintf(stderr, "usage: quad_distance QUADS.obj INPUT_MESH\n"), 2;
  try {
    isoquad::QuadMesh q = isoquad::readQuadMesh(argv[1]);
    isoquad::TriMesh t = isoquad::readInstanceMesh(argv[2]);
    isoquad::SurfaceDistance d = isoquad::twoSidedDistance(q, t);
    std::printf("%s vs %s: distance max %.4f%% mean %.4f%% of diag %.4g\n", argv[1], argv[2], 100 * d.max, 100 * d.mean,
                d.diagonal);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "quad_distance: %s\n", e.what());
    return 1;
  }
  return 0;
}
