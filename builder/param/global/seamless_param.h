#pragma once
// The aligned seamless parameterization of issue 15, item 2: per wedge of the cut mesh
// (cut_graph.h) a point (u, v) minimising
//   sum_f w_f area_f (|grad u - s d1_f|^2 + |grad v - s d2_f|^2)
// (d1, d2 the combed cross field, s the target scale: parameter units per length unit, 1 unit
// = one quad) under hard linear constraints:
//  - across every cut arc, uv(right) = R^k uv(left) + t with the arc's k (the field's
//    matchings, never re-derived) and the caller's integer translation t;
//  - along every iso-line edge (features, boundary, layout arcs), the coordinate the field's
//    d1 or d2 runs along is constant (v along d1, u along d2), on both of its endpoints;
//  - the caller's fixed coordinates (iso-values, gauge).
// Each constraint ties one coordinate to another (with sign and offset) or to a value, so they
// are eliminated exactly by a signed union-find: round a cone the arcs' rotations close on a
// fixed point, which is how the translations place the cones. The reduced system is solved by
// Eigen's SimplicialLDLT (Bommes, Zimmer, Kobbelt 2009, "Mixed-integer quadrangulation",
// without the integer rounding: the integers come from the caller -- the family's arc counts).
// Cones (and boundary corners) must come out at integer points: refused otherwise. Folds
// (uv triangles of non-positive area) are removed by reweighting the triangles round them and
// solving again, a few rounds; the solve with the fewest is kept and its count reported, never
// hidden.
#include <array>
#include <string>
#include <vector>

#include "param/global/cut_graph.h"

namespace isoquad {

using UV = std::array<double, 2>;

// Coordinate `coord` (0 = u, 1 = v) of the wedge of `vertex` in `face` (a face round it) is
// `value`.
struct FixedCoordinate {
  int vertex = -1, face = -1, coord = 0;
  double value = 0;
};

// A soft point: weight * |sum_i bary_i uv(corner i of face) - target|^2 is added to the
// energy (corners in fh_range order from halfedge_handle(face); target in that face's wedges'
// frame). The weight is in the energy's units per squared parameter unit: displacing the point
// by one quad from `target` costs as much as `weight` quads of surface whose map gradient is off
// by its whole length.
struct SoftPoint {
  int face = -1;
  std::array<double, 3> bary{1, 0, 0};
  UV target{0, 0};
  double weight = 0;
};

struct SeamlessInput {
  double scale = 1;  // parameter units per length unit (> 0)
  // Per cut arc (CutGraph::arcs, same order): t of uv(right) = R^k uv(left) + t, in parameter
  // units. Every arc needs one.
  std::vector<std::array<int, 2>> translation;
  // Per edge, 1 = an iso-line (a sharp feature, a layout arc); empty = none. Boundary edges
  // always are.
  std::vector<char> iso_edge;
  std::vector<FixedCoordinate> fixed;
  std::vector<SoftPoint> soft;  // soft point targets (anchors), may be empty
  // Optional, per wedge: a fold-free map that keeps every constraint above (for a layout, its
  // per-patch maps developed). Folds that reweighting leaves are removed by pinning the free
  // coordinates round them to it (SeamlessOptions::max_pin_rounds). Empty: no pinning.
  std::vector<UV> reference;
  // Optional, per face: 1 where the constraints leave no positive area to the face or to the
  // faces it was split into (three corners on one iso-line): its flips are no folds to remove
  // and are not counted in SeamlessReport::flipped / folds.
  std::vector<char> flat_face;
};

struct SeamlessOptions {
  // An iso-line edge is constrained when the field's d1 or d2 runs along it within this angle
  // (radians); others are counted in the report (the field could not follow that corner).
  double iso_alignment_tolerance = 1e-3;
  // Fold removal: each round multiplies the weight of every flipped triangle and of the
  // triangles within `reweight_rings` face rings of it by `reweight_factor` and solves again.
  int max_reweight_rounds = 8;
  double reweight_factor = 2;
  int reweight_rings = 1;
  // Then, with a reference map, up to this many rounds pin the flipped triangles' free
  // coordinates to it, the pinned region grown by one face ring per round.
  int max_pin_rounds = 8;
  // A cone (or boundary corner) coordinate counts as integer within this many parameter units.
  double integer_tolerance = 1e-6;
};

struct SeamlessReport {
  size_t unknowns = 0;          // free coordinates after elimination
  size_t constraints = 0;       // scalar constraint rows eliminated
  size_t iso_edges = 0;         // iso-line edges constrained
  size_t iso_edges_skipped = 0; // iso-line edges no field direction follows (not constrained)
  int pinned = 0;               // coordinates pinned to remove a translational null space (0..2)
  double energy = 0;            // of the final solve, unweighted, soft points aside
  double soft_energy = 0;       // the soft points' term of the final solve
  std::vector<size_t> flipped;  // flipped triangles after each solve (first: before reweighting)
  int rounds = 0;               // reweighting rounds done
  int kept_round = 0;           // the solve returned: the first with the fewest flips
  int pin_rounds = 0;           // rounds that pinned coordinates to the reference map
  size_t pinned_coordinates = 0;  // wedge coordinates pinned to it (counted per wedge)
  size_t folds = 0;             // flipped triangles of the returned map (flat faces aside)
  double max_transition_residual = 0;  // max over cut-edge endpoints of |uv' - (R^k uv + t)|
  double max_iso_residual = 0;  // max over constrained iso-line edges of the coordinate's change
};

struct SeamlessParam {
  std::vector<UV> uv;           // per wedge (CutGraph::wedge_vertex)
  std::vector<UV> cone_uv;      // per CutGraph::cones entry: its first wedge's point
  SeamlessReport report;
};

// The seamless parameterization of `mesh` cut by `cut` (cutThroughCones of `field`). Errors
// name what is wrong: sizes of the inputs, a fixed coordinate not at a corner of its face,
// constraints that contradict each other (the first one found, with where), a cone whose point
// is not an integer one or is not fixed by the constraints, a failed factorization.
Result<SeamlessParam> solveSeamless(const TriMesh& mesh, const CutGraph& cut, const SeamlessInput& input,
                                    const SeamlessOptions& options = {});

// Per face, the uv Jacobian determinant's sign: the number of triangles whose uv image has
// non-positive signed area (counter-clockwise = positive, as the mesh's faces).
size_t countFlipped(const TriMesh& mesh, const CutGraph& cut, const std::vector<UV>& uv,
                    std::vector<char>* flipped = nullptr);

// max over cut-edge endpoints of |uv(right) - (R^k uv(left) + t)|.
double maxTransitionResidual(const TriMesh& mesh, const CutGraph& cut, const std::vector<std::array<int, 2>>& translation,
                             const std::vector<UV>& uv);

}  // namespace isoquad
