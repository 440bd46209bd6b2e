#pragma once
// A genus-g feature region (g >= 1) cut to pants: along its g handle loops (handle_loops.h),
// then the genus-0 remainder with 2g + b boundaries into 2g + b - 2 pants
// (pants_decomposition.h; with 3 boundaries it is one pant and no cycle is added). Chosen on
// the reference, replayed on an instance. The remainder's boundaries are identified across
// instances as (handle loop, side) or as a loop of the region: the two sides of one handle
// loop have the same centroid and length, so the pants replay gets them by id.
#include <vector>

#include "decompose/feature_regions.h"
#include "decompose/handles/handle_loops.h"
#include "decompose/pants/pants_decomposition.h"

namespace isoquad {

// How the reference cut one genus-g region: its handle loops, then the pants decomposition of
// the remainder (boundary ids as in `pants`).
struct HandleRegionRecord {
  std::vector<HandleLoop> loops;   // kind, points, centroid, length (no vertices): what replay matches
  std::vector<Vec3> areas;         // per loop, its vector area run the reference's way (orients an instance's loop)
  std::vector<int> boundary_loop;  // per remainder boundary id: the handle loop it is a side of, or -1
  std::vector<int> boundary_side;  // 0 faces left of the loop, 1 right; for -1 above, the region loop's mesh loop id
  PantsRecord pants;               // no steps when the remainder has 3 boundaries (one pant)
  Vec3 box_lo{0, 0, 0}, box_hi{0, 0, 0};  // the region's bounding box: loops are matched in box coordinates
};

struct GenusCut {
  std::vector<SurfaceCurve> handles;  // closed, on the region's mesh, each run the reference's way
  std::vector<SurfaceCurve> cycles;   // the remainder's pants cycles, on the region's mesh
  HandleRegionRecord record;          // this region's own (on an instance too)
};

// Returns the region `mesh` (its boundary loops `loops`) cut along its handle loops and the
// remainder into pants, choosing (`reference` null) or replaying `reference`; error saying
// which step failed.
Result<GenusCut> cutGenusRegion(const TriMesh& mesh, const std::vector<RegionLoop>& loops, const HandleRegionRecord* reference,
                                PantsCriterion criterion = PantsCriterion::Length);

}  // namespace isoquad
