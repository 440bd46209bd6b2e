#pragma once
// Singularity indices of a cross field read off its matchings (the field itself, not how it was
// built), and the index each vertex is expected to have: prescribed, a feature or boundary
// corner's own (its sectors' nearest quarter turns), 0 elsewhere.
#include <vector>

#include "field/connection.h"
#include "field/feature_sectors.h"

namespace isoquad::field {

// Per vertex, in quarter turns, from theta per face and rotation per edge (cross_field.h):
// interior, (angle defect + sum of rotations crossed counter-clockwise) / 90deg -- the
// matchings' count, as rotation is what is left of each turn after its nearest quarter;
// boundary, 2 - the quarter turns the field makes through the corner.
std::vector<int> fieldIndices(const TriMesh& mesh, const Connection& c, const std::vector<double>& theta,
                              const std::vector<double>& rotation);

// Per vertex: 4 - sum of its sectors' quarter turns (2 - ... on the boundary) on features, 0 off them.
std::vector<int> cornerIndices(const TriMesh& mesh, const FeatureStructure& fs);

}  // namespace isoquad::field
