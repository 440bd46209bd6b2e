// Quality report formatting.
#include "family/build_report.h"

#include "family/build_family.h"
#include "util/resource_usage.h"

#include <cstdio>

#include <nlohmann/json.hpp>

namespace isoquad {

nlohmann::json qualityJson(const InstanceQuads& q) {
  nlohmann::json j = {{"mesh", q.name},
          {"input_triangles", q.input_triangles},
          {"vertices", q.quads.positions.size()},
          {"quads", q.quality.quads},
          {"triangles", q.quality.triangles},
          {"pure_quad_ratio", q.quality.pure_quad_ratio},
          {"irregular_vertices", q.irregular.interior.size() + q.irregular.boundary.size()},
          {"irregular_nodes", q.irregular_nodes},
          {"scaled_jacobian_min", q.quality.sj_min},
          {"scaled_jacobian_mean", q.quality.sj_mean},
          {"inverted", q.quality.inverted},
          {"angle_deviation_max_deg", q.quality.angle_dev_max},
          {"angle_deviation_mean_deg", q.quality.angle_dev_mean},
          {"distance_max_rel", q.distance.max},
          {"distance_mean_rel", q.distance.mean},
          {"bbox_diagonal", q.distance.diagonal},
          {"flipped_map_triangles", q.flipped},
          {"seconds", q.seconds},
          {"transfer", q.transfer}};
  j["param"] = q.param;
  if (globalParam(q.param)) j["global_param"] = {{"folds", q.param_folds}, {"cones", q.param_cones}, {"pinned", q.param_pinned}, {"faces", q.param_faces}, {"seconds", q.param_seconds}};
  if (q.param == "global-opt") {
    nlohmann::json h = nlohmann::json::array();
    for (const EmbeddingIteration& s : q.embedding.history)
      h.push_back({{"relaxed_energy", s.relaxed_energy}, {"energy", s.energy}, {"anchor_energy", s.anchor_energy},
                   {"relaxed_folds", s.relaxed_folds}, {"folds", s.folds}, {"moved_nodes", s.moved_nodes},
                   {"retraced_arcs", s.retraced_arcs}, {"max_shift_quads", s.max_shift}, {"kept", s.kept}, {"note", s.note}});
    j["embedding_optimization"] = {{"initial_energy", q.embedding.initial_energy}, {"final_energy", q.embedding.final_energy},
                                   {"iterations", q.embedding.iterations}, {"moves", q.embedding.moves},
                                   {"max_anchor_distance_quads", q.embedding.max_anchor_distance},
                                   {"seconds", q.embedding.seconds}, {"history", h}};
  }
  if (q.transfer == "transport")
    j["transport"] = {{"regions", q.transport.regions},
                      {"flipped", q.transport.flipped},
                      {"loop_rotation_turns", q.transport.loop_rotation},
                      {"ring_turn_turns", q.transport.ring_turn},
                      {"map_energy", q.transport.energy},
                      {"relax_iterations", q.transport.relax_iterations},
                      {"arcs_faired", q.transport.faired},
                      {"arcs_put_back", q.transport.unfaired},
                      {"arcs_moved", q.transport.moved},
                      {"seconds", q.transport.seconds}};
  return j;
}

std::string qualityTableHeader() {
  return "mesh                           quads  pure  irreg(nodes)  SJ min  SJ mean  ang.dev max/mean  dist max %  mean %   time s";
}

std::string qualityTableRow(const InstanceQuads& q) {
  char b[320];
  std::snprintf(b, sizeof b, "%-28s %7zu %5.3f  %5zu (%3zu)   %6.3f  %6.3f   %6.1f / %5.2f   %8.4f  %7.4f  %6.2f",
                q.name.c_str(), q.quality.quads, q.quality.pure_quad_ratio,
                q.irregular.interior.size() + q.irregular.boundary.size(), q.irregular_nodes, q.quality.sj_min,
                q.quality.sj_mean, q.quality.angle_dev_max, q.quality.angle_dev_mean, 100 * q.distance.max,
                100 * q.distance.mean, q.seconds);
  return b;
}

nlohmann::json buildReportJson(const FamilyBuild& b, const std::string& source) {
  nlohmann::json instances = nlohmann::json::array();
  for (const auto& in : b.instances)
    instances.push_back(in.error.empty() ? qualityJson(in.quads) : nlohmann::json{{"mesh", in.mesh}, {"error", in.error}});
  nlohmann::json stages = nlohmann::json::array();
  for (const auto& s : b.stages) stages.push_back({{"stage", s.stage}, {"seconds", s.seconds}});
  return {{"format", "isoquad-build-report"},
          {"version", 1},
          {"source", source},
          {"reference", b.table.instances.empty() ? "" : b.table.instances[b.reference].mesh_cell},
          {"regions", b.regions},
          {"transfer", b.layout.transfer},
          {"transfer_note", b.layout.transfer_note},
          {"edge_length", b.layout.edge_length},
          {"threads", b.threads},
          {"layout",
           {{"nodes", b.layout.layout.nodes.size()},
            {"arcs", b.layout.layout.arcs.size()},
            {"patches", b.layout.layout.patches.size()}}},
          {"instances", instances},
          {"stages", stages},
          {"peak_memory_bytes", peakResidentBytes()}};
}

}  // namespace isoquad
