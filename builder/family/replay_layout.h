#pragma once
// A family's layout file (layout.json): the reference's quad layout with its arc counts
// (layout_json.h format) plus a "family" object holding what another instance needs: the
// decomposition record, feature and template options, the edge length, and (the default
// way, design brief decision 8) the reference mesh and its layout curves for the transport.
//
// How an instance gets the layout ("transfer"): "transport" carries the reference's curves
// through region-wise maps (transport/transport.h); "replay" re-runs the layout rules on the
// instance with the reference's recorded choices (the earlier way, kept as a baseline and for
// the regions the transport does not map yet: genus >= 1, spheres without loops). A layout
// file written before the transport has no "transport" object and is replayed, as it was made.
#include <memory>
#include <string>
#include <vector>

#include "decompose/decompose.h"
#include "family/candidate_layouts.h"
#include "family/carried_quads.h"
#include "layout/quad_layout.h"
#include "mesh/components.h"
#include "transport/transport.h"

namespace isoquad {

// The parameterizations `param` may name, and whether it is one of the global ones.
inline bool knownParam(const std::string& p) {
  return p == "patch-maps" || p == "global" || p == "global-refined" || p == "global-opt" || p == "carried";
}
inline bool globalParam(const std::string& p) { return p == "global" || p == "global-refined" || p == "global-opt"; }

struct FamilyLayout {
  QuadLayout layout;           // the reference's, counts set
  DecompositionRecord record;  // the reference's combinatorial choices
  DecomposeOptions options;    // sharp angle, templates, config hub
  double edge_length = 0;      // the target the counts were chosen for
  std::string reference;       // the reference mesh as given
  std::string transfer = "replay";     // "transport" or "replay" (see above)
  std::string transfer_note;           // why a requested transport fell back to replay
  std::string map_strain = "l2";       // transport: how its maps measure strain, "l2" or "l1" (transport/chart_relax.h)
  std::string loop_turn = "position";  // transport: how corner-free loops turn, "position" or "shape" (transport/loop_map.h)
  std::vector<std::string> feature_notes;  // the reference's feature decision: curves dropped or kept
  std::string construction = "templates";  // which construction laid out the reference: templates or general
  std::string construction_note;           // with --layout auto: why the templates were not used
  std::vector<RegionCandidates> candidates;  // per region with a choice: the candidates' scores and the one kept
  // How each instance's patches are mapped: "patch-maps" (one MVC map per patch, the default),
  // "global" (one seamless parameterization, param/global_layout_maps.h, nodes and arcs where
  // the transfer put them), "global-refined" (the same on triangles refined round the cones,
  // param/refine_round_vertices.h: measured, not the default), "global-opt" (the same after layout embedding optimization,
  // param/embedding_optimization.h: measured, not the default) or "carried" (the reference's
  // quads carried by the transport's map, carried_quads.h). Chosen per run
  // by the command (--param), not stored in layout.json.
  std::string param = "patch-maps";
  ComponentChoice component;   // of meshes with several components, the one meshed (every instance)
  // Transport only: the reference mesh and curves (written to layout.json) and the prepared
  // reference side built from them.
  std::shared_ptr<const TriMesh> reference_mesh;
  std::shared_ptr<const LayoutCurves> reference_curves;
  std::shared_ptr<const TransportSource> transport;
  // --param carried: the reference's quads, made on first use (carried_quads.h).
  std::shared_ptr<ReferenceQuadsOnce> reference_quads = std::make_shared<ReferenceQuadsOnce>();
};

// Sets family.transport (and the mesh and curves it is made from) for the reference `mesh`
// with layout curves `curves`; when the transport cannot map the reference, falls back to
// "replay" and says why in transfer_note.
void prepareFamilyTransport(FamilyLayout& family, const TriMesh& mesh, const LayoutCurves& curves);

// Writes layout.json; throws LayoutError when the file cannot be written.
void saveFamilyLayout(const FamilyLayout& family, const std::string& path);
// Returns the family layout in `path`; throws LayoutError naming the file and what is wrong
// (a plain isoquad-layout without the "family" object cannot be replayed and is refused).
FamilyLayout loadFamilyLayout(const std::string& path);

}  // namespace isoquad
