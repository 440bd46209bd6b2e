#pragma once
// The sharp-feature graph: sharp edges and boundary edges, chained into curves between nodes.
// Nodes (corners) are vertices where the number of feature edges is not 2, or where a curve
// turns sharply. Marked on the mesh as named properties.
//
// Which edges are sharp is decided per curve, for the family (feature_decision.h): candidate
// curves are the chains of edges whose dihedral angle exceeds the lower edge of a hysteresis
// band round sharp_angle_deg; a curve clearly above the band is sharp, one inside it takes the
// decision of its matching curve on the family's reference (options.reference), or on a mesh
// decided alone the threshold's; open curves that end inside a face are dropped when weak.
// A mesh read from a CAD file (brep_tags.h) takes its B-Rep's crease edges instead
// (brep_features.h), with no family decision: its B-Rep edges do not depend on the triangulation.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "mesh/tri_mesh.h"

namespace isoquad {

inline constexpr const char* kPropFeatureEdge = "isoquad:feature_edge";  // bool per edge
inline constexpr const char* kPropCorner = "isoquad:corner";             // bool per vertex

struct FeatureReference;  // feature_decision.h

struct FeatureOptions {
  // CAD default: B-Rep creases are rarely flatter than 35 deg, while facets of a finely
  // tessellated curved face meet at a few degrees.
  double sharp_angle_deg = 35.0;
  // Hysteresis half-width: a curve whose mean dihedral lies within this of sharp_angle_deg is
  // one whose sharpness the triangulation alone can flip (a coarse fillet's facet rows, a
  // crease between chord-faceted faces); on an instance it takes the reference's decision. At
  // most half the way from the threshold to 0 or 180 deg (a smaller threshold narrows it).
  double sharp_band_deg = 10.0;
  double corner_turn_deg = 45.0;  // a degree-2 feature vertex turning more than this is a corner
  // An open sharp curve ending inside a face (a feature vertex of degree 1) shorter than this
  // fraction of the bounding-box diagonal is dropped: two quad edges at the default edge length
  // (1 % of the diagonal) cannot follow it.
  double dangling_min_length = 0.02;
  // A curve of an instance is the same as a reference curve when it lies within this fraction of
  // the reference's diagonal of it on average: how far a family's features move at most.
  double match_distance = 0.05;
  // The family's decision (the reference's candidate curves); null: this mesh decides alone.
  std::shared_ptr<const FeatureReference> reference;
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
  // From the decision (feature_decision.h), one line each: curves dropped (in the band without a
  // reference feature, weak curves ending inside a face); strong open curves ending inside a
  // face (kept: no layout ends arcs inside a region); curves that contradict the reference.
  std::vector<std::string> notes, dangling, differences;
};

// Returns the feature graph (decided as described above) and sets the two properties on `mesh`
// (created if missing).
FeatureGraph detectSharpFeatures(TriMesh& mesh, const FeatureOptions& options = {});

// Returns why no layout can be made from `g` ("" when one can): the curves that contradict the
// family's reference, else the strong open curves that end inside a face.
std::string featureRefusal(const FeatureGraph& g);

// Returns the graph of the edges flagged in `feature_edge` (per edge; boundary edges are
// features whatever the flag): corners, curves, counts. Sets no property.
FeatureGraph featureGraphOfEdges(const TriMesh& mesh, std::vector<char> feature_edge, double corner_turn_deg);

// Returns the dihedral angle of each edge in degrees (the angle between the two face normals,
// 0 = flat; 0 for boundary edges).
std::vector<double> edgeDihedrals(const TriMesh& mesh);

}  // namespace isoquad
