// Corner loops (box faces) and the layouts without pants: O-grid or one-patch disk, one-patch
// torus (decompose_builder.h).
#include "decompose/decompose_builder.h"

#include <algorithm>

namespace isoquad::detail {

// Feature regions with corner loops (templates.h "corner-patch", "corner-nodes"): a disk
// needs templates.disk.corners (4) on its rim, a pant loop none or pant_leg_corners (4), an
// annulus or a loops-n region none (no template places corners there). Returns the error.
Status Builder::cornerRegions(const FeatureRegions& fr) const {
  bool any = false;
  for (const MeshLoop& l : loops_) any = any || isCornerLoop(l);
  for (size_t i = 0; i < fr.regions.size(); ++i) {
    const Region& g = fr.regions[i];
    const std::string& name = out_.regions[i];
    if (g.kind.is(RegionClass::Disk) && g.loops.size() == 1 && (g.loops[0].mesh_loop < 0 || !isCornerLoop(loops_[size_t(g.loops[0].mesh_loop)])))
      return Status::failure(name + ": a disk with 0 corners on its rim inside a larger surface: no template (a one-patch disk needs " +
             std::to_string(opt_.templates.disk.corners) + " corners; the O-grid is for a whole-mesh disk)");
    if (!any) continue;
    for (const RegionLoop& l : g.loops) {
      if (l.mesh_loop < 0) return Status::failure(name + ": a loop follows no boundary, closed sharp curve or face rim");
      const size_t c = loops_[size_t(l.mesh_loop)].corner_points.size();
      const std::string count = std::to_string(c) + " corners on loop " + std::to_string(l.mesh_loop);
      if (g.kind.is(RegionClass::Disk)) {
        if (c != size_t(opt_.templates.disk.corners))
          return Status::failure(name + ": a disk with " + count + ": the one-patch disk template needs " + std::to_string(opt_.templates.disk.corners));
      } else if (g.kind.is(RegionClass::Pant)) {
        if (c != 0 && c != size_t(opt_.templates.corner_loop.pant_leg_corners))
          return Status::failure(name + ": " + count + ": a pant loop with corners needs " + std::to_string(opt_.templates.corner_loop.pant_leg_corners) +
                 " (the four-cuboid's branch square has 4 nodes)");
      } else if (c != 0) {
        return Status::failure(name + ": " + count + ": no template puts corners on the loops of a region of kind " + g.kind.name());
      }
    }
  }
  return Status::success({});
}

// Corner loops (templates.h "corner-nodes"), in loop order: each corner becomes a node (one per
// vertex), each piece of the loop between two corners a sharp arc (a side shared by two faces
// once). Fixed order, so an instance (loops and corners matched) numbers them alike.
void Builder::cornerNodes() {
  for (const MeshLoop& l : loops_) {
    if (!isCornerLoop(l)) continue;
    for (size_t k = 0; k < l.corners.size(); ++k)
      sideArc(loopPiece(l.vertices, l.corners[k], l.corners[(k + 1) % l.corners.size()]), true);
  }
}

// Surfaces without pants (issue 7, item 5): a whole mesh that is one smooth disk gets the
// O-grid (one patch when its rim has corners), a smooth closed torus the one-patch layout.
// Returns no value when the surface is not of such a kind, else the outcome.
std::optional<Status> Builder::directLayout(const FeatureRegions& regions) {
  if (regions.regions.size() != 1) return std::nullopt;
  const Region& g = regions.regions[0];
  auto run = [&](Construction c) -> Status {
    auto r = apply(c, inputFor(regions, g, out_.regions[0], 0));
    return r ? Status::success({}) : Status::failure(r.error);
  };
  if (loops_.empty() && g.kind == RegionKind{RegionClass::Genus, 1, 0}) {
    if (rec_ && rec_->torus_frames.size() != 1) return Status::failure("the reference recorded no torus frame");
    return run(Construction::Torus);
  }
  if (loops_.size() != 1 || loops_[0].sharp || !g.kind.is(RegionClass::Disk)) return std::nullopt;
  if (rec_ && rec_->disk_frames.size() != 1) return Status::failure("the reference recorded no O-grid frame for this disk");
  const bool had_corners = rec_ ? !rec_->disk_frames[0].corners.empty() : !corners_.empty();
  if (had_corners) return run(Construction::DiskCornerPatch);
  if (!corners_.empty())
    return Status::failure("the rim has " + std::to_string(corners_.size()) + " corners, the reference's disk had none (an O-grid)");
  return run(Construction::DiskOGrid);
}

}  // namespace isoquad::detail
