#pragma once
// Sharp features of a mesh read from a CAD file, from its B-Rep instead of dihedral angles:
// a feature edge is a mesh edge on a B-Rep edge whose faces meet as a crease (C0, the largest
// angle between their normals along it above FeatureOptions::sharp_angle_deg), or on a free
// (boundary) edge; seams, tangent (G1 or smoother) and degenerate edges never are. Corners are
// B-Rep vertices where the number of feature edges is not 2, or where the two turn by more than
// corner_turn_deg (from the edges' exact tangents). The feature curves are thus exactly the
// chosen B-Rep edges, whatever the triangulation.
#include "mesh/brep_tags.h"
#include "mesh/sharp_features.h"

namespace isoquad {

// Returns the feature graph and sets kPropFeatureEdge / kPropCorner, as detectSharpFeatures.
FeatureGraph detectBrepFeatures(TriMesh& mesh, const BrepTags& brep, const FeatureOptions& options);

// True when B-Rep edge `e` is a layout feature under `options`.
bool isBrepFeature(const cad::CadEdge& e, const FeatureOptions& options);

}  // namespace isoquad
