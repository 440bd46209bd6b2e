#pragma once
// The parts of the sharp-feature graph that do not depend on how feature edges were chosen
// (dihedral angles or a B-Rep): vertex degrees and the chaining of edges into curves.
#include <vector>

#include "mesh/sharp_features.h"

namespace isoquad {

// Returns the number of feature edges at each vertex (`feature`: the kPropFeatureEdge property).
std::vector<int> featureDegrees(const TriMesh& mesh, OpenMesh::EPropHandleT<bool> feature);

// Appends to g.curves the feature edges chained from corner to corner (kPropFeatureEdge and
// kPropCorner set on `mesh`, g.corners filled); what is left are closed loops without corners.
void chainFeatureCurves(const TriMesh& mesh, FeatureGraph& g);

}  // namespace isoquad
