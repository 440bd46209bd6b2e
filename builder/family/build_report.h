#pragma once
// The per-instance quality report (design brief, "Quality measures") as JSON and as a table row.
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "family/build_instance.h"

namespace isoquad {

// Returns the instance's report as a JSON object (docs/layout.md, "quality report").
nlohmann::json qualityJson(const InstanceQuads& q);
// Returns the header of the quality table.
std::string qualityTableHeader();
// Returns one row of the quality table.
std::string qualityTableRow(const InstanceQuads& q);

}  // namespace isoquad
