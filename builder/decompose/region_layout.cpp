// The registry of region-layout constructions (region_layout.h): one table, indexed by Construction.
#include "decompose/region_layout.h"

#include "decompose/constructions.h"

namespace isoquad {

const RegionLayout& regionLayout(Construction c) {
  using Get = const RegionLayout& (*)();
  static const Get table[] = {fourCuboidPantLayout, cutPantLayout,    hubRingPantLayout, cornerHubGridLayout, cornerHubCuboidLayout,
                              sectorsLayout,        pantsCutLayout,   genusCutLayout,    diskOGridLayout,     diskCornerPatchLayout,
                              torusLayoutConstruction, annulusArcsLayout, faceSplitLayout};
  static_assert(sizeof(table) / sizeof(table[0]) == size_t(Construction::Count), "one construction per enum value");
  return table[size_t(c)]();
}

std::string RegionInput::loopName(int id) const {
  if (id < 0) return "a loop of layout arcs";
  return "loop " + std::to_string(id) + (loop(id).sharp ? " (sharp curve)" : " (boundary)");
}

}  // namespace isoquad
