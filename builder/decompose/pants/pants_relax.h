#pragma once
// Pants cycles moved off the holes they wrap. Algorithm 2's cycles are shortest edge paths:
// they run one edge away from the boundaries, so the pants on either side have no room
// between a cycle and its holes (the four-cuboid's squares then hug the cycle, patches one
// triangle wide fold). Each cycle k is replaced, in order, by a level curve of the harmonic
// function phi on the union U of its two pants (phi = 0 on the other two loops of one pant,
// 1 on those of the other): between phi's two saddle levels the level set is one closed
// curve separating the pants' loops as cycle k does, hence in cycle k's class, and it lies
// where the harmonic "potential" between the two pairs of loops is half-way, off both. The
// level taken is the middle of the levels (sampled every 1/40) whose set is one closed curve;
// a cycle whose U has no such level is kept as it was (said in the result).
#include <vector>

#include "decompose/pants/pants_decomposition.h"
#include "mesh/tri_mesh.h"
#include "surface/result.h"
#include "surface/surface_point.h"

namespace isoquad {

struct RelaxedCycles {
  std::vector<SurfaceCurve> cycles;  // cycle k, on the decomposed mesh
  std::vector<char> moved;           // 1: replaced by a level curve, 0: kept (no single-curve level)
  std::vector<double> levels;        // phi's level of each moved cycle
};

// Returns the decomposition's cycles relaxed as above, on `mesh` (the mesh `pd` decomposed);
// error when a cycle's pants cannot be found again after an earlier cycle moved.
Result<RelaxedCycles> relaxPantsCycles(const TriMesh& mesh, const PantsDecomposition& pd);

}  // namespace isoquad
