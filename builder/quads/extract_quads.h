#pragma once
// Conforming quad mesh of a quad layout with subdivision counts (design brief, decision 5).
// Each patch becomes an n_u x n_v tensor grid (n_u = count of its bottom/top arcs, n_v of its
// right/left arcs); grid vertex (i, j) of patch p is the patch map at (i/n_u, j/n_v).
// Vertices on arcs come from the arc polyline sampled by arc length, and are shared by the
// patches on both sides, so the mesh is watertight except along boundary arcs.
//
// Numbering (the same for every instance of a family, so connectivity is identical):
// vertices: node n is vertex n; then each arc's interior points in arc order, from `from` to
// `to`; then each patch's interior grid points, patch order, row-major (j outer, i inner).
// quads: patch order, row-major, corners (i,j) (i+1,j) (i+1,j+1) (i,j+1), counter-clockwise
// like the patch; quad_patch holds the patch index.
#include "layout/quad_layout.h"
#include "quads/quad_mesh.h"

#include <functional>
#include <vector>

namespace isoquad {

// A patch's inverse square map: (u, v) in [0,1]^2 -> surface point, corner k of the patch at
// (0,0), (1,0), (1,1), (0,1) for k = 0..3.
using PatchMap = std::function<Vec3(double u, double v)>;

struct ExtractOptions {
  // Patch maps must hit the patch corners within this distance (relative to the layout's
  // bounding-box diagonal): a map given for the wrong patch or rotated is an error.
  double corner_tolerance = 1e-4;
  // Arc interior points from the patch map of the first patch with that arc on a side (at the
  // side's grid parameter) instead of by arc length along the polyline: for maps that place
  // the points along the arcs themselves, one map for all patches (a seamless global
  // parameterization, whose integer points on an arc agree from both sides).
  bool arc_points_from_maps = false;
};

// The quad mesh of the layout; throws LayoutError naming the patch when the layout is invalid
// (counts included), a map is missing, misplaced or returns a non-finite point.
QuadMesh extractQuads(const QuadLayout& layout, const std::vector<PatchMap>& maps,
                      const ExtractOptions& options = {});

// Vertex indices of patch p's grid, (n_u + 1) * (n_v + 1) of them, row-major: entry
// j * (n_u + 1) + i is grid vertex (i, j). Needs a valid layout with counts.
std::vector<uint32_t> patchGridVertices(const QuadLayout& layout, int patch);

// Number of vertices extractQuads produces for the layout's counts.
size_t extractedVertexCount(const QuadLayout& layout);

}  // namespace isoquad
