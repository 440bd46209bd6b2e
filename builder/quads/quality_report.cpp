#include "quads/quality_report.h"

#include "quads/quad_topology.h"

#include <nlohmann/json.hpp>

namespace isoquad {

QualityReport makeQualityReport(const QuadMesh& quads, const QuadLayout& layout,
                                const TriMesh* input) {
  QualityReport r;
  r.elements = elementQuality(quads);
  IrregularVertices irr = irregularVertices(quads, layoutBoundaryCorners(layout));
  r.irregular_interior = irr.interior.size();
  r.irregular_boundary = irr.boundary.size();
  for (const auto* list : {&irr.interior, &irr.boundary})
    for (uint32_t v : *list)
      if (v >= layout.nodes.size() || !layout.nodes[v].irregular) ++r.irregular_off_layout_nodes;
  QuadTopology t = analyzeQuadTopology(quads);
  r.conforming = t.conforming();
  r.boundary_edges = t.boundary_edges;
  r.euler = t.euler();
  if (input) r.distance = twoSidedDistance(quads, *input);
  return r;
}

nlohmann::json qualityReportJson(const QualityReport& r) {
  nlohmann::json j = {
      {"quads", r.elements.quads},
      {"triangles", r.elements.triangles},
      {"pure_quad_ratio", r.elements.pure_quad_ratio},
      {"scaled_jacobian", {{"min", r.elements.sj_min}, {"mean", r.elements.sj_mean}}},
      {"inverted_quads", r.elements.inverted},
      {"angle_deviation_deg", {{"max", r.elements.angle_dev_max}, {"mean", r.elements.angle_dev_mean}}},
      {"irregular_vertices",
       {{"interior", r.irregular_interior},
        {"boundary", r.irregular_boundary},
        {"off_layout_nodes", r.irregular_off_layout_nodes}}},
      {"conforming", r.conforming},
      {"boundary_edges", r.boundary_edges},
      {"euler_characteristic", r.euler}};
  if (r.distance) {
    const SurfaceDistance& d = *r.distance;
    j["distance_rel_bbox_diagonal"] = {
        {"max", d.max},
        {"mean", d.mean},
        {"quads_to_input", {{"max", d.quads_to_input_max}, {"mean", d.quads_to_input_mean}}},
        {"input_to_quads", {{"max", d.input_to_quads_max}, {"mean", d.input_to_quads_mean}}},
        {"bbox_diagonal", d.diagonal}};
  }
  return j;
}

}  // namespace isoquad
