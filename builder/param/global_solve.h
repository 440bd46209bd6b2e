#pragma once
// One aligned seamless parameterization of an embedded layout's instance (the mesh with the
// layout curves inserted, one-triangle feature corners split): the cross field, the cut
// through its cones, the integer translations read off the per-patch maps scaled to their
// n x m quads, and solveSeamless. Two modes:
//  - constrained (what --param global's quads are read from): every arc and sharp curve a
//    feature of the field and an iso-line, every node fixed at its integer point;
//  - relaxed (layout embedding optimization, embedding_optimization.h): only sharp curves and
//    the boundary are features and iso-lines; the free arcs are ignored, so the field and the
//    map put the integer grid where they want it. Irregular nodes stay fixed (they are the
//    field's cones); a node on a feature keeps the feature's iso-value and slides along it when
//    allowed; every other node is held near its anchor (its transported or replayed position)
//    by a soft point.
#include <array>
#include <vector>

#include "field/cross_field.h"
#include "param/global/chart_translations.h"
#include "param/global/cut_graph.h"
#include "param/global/seamless_param.h"
#include "param/layout_embedding.h"
#include "param/refine_round_vertices.h"
#include "param/split_feature_corners.h"

namespace isoquad {

struct RelaxedMode {
  std::vector<char> sharp_edge;   // per refined edge: on a sharp curve (a sharp arc or closed sharp loop)
  std::vector<char> node_slides;  // per layout node on a feature: may slide along it (else both coordinates fixed)
  // Per layout node (face -1: none): where it was transported or replayed to, as a refined face
  // and barycentrics in that face's fh_range corner order.
  std::vector<std::pair<int, std::array<double, 3>>> anchor;
  double anchor_weight = 1;       // SoftPoint::weight
};

// Refinement of the triangles round the irregular nodes (the cones) before the field and the
// solve: off by default (`--param global` is the unrefined map; `--param global-refined` sets
// it). Radius and edge length are in quads (the layout's mean quad size), so they mean the same
// on every instance: faces within `refine_radius` quads of a cone are split until their longest
// edge is at most `refine_edge` quads.
struct GlobalSolveOptions {
  bool refine_round_cones = false;
  double refine_radius = 3;   // the first three quads round a cone: where its field turns fastest
  double refine_edge = 0.5;   // at least two triangle edges per quad edge there
  int refine_levels = 3;
};

struct GlobalSolve {
  SplitMesh split;                // the refined mesh with one-triangle feature corners split
  RefineRoundReport refinement;   // the split mesh's triangles refined round the cones
  CrossField field;
  CutGraph cut;
  ChartTranslations charts;       // the per-patch maps developed: each node's integer point per wedge
  std::vector<std::array<int, 2>> translation;
  SeamlessInput input;
  SeamlessParam param;
  std::vector<int> layout_patch;  // per refined face: its layout patch
  std::vector<int> patch_face;    // per refined face: its face in its cut patch
  std::vector<int> node_of_vertex;  // per refined vertex: its layout node, -1 for none
  std::vector<char> node_fixed;   // per layout node: both coordinates fixed in the solve
};

// The parameterization of `E` (counts set); relaxed when `relaxed` is given. Errors name the
// step: a mirrored patch map, a field with singularities the layout lacks, a refused cut,
// charts that do not meet across arcs by quarter turns and integer translations, a node off
// the integer grid, a failed solve.
Result<GlobalSolve> solveGlobal(const EmbeddedLayout& E, const RelaxedMode* relaxed = nullptr,
                                const GlobalSolveOptions& options = {});

// Barycentrics of x in the 3D triangle p (x projected onto its plane; a degenerate triangle
// gives its centroid's).
std::array<double, 3> barycentric3(const std::array<Vec3, 3>& p, const Vec3& x);

// The face of split.mesh holding the point (rf, bary) of the refined mesh, and its barycentrics
// there (fh_range order).
std::pair<int, std::array<double, 3>> splitFacePoint(const GlobalSolve& g, const TriMesh& refined, int rf,
                                                   std::array<double, 3> bary);

}  // namespace isoquad
