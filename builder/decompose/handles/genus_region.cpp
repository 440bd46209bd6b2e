// A genus-g region (g >= 1) cut along its g handle loops, the genus-0 remainder into pants
// (genus_cut.h), as a RegionLayout: only cycles, each handle loop once (its two sides get two
// loop ids from the builder).
#include "decompose/constructions.h"

#include "decompose/handles/genus_cut.h"

namespace isoquad {

namespace {

class GenusCutLayout final : public RegionLayout {
 public:
  ConstructionInfo info() const override { return {"genus cut", "isoquad: handle loops, then Pants decomposition (builder/decompose/README.md)", true}; }
  Result<RegionPieces> layout(const RegionInput& in) const override {
    using R = Result<RegionPieces>;
    auto r = cutGenusRegion(in.patch(), in.region->loops, in.reference ? &in.reference->region_handles[in.index] : nullptr,
                            in.options->pants_criterion);
    if (!r) return R::failure(in.name + ": " + r.error);
    RegionPieces out;
    for (auto& c : r.value.handles) out.cycles.push_back(std::move(c)), out.cycle_handle.push_back(1);
    for (auto& c : r.value.cycles) out.cycles.push_back(std::move(c)), out.cycle_handle.push_back(0);
    out.handles = std::move(r.value.record);
    return R::success(std::move(out));
  }
};

}  // namespace

const RegionLayout& genusCutLayout() {
  static const GenusCutLayout c;
  return c;
}

}  // namespace isoquad
