#pragma once
// Internal to the general construction: the cut paths' layout arcs made straight in flat
// regions. A region is opened into a disk along shortest edge paths, which zig-zag across a
// coarse triangulation by up to an edge length; as layout arcs those kinks become kinks in the
// sides of the quad patches beside them, and a kink that turns into a patch folds its quads.
// Each half of a cut path (node to midpoint node) is replaced by the straight segment between
// its nodes in the region's plane when that segment stays inside the region, touches no loop
// between its ends, passes through no other node and crosses no other arc. The cut that opened
// the disk is not changed (the cells were chosen on it); only the arcs drawn along it move, by
// at most the zig-zag's width.
#include <memory>
#include <vector>

#include "decompose/general/edge_path_arcs.h"
#include "decompose/general/layout_sink.h"
#include "decompose/general/region_disk.h"

namespace isoquad::general {

// Straightens the halves of every cut path of the flat regions among `disks` (arcs: the cut
// paths and loop pieces with their halves in `sink`); returns how many halves it replaced.
size_t straightenCutPaths(const std::vector<std::unique_ptr<RegionDisk>>& disks, const EdgePathArcs& arcs, LayoutSink& sink);

}  // namespace isoquad::general
