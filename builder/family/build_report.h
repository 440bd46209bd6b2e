#pragma once
// The per-instance quality report (design brief, "Quality measures") as JSON and as a table row,
// and the whole build's report that `isoquad build` leaves in its quads folder.
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "family/build_instance.h"

namespace isoquad {

struct FamilyBuild;

// Returns the instance's report as a JSON object (docs/layout.md, "quality report").
nlohmann::json qualityJson(const InstanceQuads& q);
// Returns the header of the quality table.
std::string qualityTableHeader();
// Returns one row of the quality table.
std::string qualityTableRow(const InstanceQuads& q);

// Returns the build report (docs/report.md, "build_report.json"): {"format":
// "isoquad-build-report", "version": 1, "source", "reference", "regions", "transfer",
// "transfer_note", "edge_length", "threads", "layout" {nodes, arcs, patches}, "instances"
// [qualityJson, or {"mesh", "error"} for a failed one], "stages" [{"stage", "seconds"}],
// "peak_memory_bytes"}.
nlohmann::json buildReportJson(const FamilyBuild& build, const std::string& source);
// The name of that file in the quads folder.
inline const char* kBuildReportFile = "build_report.json";

}  // namespace isoquad
