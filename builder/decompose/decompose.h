#pragma once
// The layout curves of a whole mesh (design brief, decision 7): feature regions from the
// closed sharp curves, a template per region class (templates.h), feature points (nodes) and
// arcs on the surface. The combinatorial choices are made once on the reference and kept in a
// DecompositionRecord; replaying it on an instance matches the instance's loops to the
// reference's and makes the same choices, so the layout graphs agree (checked downstream).
//
// Scope: surfaces whose feature regions are pants, annuli and genus-0 regions with more loops
// ("loops-n": split into one sector per hole between an inner and an outer loop,
// loops_sectors.h, or cut into pants by pants_decomposition.h) or of genus g >= 1 (cut along
// handle loops, handle_loops.h, then into pants) bounded
// by boundary loops and closed sharp curves (the T-shape family, smooth pants, smooth genus g),
// and surfaces without pants laid out directly: a smooth disk (O-grid; one patch when its rim
// has 4 corners; disk_layout.h) and a smooth closed torus (one patch, torus_layout.h). Corner
// loops (box faces, loops.h): 4-corner disk regions are one patch, a pant's 4-corner loop is
// its hub (pant_corner_hub.h); other corner counts and other region classes stop with an
// error saying so.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "decompose/direct/disk_layout.h"
#include "decompose/handles/genus_cut.h"
#include "decompose/loops.h"
#include "decompose/direct/torus_layout.h"
#include "decompose/pants/pants_decomposition.h"
#include "decompose/templates.h"
#include "mesh/sharp_features.h"
#include "decompose/region_kind.h"
#include "decompose/schemes.h"
#include "util/result.h"
#include "surface/surface_point.h"

namespace isoquad {

// Thresholds of the four-cuboid on a pant cut out of a loops-n or genus region (CutPant,
// region_layout.h), each with its geometric meaning.
struct CutPantOptions {
  // A cuboid whose corners come closer to each other or to a leg's loop than this fraction of
  // the pant's bounding-box diagonal leaves a branch no room: that hub and level are refused.
  double min_room = 1e-3;
  // Hub-square levels tried below the template's (f3 from 0 on the hub to 1 on the legs): each
  // the previous times level_step, while above smallest_level (a square that close to the hub
  // loop is the loop itself).
  double level_step = 0.25;
  double smallest_level = 1e-6;
};

// Thresholds of the annulus arcs (AnnulusArcs, region_layout.h), each with its geometric meaning.
struct AnnulusOptions {
  // A loop vertex where the region's angle is below this (degrees) is a corner: its arc first
  // runs along the wedge's bisector (the discrete gradient there follows the triangulation).
  double corner_wedge_deg = 150.0;
  // How far that straight run goes, in local edge lengths, before the arc descends the gradient.
  double bisector_run_edges = 2.0;
  // Gradient arcs landing closer together than this fraction of the far loop's mean node
  // spacing (its length / node count) are crowded: the far nodes go straight across instead.
  double crowded_landing = 0.25;
};

struct DecomposeOptions {
  FeatureOptions features;
  Templates templates = builtinTemplates();
  std::optional<Vec3> hub_near;  // config: the pant hub is the loop whose centroid is nearest
  // Config (the paper's set C, user-picked): world points near which a four-cuboid pant's hub
  // square gets its corners. Each belongs to the mesh loop nearest to it; the pant whose hub it
  // is takes 4 or none (FourCuboidOptions::corner_points). Reference only: the record keeps
  // the fractions they gave.
  std::vector<Vec3> feature_points;
  // Config: how the reference's pants decompositions (loops-n regions, genus remainders) rank
  // their cycles (pants_decomposition.h); recorded, so instances replay its choices.
  PantsCriterion pants_criterion = PantsCriterion::Length;
  CutPantOptions cut_pant;
  AnnulusOptions annulus;
  // Reference only: per region key (RegionChoice::key), the construction it takes instead of
  // the template's (a family config's forced choice, or a candidate being tried); a key that
  // names no region with that construction among its choices is an error.
  std::map<std::string, std::string> region_constructions;
};

// A region where more than one construction applies (on the reference): the choices the
// builder had and the one it took. Candidate layouts (family/candidate_layouts.h) try each.
struct RegionChoice {
  std::string key;     // the region's kind and sorted mesh loop ids: "pant loops 0,1,3"
  std::string region;  // the region as messages name it (describeRegions)
  std::vector<std::string> constructions;  // the schemes that apply, the template's first
  std::string taken;   // the one used (the template's, its fallback, or the forced one)
  bool forced = false; // taken from DecomposeOptions::region_constructions
};

// A loops-n region split into sectors (loops_sectors.h): its inner and outer loop (ids) and
// its holes in angular order round the inner loop (radial k runs after holes[k]).
struct SectorsRecord {
  int inner = -1, outer = -1;
  std::vector<int> holes;
};

// What the reference decided: its loops (kind, centroid, length; no vertices), the pants
// decomposition of each loops-n region and, per pant in order, the id of its hub loop; plus
// the region kinds, to compare instances. Loop ids: the mesh loops 0..L-1, then the C cycles
// (the pants decompositions' in region order, then per genus region its handle loops and its
// remainder's pants cycles) as L + k; the faces right of handle loop k (the loop's second
// side, handle_sides.h) are loop L + C + k.
struct DecompositionRecord {
  std::vector<MeshLoop> loops;
  std::vector<int> pant_hubs;
  std::vector<RegionKind> region_kinds;  // sorted by name
  std::vector<PantScheme> pant_schemes;  // per pant region, the template scheme used (replayed as is)
  // Per pant (as pant_hubs), the four-cuboid's corner fractions (FourCuboidOptions): 1/4, 1/4
  // unless feature points moved them (and for the other schemes). Older layouts: all 1/4.
  std::vector<std::array<double, 2>> pant_corner_fractions;
  // Per pant (as pant_hubs): 1 if its smooth hub's junction square came from curvature
  // (curvature_level.h), 0 for the fixed level, a sharp hub and other schemes. Older layouts: all 0.
  std::vector<int> pant_square_curvature;
  // Per loop id, the world directions (loop_nodes.h) of the nodes the loop-node rule placed on
  // it, in node order; empty for loops whose nodes come from elsewhere.
  std::vector<std::vector<Vec3>> loop_directions;
  std::vector<DiskFrame> disk_frames;  // per O-grid disk (disk_layout.h), in region order
  std::vector<TorusFrame> torus_frames;  // the one-patch torus (torus_layout.h), if any
  // Per pant cut out of a loops-n region (in pant order), the level of its hub square's
  // iso-curve (smooth hub; 0 for a sharp hub); other pants use the template's level.
  std::vector<double> pant_levels;
  // Per loops-n feature region (ordered by their sorted loop ids), its scheme: sectors or
  // pants (layouts written before sectors: all pants).
  std::vector<LoopsScheme> region_schemes;
  // Per loops-n region laid out as sectors, in that order.
  std::vector<SectorsRecord> region_sectors;
  // Per loops-n region cut into pants, in that order, its pants decomposition.
  std::vector<PantsRecord> region_pants;
  // Per genus-g region (g >= 1, not the one-patch torus), ordered by sorted loop ids.
  std::vector<HandleRegionRecord> region_handles;
  // The regions (describeRegions lines) laid out by the general construction
  // (decompose/general/general_layout.h): such a layout is carried by the transport only, and
  // decomposeReplay refuses it naming the first.
  std::vector<std::string> general_regions;
};

struct CurveArc {
  SurfaceCurve curve;  // on the input mesh, from node `from` to node `to`
  int from = -1, to = -1;
  bool sharp = false;
};

struct LayoutCurves {
  std::vector<SurfacePoint> nodes;  // on the input mesh
  std::vector<char> node_sharp;
  std::vector<CurveArc> arcs;                // interior arcs (the cut curves); boundary arcs follow from the cut
  std::vector<SurfaceCurve> closed_sharp;    // sharp loops cut whole (no hub pieces)
  std::vector<std::string> regions;          // describeRegions of the feature regions
  std::vector<std::string> feature_notes;    // the feature decision's notes (sharp_features.h)
  DecompositionRecord record;
};

// Returns the layout curves of the reference mesh, choosing every combinatorial option.
// `choices`, when given, receives the regions where several constructions apply, in the order
// they were laid out: also when the layout fails (those met before the failure).
Result<LayoutCurves> decomposeReference(TriMesh& mesh, const DecomposeOptions& options,
                                        std::vector<RegionChoice>* choices = nullptr);
// Returns the layout curves of an instance, replaying `record`; error when its feature graph
// or regions differ from the reference's.
Result<LayoutCurves> decomposeReplay(TriMesh& mesh, const DecomposeOptions& options, const DecompositionRecord& record);

// Returns the record as JSON / read from JSON (error naming `source` and the field).
nlohmann::json recordToJson(const DecompositionRecord& r);
Result<DecompositionRecord> recordFromJson(const nlohmann::json& j, const std::string& source);

}  // namespace isoquad
