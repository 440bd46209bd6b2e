#pragma once
// One instance from surface to quads: the reference's layout chosen (layoutReference) or
// replayed (meshInstance), embedded, checked, given the family's counts, mapped patch by
// patch and extracted; with the quality report the design brief lists.
#include <optional>
#include <string>
#include <vector>

#include "family/replay_layout.h"
#include "mesh/read_mesh.h"
#include "mesh/tri_mesh.h"
#include "param/embedding_optimization.h"
#include "quads/quad_mesh.h"
#include "quads/quality.h"
#include "quads/surface_distance.h"

namespace isoquad {

struct LayoutRequest {
  DecomposeOptions options;
  std::optional<double> edge_length;  // absolute; default: 1% of the bounding-box diagonal
  std::optional<size_t> faces;        // target quad count instead of an edge length
  std::string transfer = "replay";     // how instances get the layout (replay_layout.h)
  std::string map_strain = "l2";       // transport: how its maps measure strain (FamilyLayout::map_strain)
  std::string loop_turn = "position";  // transport: how corner-free loops turn (FamilyLayout::loop_turn)
  // Which construction lays out the reference: "templates" (decompose.h), "general"
  // (decompose/general/general_layout.h, needs the transport) or "auto" (the templates and
  // the general construction for the whole mesh, the better trial mesh kept; family/candidate_layouts.h).
  std::string layout = "templates";
  // Candidate layouts: where several constructions apply to a region, each is meshed on the
  // reference and the best kept (family/candidate_layouts.h); false: the templates' rules.
  bool candidates = true;
  std::string param = "patch-maps";    // how instances are mapped (FamilyLayout::param)
  ComponentChoice component;           // of a mesh with several components, the one meshed
};

struct InstanceQuads {
  std::string name;
  QuadMesh quads;
  QuadLayout layout;                  // this instance's layout (counts from the reference)
  ElementQuality quality;
  IrregularVertices irregular;
  SurfaceDistance distance;
  size_t input_triangles = 0, flipped = 0, irregular_nodes = 0;
  std::string transfer;               // "transport" or "replay": how this instance got the layout
  TransportReport transport;          // the maps, when transported
  double seconds = 0;                 // decomposition to quads, without reading the file
  std::string param = "patch-maps";  // how the patches were mapped (FamilyLayout::param)
  size_t param_folds = 0;             // global: flipped triangles of the seamless parameterization
  size_t param_cones = 0;             // global: the cut's cones (irregular nodes and corners)
  size_t param_pinned = 0;            // global: coordinates pinned to the per-patch maps to remove folds
  size_t param_faces = 0;             // global: triangles parameterized (layout inserted, corners split, refined)
  double param_seconds = 0;           // global: field + cut + solve + locators
  EmbeddingReport embedding;          // "global": the layout embedding optimization
};

// Returns `path` read and checked as a triangle mesh (self-intersections not checked; CAD files
// triangulated as `read.cad` says, carrying their B-Rep tags), of several components the one
// `component` chooses; throws MeshError naming the file when it cannot be read or is not a valid
// manifold mesh of one component.
TriMesh readInstanceMesh(const std::string& path, const ComponentChoice& component = {}, const ReadOptions& read = {});
// Returns the family layout chosen on the reference mesh; throws LayoutError prefixed by `name`.
FamilyLayout layoutReference(TriMesh& mesh, const LayoutRequest& request, const std::string& name,
                             std::vector<std::string>* regions = nullptr);
// Returns the quads of one instance given the family's layout (transported or replayed, as
// family.transfer says); throws LayoutError naming `name` when its layout graph differs from
// the reference's or any step fails. `distance` off skips the
// (costly) two-sided distance.
// `embedded`, when given, receives the instance's layout as soon as it is embedded (also when a
// later step fails: the layout of a folding instance can be looked at), or its bare curves
// (nodes and arc polylines, no patches) when the embedding itself fails.
InstanceQuads meshInstance(TriMesh& mesh, const FamilyLayout& family, const std::string& name, bool distance = true,
                           QuadLayout* embedded = nullptr);

}  // namespace isoquad
