#pragma once
// Which edges are sharp, decided per curve and for the family (so that instances differing
// only by their triangulation never differ in features):
//
//  1. Candidates: the chains of edges whose dihedral exceeds sharp_angle_deg - sharp_band_deg
//     (the band's lower edge), split at the nodes of that graph; each curve's dihedral is the
//     length-weighted mean of its edges'.
//  2. A curve above the band (mean > sharp + band) is sharp. A curve inside the band is sharp
//     on a mesh decided alone (the family's reference) when its mean exceeds sharp_angle_deg;
//     on an instance it takes the decision of the nearest reference candidate (symmetric mean
//     distance of the two polylines within match_distance of the reference's diagonal), and is
//     not sharp when no reference curve lies that near (the reference has no crease there).
//     Distances are measured between the reference's curves and the images of the instance's
//     under the map, axis by axis affine, that takes the instance's bounding box onto the
//     reference's (a family's features move with its proportions: a longer shank carries its
//     tip chamfer along).
//  3. An open sharp curve that ends inside a face (a feature vertex of degree 1) is dropped
//     when weak: its dihedral within the band or below (mean <= sharp + band), or its length
//     under dangling_min_length of the diagonal; repeated until none is left. A strong one is
//     kept and listed (the layout refuses it: no layout arc ends inside a region yet).
//  4. Against a reference, an instance whose graph counts (curves, closed curves, corners)
//     differ from the reference's names the curves that differ: reference sharp curves with no
//     sharp curve of the instance near them, and the instance's sharp curves with none of the
//     reference's near them (a missing hole, an extra rib).
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "mesh/sharp_features.h"

namespace isoquad {

// One candidate curve of the reference (not a boundary curve), as an instance needs it.
struct ReferenceCurve {
  std::vector<Vec3> samples;  // evenly spaced by arc length (a closed curve's first not repeated)
  bool closed = false;
  bool sharp = false;         // the reference's decision (step 2)
  bool kept = false;          // still a feature after step 3
  double length = 0, dihedral_deg = 0;
};

struct FeatureReference {
  Vec3 box_min{0, 0, 0}, box_max{0, 0, 0};  // the reference's bounding box
  double diagonal = 0;                       // its diagonal
  std::vector<ReferenceCurve> curves;
  size_t feature_curves = 0, closed_curves = 0, corners = 0;  // the reference's final graph
};

struct FeatureDecision {
  std::vector<char> feature_edge;  // per edge: sharp (boundary edges are features anyway)
  FeatureGraph graph;              // of feature_edge, with the notes, dangling and differences
  FeatureReference own;            // this mesh's candidates, to serve as a family's reference
};

// Returns the decision on `mesh` (against options.reference when set).
FeatureDecision decideFeatures(const TriMesh& mesh, const FeatureOptions& options);
// Returns the decision of `mesh` alone, as the reference of a family.
std::shared_ptr<const FeatureReference> featureReference(const TriMesh& mesh, FeatureOptions options);

// The reference as JSON (layout.json's family.features) and back; false with `error` set
// when a field is missing or has the wrong type.
nlohmann::json featureReferenceToJson(const FeatureReference& r);
bool featureReferenceFromJson(const nlohmann::json& j, FeatureReference& r, std::string& error);

}  // namespace isoquad
