#pragma once
// The family config file (--config family.json, docs/layout.md): user overrides of the
// automatic choices. Fields, all optional: "sharp_angle_deg", "sharp_band_deg",
// "dangling_min_length", "match_distance" (the feature decision, docs/features.md), "corner_turn_deg",
// "edge_length", "faces", "hub_near" [x, y, z] (the pant hub is the loop nearest this point),
// "templates" (a template file path, relative to the config, or an inline template object).
#include <string>

#include "family/build_instance.h"

namespace isoquad {

// Returns the layout request the config describes; throws LayoutError naming the file and field.
LayoutRequest readBuildConfig(const std::string& path);

}  // namespace isoquad
