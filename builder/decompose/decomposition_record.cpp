// The DecompositionRecord as layout.json's "decomposition" object, and back (decompose.h).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "decompose/decompose.h"

namespace isoquad {

nlohmann::json recordToJson(const DecompositionRecord& r) {
  nlohmann::json loops = nlohmann::json::array();
  for (auto& l : r.loops) {
    loops.push_back({{"sharp", l.sharp}, {"centroid", {l.centroid[0], l.centroid[1], l.centroid[2]}}, {"length", l.length}});
    for (auto& c : l.corner_points) loops.back()["corners"].push_back({c[0], c[1], c[2]});  // corner loops only
  }
  nlohmann::json dirs = nlohmann::json::array();
  for (auto& per_loop : r.loop_directions) {
    nlohmann::json d = nlohmann::json::array();
    for (auto& v : per_loop) d.push_back({v[0], v[1], v[2]});
    dirs.push_back(d);
  }
  std::vector<std::string> kinds, pant_schemes, region_schemes;
  for (const RegionKind& k : r.region_kinds) kinds.push_back(k.name());
  for (PantScheme s : r.pant_schemes) pant_schemes.push_back(schemeName(s));
  for (LoopsScheme s : r.region_schemes) region_schemes.push_back(schemeName(s));
  nlohmann::json out{{"loops", loops}, {"pant_hubs", r.pant_hubs}, {"region_kinds", kinds},
                     {"pant_schemes", pant_schemes}, {"loop_node_directions", dirs}};
  nlohmann::json pants = nlohmann::json::array();
  for (auto& p : r.region_pants) pants.push_back(pantsRecordToJson(p));
  out["region_pants"] = pants;
  out["region_schemes"] = region_schemes;
  if (!r.general_regions.empty()) out["general_regions"] = r.general_regions;
  out["region_sectors"] = nlohmann::json::array();
  for (auto& s : r.region_sectors) out["region_sectors"].push_back({{"inner", s.inner}, {"outer", s.outer}, {"holes", s.holes}});
  out["pant_levels"] = r.pant_levels;
  out["pant_corner_fractions"] = r.pant_corner_fractions;
  out["pant_square_curvature"] = r.pant_square_curvature;
  auto vec = [](const Vec3& v) { return nlohmann::json{v[0], v[1], v[2]}; };
  for (auto& h : r.region_handles) {
    nlohmann::json loops = nlohmann::json::array();
    for (size_t k = 0; k < h.loops.size(); ++k) {
      nlohmann::json pts = nlohmann::json::array();
      for (auto& p : h.loops[k].points) pts.push_back(vec(p));
      loops.push_back({{"kind", loopKindName(h.loops[k].kind)}, {"centroid", vec(h.loops[k].centroid)}, {"length", h.loops[k].length},
                       {"area", vec(h.areas[k])}, {"points", pts}});
    }
    out["region_handles"].push_back({{"loops", loops}, {"boundary_loop", h.boundary_loop}, {"boundary_side", h.boundary_side},
                                     {"pants", pantsRecordToJson(h.pants)}, {"box", {vec(h.box_lo), vec(h.box_hi)}}});
  }
  for (auto& t : r.torus_frames)
    out["torus_frames"].push_back({{"base", vec(t.base)}, {"meridian_dir", vec(t.meridian_dir)}, {"longitude_dir", vec(t.longitude_dir)}});
  for (auto& d : r.disk_frames) {
    nlohmann::json corners = nlohmann::json::array();
    for (auto& c : d.corners) corners.push_back(vec(c));
    out["disk_frames"].push_back({{"axis", vec(d.axis)}, {"inner", d.inner}, {"centre_deepest", d.centre_deepest}, {"corners", corners}});
  }
  return out;
}

Result<DecompositionRecord> recordFromJson(const nlohmann::json& j, const std::string& source) {
  using R = Result<DecompositionRecord>;
  DecompositionRecord r;
  try {
    for (auto& l : j.at("loops")) {
      MeshLoop m;
      m.sharp = l.at("sharp").get<bool>();
      auto c = l.at("centroid");
      m.centroid = Vec3(c.at(0).get<double>(), c.at(1).get<double>(), c.at(2).get<double>());
      m.length = l.at("length").get<double>();
      if (l.contains("corners"))
        for (auto& p : l.at("corners")) m.corner_points.push_back(Vec3(p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>()));
      r.loops.push_back(m);
    }
    r.pant_hubs = j.at("pant_hubs").get<std::vector<int>>();
    for (const std::string& name : j.at("region_kinds").get<std::vector<std::string>>()) {
      auto k = RegionKind::parse(name);
      if (!k) throw std::runtime_error("region_kinds: " + k.error);
      r.region_kinds.push_back(k.value);
    }
    // Layout files from before the four-cuboid scheme used hub-ring on every pant.
    for (const std::string& name : j.value("pant_schemes", std::vector<std::string>(r.pant_hubs.size(), "hub-ring"))) {
      const auto s = parseScheme<PantScheme>(name);
      if (!s) return R::failure(source + ": pant scheme '" + name + "' is unknown");
      r.pant_schemes.push_back(*s);
    }
    // Layout files from before feature points: every four-cuboid by the quarter-length rule.
    r.pant_corner_fractions = j.value("pant_corner_fractions", std::vector<std::array<double, 2>>(r.pant_hubs.size(), {0.25, 0.25}));
    // Layout files from before the curvature rule: every smooth hub square at the fixed level.
    r.pant_square_curvature = j.value("pant_square_curvature", std::vector<int>(r.pant_hubs.size(), 0));
    // Missing in layouts written before the loop-node rule: accepted, and a replay that needs
    // the directions stops naming the loop (rerun 'isoquad layout').
    if (j.contains("loop_node_directions")) {
      for (auto& per_loop : j.at("loop_node_directions")) {
        std::vector<Vec3> d;
        for (auto& v : per_loop) {
          Vec3 x(v.at(0).get<double>(), v.at(1).get<double>(), v.at(2).get<double>());
          if (!(std::abs(x.norm() - 1.0) < 1e-6)) throw std::runtime_error("loop_node_directions: not a unit vector");
          d.push_back(x);
        }
        r.loop_directions.push_back(std::move(d));
      }
      if (r.loop_directions.size() != r.loops.size()) throw std::runtime_error("loop_node_directions: not one list per loop");
    }
    if (j.contains("disk_frames"))  // absent in layouts of surfaces with no O-grid disk
      for (auto& d : j.at("disk_frames")) {
        auto a = d.at("axis");
        r.disk_frames.push_back({Vec3(a.at(0).get<double>(), a.at(1).get<double>(), a.at(2).get<double>()), d.at("inner").get<double>(),
                                 d.at("centre_deepest").get<bool>(), {}});
        for (auto& c : d.at("corners"))
          r.disk_frames.back().corners.push_back(Vec3(c.at(0).get<double>(), c.at(1).get<double>(), c.at(2).get<double>()));
      }
    auto vec = [](const nlohmann::json& a) { return Vec3(a.at(0).get<double>(), a.at(1).get<double>(), a.at(2).get<double>()); };
    if (j.contains("torus_frames"))  // absent unless the surface is a torus
      for (auto& t : j.at("torus_frames"))
        r.torus_frames.push_back({vec(t.at("base")), vec(t.at("meridian_dir")), vec(t.at("longitude_dir"))});
  } catch (const std::exception& e) {
    return R::failure(source + ": bad \"decomposition\" record: " + e.what());
  }
  try {
    r.pant_levels = j.value("pant_levels", std::vector<double>{});
    r.general_regions = j.value("general_regions", std::vector<std::string>{});
  } catch (const std::exception& e) {
    return R::failure(source + ": bad \"decomposition\" record: pant_levels / general_regions: " + e.what());
  }
  for (double l : r.pant_levels)
    if (!(l >= 0 && l < 1)) return R::failure(source + ": pant level " + std::to_string(l) + " is not in [0, 1)");
  size_t cycles = 0, handles = 0;  // loop ids L.. name the cycles; L + C.. the second sides of handle loops
  if (j.contains("region_pants")) {
    if (!j.at("region_pants").is_array()) return R::failure(source + ": bad \"decomposition\" record: region_pants is not a list");
    for (auto& p : j.at("region_pants")) {
      auto pr = pantsRecordFromJson(p, source + " (region_pants " + std::to_string(r.region_pants.size()) + ")");
      if (!pr) return R::failure(pr.error);
      cycles += pr.value.steps.size();
      r.region_pants.push_back(std::move(pr.value));
    }
  }
  // Absent in layouts written before genus-g regions were cut along handle loops: accepted,
  // and a replay that meets such a region stops saying so (rerun 'isoquad layout').
  if (j.contains("region_handles")) {
    const std::string where = source + ": bad \"decomposition\" record: region_handles";
    if (!j.at("region_handles").is_array()) return R::failure(where + " is not a list");
    for (auto& h : j.at("region_handles")) {
      HandleRegionRecord hr;
      nlohmann::json pants_json;
      const std::string at = where + " " + std::to_string(r.region_handles.size());
      try {
        auto vec = [](const nlohmann::json& a) { return Vec3(a.at(0).get<double>(), a.at(1).get<double>(), a.at(2).get<double>()); };
        for (auto& l : h.at("loops")) {
          HandleLoop loop;
          const std::string kind = l.at("kind").get<std::string>();
          loop.kind = kind == "handle" ? LoopKind::Handle : kind == "tunnel" ? LoopKind::Tunnel : LoopKind::Unknown;
          if (kind != loopKindName(loop.kind)) throw std::runtime_error("loop kind '" + kind + "' is unknown");
          loop.centroid = vec(l.at("centroid"));
          loop.length = l.at("length").get<double>();
          for (auto& p : l.at("points")) loop.points.push_back(vec(p));
          if (loop.points.size() < 3) throw std::runtime_error("a handle loop with fewer than 3 points");
          hr.areas.push_back(vec(l.at("area")));
          hr.loops.push_back(std::move(loop));
        }
        hr.boundary_loop = h.at("boundary_loop").get<std::vector<int>>();
        hr.boundary_side = h.at("boundary_side").get<std::vector<int>>();
        pants_json = h.at("pants");
        hr.box_lo = vec(h.at("box").at(0)), hr.box_hi = vec(h.at("box").at(1));
        for (int a = 0; a < 3; ++a)
          if (!(hr.box_hi[a] >= hr.box_lo[a])) throw std::runtime_error("box: its upper corner is below its lower one");
      } catch (const std::exception& e) {
        return R::failure(at + ": " + e.what());
      }
      auto pr = pantsRecordFromJson(pants_json, at);
      if (!pr) return R::failure(pr.error);
      hr.pants = std::move(pr.value);
      const size_t b = hr.boundary_loop.size();
      if (hr.boundary_side.size() != b || hr.pants.centroids.size() != b)
        return R::failure(at + ": boundary_loop, boundary_side and the pants record disagree on the number of boundaries");
      for (size_t k = 0; k < b; ++k)
        if (hr.boundary_loop[k] >= int(hr.loops.size()) || (hr.boundary_loop[k] >= 0 && hr.boundary_side[k] != 0 && hr.boundary_side[k] != 1))
          return R::failure(at + ": boundary " + std::to_string(k) + " names no side of a handle loop");
      cycles += hr.loops.size() + hr.pants.steps.size();
      handles += hr.loops.size();
      r.region_handles.push_back(std::move(hr));
    }
  }
  // Absent in layouts written before the sectors scheme: every loops-n region was cut into pants.
  try {
    for (const std::string& name : j.value("region_schemes", std::vector<std::string>(r.region_pants.size(), "pants"))) {
      const auto s = parseScheme<LoopsScheme>(name);
      if (!s) return R::failure(source + ": loops-n scheme '" + name + "' is unknown");
      r.region_schemes.push_back(*s);
    }
    if (j.contains("region_sectors"))
      for (auto& s : j.at("region_sectors"))
        r.region_sectors.push_back({s.at("inner").get<int>(), s.at("outer").get<int>(), s.at("holes").get<std::vector<int>>()});
  } catch (const std::exception& e) {
    return R::failure(source + ": bad \"decomposition\" record: region_schemes / region_sectors: " + e.what());
  }
  const auto sector_regions = size_t(std::count(r.region_schemes.begin(), r.region_schemes.end(), LoopsScheme::Sectors));
  if (sector_regions != r.region_sectors.size() || r.region_schemes.size() - sector_regions != r.region_pants.size())
    return R::failure(source + ": region_schemes names " + std::to_string(sector_regions) + " sector and " +
                      std::to_string(r.region_schemes.size() - sector_regions) + " pants regions, the record has " +
                      std::to_string(r.region_sectors.size()) + " and " + std::to_string(r.region_pants.size()));
  for (auto& s : r.region_sectors) {
    std::vector<int> ids = s.holes;
    ids.push_back(s.inner), ids.push_back(s.outer);
    for (int id : ids)
      if (id < 0 || size_t(id) >= r.loops.size()) return R::failure(source + ": a sectors record names loop " + std::to_string(id) + ", not a mesh loop");
  }
  if (r.pant_schemes.size() != r.pant_hubs.size()) return R::failure(source + ": pant_schemes and pant_hubs differ in length");
  if (r.pant_corner_fractions.size() != r.pant_hubs.size())
    return R::failure(source + ": pant_corner_fractions and pant_hubs differ in length");
  if (r.pant_square_curvature.size() != r.pant_hubs.size())
    return R::failure(source + ": pant_square_curvature and pant_hubs differ in length");
  for (int c : r.pant_square_curvature)
    if (c != 0 && c != 1) return R::failure(source + ": pant_square_curvature: each 0 or 1");
  for (auto& f : r.pant_corner_fractions)
    if (!(f[0] > 0 && f[1] > 0 && f[0] + f[1] < 1)) return R::failure(source + ": pant_corner_fractions: each in (0, 1), their sum below 1");
  for (int h : r.pant_hubs)
    if (h < 0 || size_t(h) >= r.loops.size() + cycles + (handles ? cycles : 0))
      return R::failure(source + ": pant hub " + std::to_string(h) + " names no loop or pants cycle");
  return R::success(std::move(r));
}

}  // namespace isoquad
