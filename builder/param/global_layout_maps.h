#pragma once
// The layout's patch maps read off one aligned seamless parameterization of the whole
// instance (issue 15, items 2 and 4; `--param global`) instead of one MVC map per patch.
//
// On the mesh with the layout curves inserted (EmbeddedLayout::cut.refined: every node a
// vertex, every arc an edge path): a cross field with every arc and sharp curve as a feature
// and every patch corner a one-quarter sector (so the nodes' indices are the layout's,
// (4 - valence)/4 inside), the cut through its cones, the integer translations read off the
// per-patch maps scaled to their n x m quads, the nodes fixed at those maps' integer points
// and the arcs iso-lines; then solveSeamless. Patch p's map (u, v) -> surface is the preimage
// of (u n, v m) in the global parameterization brought into p's frame, found by point
// location in p's triangles: the quads are extracted by extractQuads from these maps, so the
// connectivity is the per-patch extraction's by construction.
#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "field/cross_field.h"
#include "param/global/seamless_param.h"
#include "param/global_solve.h"
#include "param/layout_embedding.h"

namespace isoquad {

struct GlobalLayoutReport {
  size_t faces = 0;              // triangles parameterized (the refined mesh, feature corners split)
  size_t cones = 0, cut_arcs = 0;
  size_t field_unexpected = 0;   // singularities the field has that the layout does not
  SeamlessReport seamless;       // folds, reweighting rounds, residuals
  size_t folds = 0;              // flipped triangles of the global map, ears aside
  size_t ears = 0;               // flipped triangles with all corners on one arc: zero area in any such map
  double frame_mismatch = 0;     // max over patch vertices of the disagreement of its copies (parameter units)
  double seconds = 0;            // field + cut + translations + solve + locators
};

struct GlobalLayoutMaps {
  std::shared_ptr<const EmbeddedLayout> embedded;
  std::vector<std::array<int, 2>> size;            // per layout patch: n (side 0's count), m (side 1's)
  // Per layout patch: its triangles (the refined mesh's, feature corners split) and their
  // locator, drawn at the global map in the patch's frame, [0, n] x [0, m].
  std::vector<TriMesh> patch_mesh;
  std::vector<std::unique_ptr<UvLocator>> locators;
  GlobalLayoutReport report;
  std::shared_ptr<const GlobalSolve> solve;        // the parameterization the maps are read from

  // Patch p's map (u, v) in [0,1]^2 -> surface point; throws LayoutError outside the patch.
  // It points into this object, which must outlive it.
  std::function<Vec3(double, double)> patchMap(int p) const;
};

// The global maps of `embedded`, whose layout must have its counts. Errors name the step: a
// mirrored patch map, a field or cut refused, per-patch maps that do not meet across arcs by
// quarter turns and integer translations, a node off the integer grid, a failed solve.
Result<std::shared_ptr<GlobalLayoutMaps>> globalLayoutMaps(std::shared_ptr<const EmbeddedLayout> embedded,
                                                           const GlobalSolveOptions& options = {});

}  // namespace isoquad
