#pragma once
// Genus-0 test surfaces with many boundary loops, for the pants decomposition: holes are
// square blocks of grid cells, so every boundary is a clean loop (no pinched vertices).
#include <vector>

#include "mesh/tri_mesh.h"

namespace isoquad::test {

// One hole of a sphere: the block of cells [u0, u0 + size) x [w0, w0 + size) on cube face
// `face` (0..5 = +x, +y, +z, -x, -y, -z), in cells of that face's n x n grid.
struct SphereHole {
  int face = 0, u0 = 0, w0 = 0, size = 1;
};

// Returns the holes centred on the first k cube faces (k <= 6), each n/2 cells wide, moved by
// `shift` cells along the face's first grid direction (a "moved holes" instance).
std::vector<SphereHole> centredHoles(int n, int k, int shift = 0);
// Unit sphere (equal-angle cube grid, 6 n^2 cells split in two) with the given holes, then
// scaled per axis by `scale`: genus 0, one boundary loop per hole, no sharp edges.
TriMesh makeSphereWithHoles(int n, const std::vector<SphereHole>& holes, Vec3 scale = Vec3(1, 1, 1));
// Flat plate [-1,1]^2 in z=0 on an n x n grid with a central square bore and four square holes
// near the corners (n >= 10): genus 0, six boundary loops — the casting base face's topology.
TriMesh makeFlatPlateSixLoops(int n = 20);

}  // namespace isoquad::test
