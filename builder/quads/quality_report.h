#pragma once
// The per-instance quality report the builder prints and stores (design brief, "Quality
// measures"): element quality, irregular vertices compared with the layout's irregular nodes,
// conformity, and the two-sided distance to the input triangulation.
#include "layout/quad_layout.h"
#include "mesh/tri_mesh.h"
#include "quads/quad_mesh.h"
#include "quads/quality.h"
#include "quads/surface_distance.h"

#include <nlohmann/json_fwd.hpp>
#include <optional>

namespace isoquad {

struct QualityReport {
  ElementQuality elements;
  size_t irregular_interior = 0, irregular_boundary = 0;
  // Irregular vertices that are not an irregular layout node (vertex n = node n): should be
  // 0 for a mesh from extractQuads.
  size_t irregular_off_layout_nodes = 0;
  bool conforming = false;      // no non-manifold, misoriented or degenerate face
  size_t boundary_edges = 0;
  long euler = 0;               // V - E + F of the quad mesh
  std::optional<SurfaceDistance> distance;  // when the input mesh was given
};

// The report for a mesh extracted from `layout`; `input` (may be null) adds the distance.
QualityReport makeQualityReport(const QuadMesh& quads, const QuadLayout& layout,
                                const TriMesh* input);

// The report as JSON (distances relative to the input's bounding-box diagonal).
nlohmann::json qualityReportJson(const QualityReport& report);

}  // namespace isoquad
