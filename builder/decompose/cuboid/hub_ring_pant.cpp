// The pant's "hub-ring" scheme (templates.h) as a RegionLayout: four hub nodes and the ring
// splitting the pant into two annuli (pant_ring.h); a sharp hub is split into sharp arcs at them.
#include "decompose/constructions.h"

#include "decompose/cuboid/pant_ring.h"

namespace isoquad {

namespace {

class HubRingPant final : public RegionLayout {
 public:
  ConstructionInfo info() const override { return {"hub-ring", "isoquad: a pant as two annuli (docs/layout.md)", true}; }
  Result<RegionPieces> layout(const RegionInput& in) const override {
    using R = Result<RegionPieces>;
    const RegionLoop* hl = nullptr;
    std::vector<const RegionLoop*> others;
    for (auto& l : in.region->loops) {
      if (l.mesh_loop == in.hub) hl = &l;
      else others.push_back(&l);
    }
    std::sort(others.begin(), others.end(), [](auto a, auto b) { return a->mesh_loop < b->mesh_loop; });
    auto ring = hubRing(in.patch(), hl->vertices, others[0]->vertices, others[1]->vertices, in.options->templates.pant.ring_level);
    if (!ring) return R::failure(in.name + ": " + ring.error);
    RegionPieces out;
    out.pant = PantChoice{in.hub, PantScheme::HubRing, {0.25, 0.25}, 0, std::nullopt};
    const bool sharp = in.isSharp(in.hub);
    for (int i = 0; i < 4; ++i) out.node({ring.value.nodes[size_t(i)], sharp});
    out.arcs.push_back({ring.value.ring, 1, 3, false});
    if (sharp) out.split_sharp_loop = in.hub;
    return R::success(std::move(out));
  }
};

}  // namespace

const RegionLayout& hubRingPantLayout() {
  static const HubRingPant c;
  return c;
}

}  // namespace isoquad
