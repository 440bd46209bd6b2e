#pragma once
// One interface for every construction that lays out a feature region (the paper's cuboid
// decomposition templates, isoquad's direct layouts and region splits): what a construction
// is given (RegionInput: the region, its loops and corners, the nodes already on its loops,
// the options and, on an instance, the reference's record) and what it returns
// (RegionPieces: new nodes and arcs on the region, the cycles that split it further, and its
// choices for the record) or a named error. The builder (decompose_builder.h) picks the
// construction from the region's kind and the template's scheme through regionLayout(), and
// is the only code that turns pieces into layout nodes and arcs.
//
// A construction that is not `replayable` runs on the reference only: the builder then stores
// its layout for the transport (docs/layout.md, "Transport"), which carries it to every
// instance, instead of re-running it there.
#include <array>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "decompose/decompose.h"
#include "decompose/feature_regions.h"

namespace isoquad {

enum class Construction {
  FourCuboidPant,   // the paper's 4-cuboid pant, hub a loop (pant_four_cuboid.h)
  CutPant,          // the 4-cuboid on a pant cut out of a loops-n or genus region, hub chosen by room
  HubRingPant,      // hub nodes and a ring splitting a pant into two annuli (pant_ring.h)
  CornerHubGrid,    // a pant whose hub is a 4-corner loop: the corner grid (pant_corner_hub.h)
  CornerHubCuboid,  // the same, as the 4-cuboid with the loop's corners as hub square
  Sectors,          // a loops-n region split into one annulus per hole (loops_sectors.h)
  PantsCut,         // a loops-n region cut into pants (pants_decomposition.h)
  GenusCut,         // a genus-g region cut along handle loops, the rest into pants (genus_cut.h)
  DiskOGrid,        // a whole-mesh smooth disk: the O-grid (disk_layout.h)
  DiskCornerPatch,  // a whole-mesh disk with 4 rim corners: one patch
  Torus,            // a whole-mesh smooth closed torus: one patch (torus_layout.h)
  AnnulusArcs,      // arcs across an annulus between its loops' nodes (annulus_arcs.h, loop_nodes.h)
  FaceSplit,        // a 4-corner face whose sides carry a neighbour's nodes, split between them
  Count
};

struct ConstructionInfo {
  const char* name;     // as in messages and docs
  const char* section;  // the paper's section (or isoquad's doc) it implements
  bool replayable;      // false: reference only, instances get its layout by the transport
};

// What a construction sees. Everything is read-only; mesh loop ids >= loops.size() name pants
// cycles (decompose.h, DecompositionRecord).
struct RegionInput {
  const TriMesh* input = nullptr;              // the whole mesh
  const FeatureRegions* regions = nullptr;     // the mesh cut into regions
  const Region* region = nullptr;              // this region; its mesh is patch()
  std::string name;                            // the region as messages name it
  const std::vector<MeshLoop>* loops = nullptr;
  const DecomposeOptions* options = nullptr;
  const DecompositionRecord* reference = nullptr;  // on an instance: the reference's record
  size_t index = 0;  // its rank among the regions of its construction (the record's slot)
  int first_new_node = 0;  // the id the first new node will get (messages name nodes by id)
  const std::vector<int>* input_corners = nullptr;  // the input's feature-graph corners (vertices)
  // Per region loop, the layout nodes already on it: (node id, patch vertex), in loop order.
  std::vector<std::vector<std::pair<int, int>>> loop_nodes;
  std::set<int> corner_nodes;  // ids of the nodes at feature-graph corners
  // Pants: the hub loop the builder chose (-1: the construction chooses among hub_candidates),
  // and the config's feature points nearest to it (reference only).
  int hub = -1;
  std::vector<int> hub_candidates;
  std::vector<Vec3> feature_points;
  std::optional<double> recorded_level;  // CutPant on an instance: the reference's hub-square level
  const std::set<int>* square_cycles = nullptr;  // CutPant: cycles already some pant's hub square

  const TriMesh& patch() const { return regions->cut.patches[size_t(region->patch)].mesh; }
  const MeshLoop& loop(int id) const { return (*loops)[size_t(id)]; }
  bool isSharp(int id) const { return id >= 0 && size_t(id) < loops->size() && loop(id).sharp; }
  // "loop 3 (sharp curve)", "loop 0 (boundary)", "a loop of layout arcs" (-1).
  std::string loopName(int id) const;
};

// A node of the pieces: a new point on the region's patch (or on the input, `on_input`), the
// node at an input corner vertex (made once, shared), or a node that already exists.
struct PieceNode {
  SurfacePoint point;
  bool sharp = false;
  bool on_input = false;
  int corner_vertex = -1;  // >= 0: the node at this input vertex
  int existing = -1;       // >= 0: this layout node
};

struct PieceArc {
  SurfaceCurve curve;  // on the region's patch, or on the input (`on_input`)
  int from = -1, to = -1;  // indices into RegionPieces::nodes
  bool sharp = false;
  bool on_input = false;
  // A side of a corner loop between two corners (input vertices, in loop order): made once
  // even when two regions both name it.
  std::vector<int> side;
};

// What the reference chose for one pant, as the record keeps it.
struct PantChoice {
  int hub = -1;
  PantScheme scheme = PantScheme::FourCuboid;
  std::array<double, 2> corner_fractions{0.25, 0.25};
  int square_curvature = 0;
  std::optional<double> level;  // CutPant: the hub square's level (DecompositionRecord::pant_levels)
};

struct RegionPieces {
  std::vector<PieceNode> nodes;
  std::vector<PieceArc> arcs;
  // A sharp hub loop split into sharp arcs at nodes 0-3 (hub-ring), or -1.
  int split_sharp_loop = -1;
  // Closed curves on the patch that cut the region further (pants cycles; `handle`: a handle
  // loop, whose two sides get two loop ids).
  std::vector<SurfaceCurve> cycles;
  std::vector<char> cycle_handle;
  // The choices made, for the record (on an instance: the replayed ones).
  std::optional<PantChoice> pant;
  std::vector<std::pair<int, std::vector<Vec3>>> loop_directions;  // loop id, node directions
  std::optional<SectorsRecord> sectors;
  std::optional<PantsRecord> pants;
  std::optional<HandleRegionRecord> handles;
  std::optional<DiskFrame> disk;
  std::optional<TorusFrame> torus;

  int node(PieceNode n) { nodes.push_back(std::move(n)); return int(nodes.size()) - 1; }
};

class RegionLayout {
 public:
  virtual ~RegionLayout() = default;
  virtual ConstructionInfo info() const = 0;
  // Returns the region's pieces, or an error naming the region (ErrorCode::NotApplicable when
  // the region is outside what this construction handles: the builder may try another).
  virtual Result<RegionPieces> layout(const RegionInput& in) const = 0;
};

// The construction registered for `c` (one instance per construction, stateless).
const RegionLayout& regionLayout(Construction c);

}  // namespace isoquad
