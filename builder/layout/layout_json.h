#pragma once
// The quad layout as JSON: {"format": "isoquad-layout", "version": 1, "nodes": [...],
// "arcs": [...], "patches": [...]}. Doubles are written with round-trip precision, so a layout
// read back is identical. Fields -- node: "p" [x,y,z], "valence", "sharp", "boundary",
// "irregular", optional "face" + "bary" [3]; arc: "from", "to", "count", "sharp", "boundary",
// "polyline" [[x,y,z], ...]; patch: "id", "sides" [{"arc", "forward"} x 4] (bottom, right,
// top, left), optional "faces".
#include "layout/quad_layout.h"

#include <nlohmann/json_fwd.hpp>
#include <string>

namespace isoquad {

// The layout as a JSON document.
nlohmann::json layoutToJson(const QuadLayout& layout);

// The layout a JSON document describes; throws LayoutError naming `source` and the field.
QuadLayout layoutFromJson(const nlohmann::json& doc, const std::string& source);

// Writes the layout to a JSON file; throws LayoutError when the file cannot be written.
void saveLayoutJson(const QuadLayout& layout, const std::string& path);

// Reads a layout JSON file; throws LayoutError naming the file and what is wrong. Only the
// format is checked here: run checkLayout for the structure.
QuadLayout loadLayoutJson(const std::string& path);

}  // namespace isoquad
