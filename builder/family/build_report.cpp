// Quality report formatting.
#include "family/build_report.h"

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
  if (q.transfer == "transport")
    j["transport"] = {{"regions", q.transport.regions},
                      {"flipped", q.transport.flipped},
                      {"loop_rotation_turns", q.transport.loop_rotation},
                      {"map_energy", q.transport.energy},
                      {"relax_iterations", q.transport.relax_iterations},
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

}  // namespace isoquad
