#pragma once
// The sharp-feature graph: sharp edges (dihedral angle above a threshold) and boundary edges,
// chained into curves between nodes. Nodes (corners) are vertices where the number of feature
// edges is not 2, or where a curve turns sharply. Marked on the mesh as named properties.
#include <map>
#include <vector>

#include "mesh/tri_mesh.h"

namespace isoquad {

inline constexpr const char* kPropFeatureEdge = "isoquad:feature_edge";  // bool per edge
inline constexpr const char* kPropCorner = "isoquad:corner";             // bool per vertex

struct FeatureOptions {
  // CAD default: B-Rep creases are rarely flatter than 35 deg, while facets of a finely
  // tessellated curved face meet at a few degrees.
  double sharp_angle_deg = 35.0;
  double corner_turn_deg = 45.0;  // a degree-2 feature vertex turning more than this is a corner
};

struct FeatureCurve {
  std::vector<int> vertices;  // in order; a closed curve repeats no vertex
  bool closed = false;        // a loop with no corner on it
  bool boundary = false;      // made of boundary edges (else sharp edges)
  double length = 0;
};

struct FeatureGraph {
  size_t sharp_edges = 0, boundary_edges = 0;
  std::vector<int> corners;           // node vertices, ascending
  std::map<int, size_t> corner_degrees;  // degree (feature edges at the node) -> how many nodes
  std::vector<FeatureCurve> curves;
  size_t turn_corners = 0;            // corners of degree 2 (sharp turns)
};

// Returns the feature graph and sets the two properties on `mesh` (created if missing).
FeatureGraph detectSharpFeatures(TriMesh& mesh, const FeatureOptions& options = {});

}  // namespace isoquad
