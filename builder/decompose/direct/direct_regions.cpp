// Surfaces laid out without pants (isoquad's direct layouts, disk_layout.h, torus_layout.h) as
// RegionLayouts: a whole-mesh smooth disk (O-grid), a whole-mesh disk with 4 rim corners (one
// patch), a smooth closed torus (one patch). Each is the whole mesh, so its pieces lie on the input.
#include "decompose/constructions.h"

#include "decompose/direct/disk_layout.h"
#include "decompose/direct/torus_layout.h"

namespace isoquad {

namespace {

using OpenMesh::VertexHandle;
using R = Result<RegionPieces>;

// The reference's frame of the one disk (replay), or none.
std::optional<DiskFrame> recordedDisk(const RegionInput& in) {
  if (!in.reference) return std::nullopt;
  return in.reference->disk_frames[0];
}

class DiskOGrid final : public RegionLayout {
 public:
  ConstructionInfo info() const override { return {"O-grid disk", "isoquad: direct layouts (disk_layout.h)", true}; }
  R layout(const RegionInput& in) const override {
    const Region& g = *in.region;
    auto grid = oGridLayout(in.patch(), g.loops[0].vertices, recordedDisk(in));
    if (!grid) return R::failure("O-grid: " + grid.error);
    RegionPieces out;
    out.disk = grid.value.frame;
    for (int k = 0; k < 4; ++k) out.node({grid.value.rim[size_t(k)], false});
    for (int k = 0; k < 4; ++k) out.node({grid.value.inner[size_t(k)], false});
    for (int k = 0; k < 4; ++k) {
      out.arcs.push_back({grid.value.sides[size_t(k)], 4 + k, 4 + (k + 1) % 4, false});
      out.arcs.push_back({grid.value.spokes[size_t(k)], 4 + k, k, false});
    }
    return R::success(std::move(out));
  }
};

// One patch, the rim split at its 4 corners into its sides (boundary arcs), the corners
// recorded as its frame.
class DiskCornerPatch final : public RegionLayout {
 public:
  ConstructionInfo info() const override { return {"one-patch disk", "isoquad: direct layouts (disk_layout.h)", true}; }
  R layout(const RegionInput& in) const override {
    const std::vector<int>& loop = in.loop(0).vertices;
    auto frame = recordedDisk(in);
    auto c = rimCorners(*in.input, loop, *in.input_corners, frame ? frame->corners : std::vector<Vec3>{});
    if (!c) return R::failure("one-patch disk: " + c.error);
    RegionPieces out;
    DiskFrame f;
    for (int k = 0; k < 4; ++k) {
      PieceNode n;
      n.corner_vertex = c.value[size_t(k)];
      out.node(n);
      f.corners.push_back(in.input->point(VertexHandle(c.value[size_t(k)])));
    }
    out.disk = f;
    for (int k = 0; k < 4; ++k) {
      PieceArc a;
      a.from = k, a.to = (k + 1) % 4;
      a.side = loopPiece(loop, c.value[size_t(k)], c.value[size_t((k + 1) % 4)]);
      out.arcs.push_back(std::move(a));
    }
    return R::success(std::move(out));
  }
};

// The torus is the whole mesh (no loop was cut): its layout is computed on the input itself.
class Torus final : public RegionLayout {
 public:
  ConstructionInfo info() const override { return {"one-patch torus", "isoquad: direct layouts (torus_layout.h)", true}; }
  R layout(const RegionInput& in) const override {
    std::optional<TorusFrame> frame;
    if (in.reference) frame = in.reference->torus_frames[0];
    auto t = torusLayout(*in.input, frame);
    if (!t) return R::failure("torus layout: " + t.error);
    RegionPieces out;
    out.torus = t.value.frame;
    PieceNode base;
    base.point = t.value.base, base.on_input = true;
    out.node(base);
    for (const SurfaceCurve* c : {&t.value.meridian, &t.value.longitude}) {
      PieceArc a{*c, 0, 0, false};
      a.on_input = true;
      out.arcs.push_back(std::move(a));
    }
    return R::success(std::move(out));
  }
};

}  // namespace

const RegionLayout& diskOGridLayout() {
  static const DiskOGrid c;
  return c;
}
const RegionLayout& diskCornerPatchLayout() {
  static const DiskCornerPatch c;
  return c;
}
const RegionLayout& torusLayoutConstruction() {
  static const Torus c;
  return c;
}

}  // namespace isoquad
