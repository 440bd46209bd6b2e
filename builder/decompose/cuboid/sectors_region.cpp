// The "sectors" template of a loops-n region (loops_sectors.h) as a RegionLayout: radials of
// constant angle round the inner loop's axis, one in each angular gap between the holes; each
// sector is left to the annulus construction as an annulus round its hole.
#include "decompose/constructions.h"

#include <algorithm>

#include "decompose/cuboid/loops_sectors.h"

namespace isoquad {

namespace {

// The reference takes the longest loop as the outer one and the next longest as the inner
// one, the others are the holes; an instance takes the recorded loops and must meet its holes
// in the recorded order. The radials' ends are nodes, the radials arcs.
class Sectors final : public RegionLayout {
 public:
  ConstructionInfo info() const override { return {"sectors", "isoquad: a face with holes as one annulus per hole (docs/layout.md)", true}; }
  Result<RegionPieces> layout(const RegionInput& in) const override {
    using R = Result<RegionPieces>;
    auto notApplicable = [](std::string why) { return R::failure(std::move(why), ErrorCode::NotApplicable); };
    const Region& g = *in.region;
    const std::string& where = in.name;
    const SectorsRecord* rec = in.reference ? &in.reference->region_sectors[in.index] : nullptr;
    std::vector<int> ids;
    for (const RegionLoop& l : g.loops) {
      if (l.mesh_loop < 0 || size_t(l.mesh_loop) >= in.loops->size()) return notApplicable(where + ": a loop follows no boundary or closed sharp curve");
      if (isCornerLoop(in.loop(l.mesh_loop))) return notApplicable(where + ": a loop has corners (no sector template for that)");
      ids.push_back(l.mesh_loop);
    }
    SectorsRecord r;
    if (rec) {
      r = *rec;
    } else {
      std::vector<int> by_length = ids;
      std::sort(by_length.begin(), by_length.end(), [&](int a, int b) { return in.loop(a).length > in.loop(b).length; });
      r.outer = by_length[0], r.inner = by_length[1];
    }
    auto loop = [&](int id) -> const std::vector<int>* {
      for (const RegionLoop& l : g.loops)
        if (l.mesh_loop == id) return &l.vertices;
      return nullptr;
    };
    if (!loop(r.inner) || !loop(r.outer))
      return notApplicable(where + ": not bounded by the reference's inner and outer loops " + std::to_string(r.inner) + ", " + std::to_string(r.outer));
    std::vector<int> hole_ids;
    std::vector<std::vector<int>> holes;
    std::sort(ids.begin(), ids.end());
    for (int id : ids)
      if (id != r.inner && id != r.outer) hole_ids.push_back(id), holes.push_back(*loop(id));
    auto s = sectorRadials(in.patch(), *loop(r.inner), *loop(r.outer), holes, where + ", sectors round " + in.loopName(r.inner));
    if (!s) return notApplicable(s.error);
    std::vector<int> order;
    for (int h : s.value.hole_order) order.push_back(hole_ids[size_t(h)]);
    if (rec && order != rec->holes)
      return notApplicable(where + ": its holes lie round " + in.loopName(r.inner) + " in another order than on the reference");
    r.holes = order;
    RegionPieces out;
    for (size_t k = 0; k < s.value.radials.size(); ++k) {
      const int a = out.node({s.value.inner[k], in.isSharp(r.inner)});
      const int b = out.node({s.value.outer[k], in.isSharp(r.outer)});
      out.arcs.push_back({s.value.radials[k], a, b, false});
    }
    out.sectors = std::move(r);
    return R::success(std::move(out));
  }
};

}  // namespace

const RegionLayout& sectorsLayout() {
  static const Sectors c;
  return c;
}

}  // namespace isoquad
