#pragma once
// A family's layout file (layout.json): the reference's quad layout with its arc counts
// (layout_json.h format) plus a "family" object holding what replaying it on another
// instance needs: the decomposition record, feature and template options, the edge length.
#include <string>

#include "decompose/decompose.h"
#include "layout/quad_layout.h"

namespace isoquad {

struct FamilyLayout {
  QuadLayout layout;           // the reference's, counts set
  DecompositionRecord record;  // the reference's combinatorial choices
  DecomposeOptions options;    // sharp angle, templates, config hub
  double edge_length = 0;      // the target the counts were chosen for
  std::string reference;       // the reference mesh as given
};

// Writes layout.json; throws LayoutError when the file cannot be written.
void saveFamilyLayout(const FamilyLayout& family, const std::string& path);
// Returns the family layout in `path`; throws LayoutError naming the file and what is wrong
// (a plain isoquad-layout without the "family" object cannot be replayed and is refused).
FamilyLayout loadFamilyLayout(const std::string& path);

}  // namespace isoquad
