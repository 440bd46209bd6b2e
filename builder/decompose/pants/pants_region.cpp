// A loops-n region cut into pants ("Pants decomposition", Algorithms 1-3; pants_decomposition.h)
// as a RegionLayout: no nodes or arcs, only the cycles (relaxed off the holes, pants_relax.h)
// that cut the region into pants; the builder lays out each pant by itself.
#include "decompose/constructions.h"

#include "decompose/pants/pants_relax.h"

namespace isoquad {

namespace {

class PantsCut final : public RegionLayout {
 public:
  ConstructionInfo info() const override { return {"pants", "Pants decomposition", true}; }
  Result<RegionPieces> layout(const RegionInput& in) const override {
    using R = Result<RegionPieces>;
    const TriMesh& rm = in.patch();
    auto pd = in.reference ? replayPants(rm, in.reference->region_pants[in.index], in.name)
                           : decomposePants(rm, in.options->pants_criterion);
    if (!pd) return R::failure(in.name + ": pants decomposition: " + pd.error);
    auto relaxed = relaxPantsCycles(rm, pd.value);
    if (!relaxed) return R::failure(in.name + ": pants cycles off the holes: " + relaxed.error);
    RegionPieces out;
    out.cycles = std::move(relaxed.value.cycles);
    out.cycle_handle.assign(out.cycles.size(), 0);
    out.pants = std::move(pd.value.record);
    return R::success(std::move(out));
  }
};

}  // namespace

const RegionLayout& pantsCutLayout() {
  static const PantsCut c;
  return c;
}

}  // namespace isoquad
