#pragma once
// The trivial connection (Crane, Desbrun, Schröder 2010): the least-norm angle adjustment x
// on the dual edges of each region between features such that
//  - round every vertex off the features the adjusted holonomy is the prescribed index:
//      sum over its edges, crossed counter-clockwise, of x = index * 2 pi - angle defect;
//  - through every sector (fan between two feature edges at a vertex) the field turns from the
//    first face's constraint direction to the last one's by the corner's quarter turns;
//  - round every non-contractible cycle the holonomy is a whole number of quarter turns, and
//    along a path between two feature loops of a region the field arrives aligned -- the
//    quarter turns are chosen by rounding the current solution (one row per region and round,
//    the most nearly satisfied first), until no cycle or path is left unsatisfied.
// Least norm in the Dirichlet weights W (connection.h): x = W^-1 A^T (A W^-1 A^T)^-1 b, one
// row per region dropped (its local rows sum to zero: discrete Gauss-Bonnet) after checking
// the targets sum to zero there too -- the topological condition on the prescription.
#include <string>
#include <vector>

#include "field/connection.h"
#include "field/feature_sectors.h"
#include "surface/result.h"

namespace isoquad::field {

struct TrivialConnection {
  std::vector<double> x;      // per edge (0 on feature and boundary edges)
  std::vector<double> theta;  // per face: the field's angle in the face frame (parallel transport of x)
  size_t global_rows = 0;
  int rounds = 0;
};

// `index4` per vertex (quarter turns, used off features); `sector_shift` per sector: quarter
// turns removed from the corner's nearest count (a prescribed corner index). Errors name the
// region whose sums disagree.
Result<TrivialConnection> solveTrivialConnection(const TriMesh& mesh, const Connection& c, const FeatureStructure& fs,
                                                 const std::vector<int>& index4, const std::vector<int>& sector_shift,
                                                 int max_rounds);

// The angle of face f's constraint edge in f's frame (halfedge 0's direction).
double constraintAngle(const TriMesh& mesh, const Connection& c, const FeatureStructure& fs, int f);

}  // namespace isoquad::field
