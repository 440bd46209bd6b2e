#pragma once
// Internal to the general construction: a region's disk cut into cells (triangles and
// quadrilaterals) between its loop nodes (cell_triangulation.h) and each cell subdivided at its
// centre: the chords and hub spokes split at their midpoints, the centre joined to the
// midpoint of each of the cell's sides (the loop pieces' and cut paths' midpoints are shared with the neighbouring
// region). All drawn straight in the disk, so they are curves inside the region that meet only
// at their nodes.
#include <string>

#include "decompose/general/edge_path_arcs.h"
#include "decompose/general/region_disk.h"

namespace isoquad::general {

struct RegionCells {
  size_t cells = 0;
  bool hub = false;
  double worst_sin = 0;  // the worst cell corner's sine (-1: 180 degrees or more)
};

// Adds the region's chords, centres and spokes to `sink`; error naming `where` when its
// polygon has fewer than three nodes, a side is no arc of `arcs`, or a segment leaves the disk.
// `score_patches`: cells are also scored by the corners their subdivision makes
// (GeneralLayoutOptions::score_patch_corners).
Result<RegionCells> subdivideRegion(const RegionDisk& d, const EdgePathArcs& arcs, LayoutSink& sink, const std::string& where,
                                    bool score_patches = false);

}  // namespace isoquad::general
