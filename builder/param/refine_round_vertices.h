#pragma once
// Local refinement of the parameterization's triangles round given vertices (the layout's
// irregular nodes: the cones). A piecewise-linear map on coarse input triangles bends its grid
// lines only at triangle edges, so a few triangles round a cone, where the field turns fastest,
// make the grid lines kink within the first quads round it; finer triangles there let the map
// follow the field. Red-green: faces near a seed are split 1-to-4 at their edge midpoints, a
// face with two or more split edges too, a face with one is bisected, so the mesh stays
// conforming. A midpoint of an edge of the piecewise-linear input surface lies on it, so every
// new vertex (and every quad vertex read off the finer map) is on the input surface; the
// per-face charts are linear and carry over exactly; the halves of a feature edge are features.
#include <vector>

#include "param/split_feature_corners.h"

namespace isoquad {

struct RefineRoundOptions {
  // Faces with a corner within `radius` (length units, straight-line distance) of a seed are
  // refined while their longest edge exceeds `max_edge` (length units), at most `max_levels`
  // times.
  double radius = 0;
  double max_edge = 0;
  int max_levels = 3;
};

struct RefineRoundReport {
  int levels = 0;
  size_t faces_before = 0, faces_after = 0;
};

// Refines `S` in place: its vertices keep their indices (new ones appended, not centroids),
// every new face keeps its parent's face_origin.
RefineRoundReport refineRoundVertices(SplitMesh& S, const std::vector<int>& seeds, const RefineRoundOptions& options);

}  // namespace isoquad
