#pragma once
// Test fixtures of higher genus and with boundaries, for handle loops and pants: a slab with
// a row of through-holes (any genus), the same rounded smooth, and a torus with a hole punched in it.
#include "mesh/tri_mesh.h"

namespace isoquad::test {

// Slab [0, 2h+1] x [0,3] x [0,1] (n voxels per unit) with h square through-holes in a row:
// closed, genus h, chi = 2 - 2h, sharp rims.
TriMesh makeHoledSlab(int holes, int n = 1);
// makeHoledSlab(holes, n) smoothed by `rounds` uniform Laplacian rounds and projected onto a
// smooth implicit surface round its bars (radius ~0.45): a smooth closed surface of genus
// `holes` (no edge sharper than 35 degrees for n >= 5), about (2 holes + 1) x 3 x 0.9.
TriMesh makeSmoothHoledSlab(int holes, int n = 5, int rounds = 10);
// makeSmoothHoledSlab(2, n, rounds): the smooth closed genus-2 test surface.
inline TriMesh makeSmoothGenus2(int n = 5, int rounds = 10) { return makeSmoothHoledSlab(2, n, rounds); }
// makeTorus(nu, nv) with the two triangles of one grid quad on the outer equator removed:
// genus 1, one boundary loop of 4 edges, chi = -1.
TriMesh makePunchedTorus(int nu = 24, int nv = 12);

}  // namespace isoquad::test
