#pragma once
// The reference's feature-decision notes (mesh/feature_decision.h) as `isoquad layout` and
// `isoquad build` print them: the first few, then how many more (--json lists all).
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace isoquad::cli {

inline void printFeatureNotes(const std::vector<std::string>& notes, size_t shown = 3) {
  for (size_t i = 0; i < std::min(shown, notes.size()); ++i) std::printf("  feature note: %s\n", notes[i].c_str());
  if (notes.size() > shown) std::printf("  feature note: ... and %zu more (--json lists all)\n", notes.size() - shown);
}

}  // namespace isoquad::cli
