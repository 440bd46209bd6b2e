#pragma once
// The parts of the sharp-feature graph that do not depend on how feature edges were chosen
// (dihedral angles with the family decision, or a B-Rep): vertex degrees and the chaining of
// edges into curves. One implementation for both routes (featureGraphOfEdges, detectBrepFeatures).
#include <vector>

#include "mesh/sharp_features.h"

namespace isoquad {

// Returns the number of feature edges at each vertex (`feature`: a flag per edge).
std::vector<int> featureDegrees(const TriMesh& mesh, const std::vector<char>& feature);

// Appends to g.curves the feature edges (`feature`, per edge) chained from corner to corner
// (`corner`, per vertex; g.corners filled with the same vertices); what is left are closed loops
// without corners.
void chainFeatureCurves(const TriMesh& mesh, const std::vector<char>& feature, const std::vector<char>& corner,
                        FeatureGraph& g);

}  // namespace isoquad
