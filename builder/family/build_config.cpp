// Parsing family.json.
#include "family/build_config.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

namespace isoquad {

namespace {

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw LayoutError(path + ": cannot open");
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw LayoutError(path + ": not valid JSON: " + e.what());
  }
}

}  // namespace

LayoutRequest readBuildConfig(const std::string& path) {
  nlohmann::json j = readJson(path);
  LayoutRequest r;
  if (!j.is_object()) throw LayoutError(path + ": the config must be a JSON object");
  static const char* known[] = {"sharp_angle_deg", "sharp_band_deg", "dangling_min_length", "match_distance", "corner_turn_deg", "edge_length", "faces", "hub_near", "feature_points", "pants_criterion", "templates", "constructions", "candidates", "note"};
  for (auto it = j.begin(); it != j.end(); ++it)
    if (std::find_if(std::begin(known), std::end(known), [&](const char* k) { return it.key() == k; }) == std::end(known))
      throw LayoutError(path + ": unknown field \"" + it.key() + "\"");
  auto number = [&](const char* key, double lo) {
    const auto& v = j[key];
    if (!v.is_number() || !(v.get<double>() > lo)) throw LayoutError(path + ": \"" + key + "\" must be a number > " + std::to_string(lo));
    return v.get<double>();
  };
  if (j.contains("sharp_angle_deg")) r.options.features.sharp_angle_deg = number("sharp_angle_deg", 0);
  if (j.contains("corner_turn_deg")) r.options.features.corner_turn_deg = number("corner_turn_deg", 0);
  // The feature decision (docs/features.md): 0 is allowed (no band: per edge at the threshold;
  // no length rule).
  auto nonNegative = [&](const char* key) {
    const auto& v = j[key];
    if (!v.is_number() || !(v.get<double>() >= 0)) throw LayoutError(path + ": \"" + key + "\" must be a number >= 0");
    return v.get<double>();
  };
  if (j.contains("sharp_band_deg")) r.options.features.sharp_band_deg = nonNegative("sharp_band_deg");
  if (j.contains("dangling_min_length")) r.options.features.dangling_min_length = nonNegative("dangling_min_length");
  if (j.contains("match_distance")) r.options.features.match_distance = number("match_distance", 0);

  if (j.contains("edge_length")) r.edge_length = number("edge_length", 0);
  if (j.contains("faces")) r.faces = size_t(number("faces", 0));
  if (j.contains("pants_criterion")) {
    const auto& c = j["pants_criterion"];
    if (!c.is_string() || !parseCriterion(c.get<std::string>(), r.options.pants_criterion))
      throw LayoutError(path + ": \"pants_criterion\" must be \"length\", \"balance\", \"curvature\" or \"symmetry\"");
  }
  if (j.contains("hub_near")) {
    const auto& h = j["hub_near"];
    if (!h.is_array() || h.size() != 3 || !h[0].is_number() || !h[1].is_number() || !h[2].is_number())
      throw LayoutError(path + ": \"hub_near\" must be [x, y, z]");
    r.options.hub_near = Vec3(h[0].get<double>(), h[1].get<double>(), h[2].get<double>());
  }
  if (j.contains("feature_points")) {
    const auto& f = j["feature_points"];
    if (!f.is_array()) throw LayoutError(path + ": \"feature_points\" must be a list of [x, y, z]");
    for (size_t i = 0; i < f.size(); ++i) {
      const auto& h = f[i];
      if (!h.is_array() || h.size() != 3 || !h[0].is_number() || !h[1].is_number() || !h[2].is_number())
        throw LayoutError(path + ": \"feature_points\"[" + std::to_string(i) + "] must be [x, y, z]");
      r.options.feature_points.push_back(Vec3(h[0].get<double>(), h[1].get<double>(), h[2].get<double>()));
    }
  }
  // Candidate layouts (candidate_layouts.h): "candidates": false keeps the templates' rules;
  // "constructions" forces one per region, keyed as layout.json's family.candidates names it.
  if (j.contains("candidates")) {
    if (!j["candidates"].is_boolean()) throw LayoutError(path + ": \"candidates\" must be true or false");
    r.candidates = j["candidates"].get<bool>();
  }
  if (j.contains("constructions")) {
    const auto& c = j["constructions"];
    if (!c.is_object()) throw LayoutError(path + ": \"constructions\" must be an object {\"<region>\": \"<construction>\"} (regions as layout.json's family.candidates names them, e.g. \"pant loops 0,1,3\")");
    for (auto it = c.begin(); it != c.end(); ++it) {
      if (!it.value().is_string()) throw LayoutError(path + ": \"constructions\".\"" + it.key() + "\" must be a construction's name");
      r.options.region_constructions[it.key()] = it.value().get<std::string>();
    }
  }
  if (j.contains("templates")) {
    nlohmann::json doc = j["templates"];
    std::string source = path + ": templates";
    if (doc.is_string()) {
      std::filesystem::path p = doc.get<std::string>();
      if (p.is_relative()) p = std::filesystem::path(path).parent_path() / p;
      source = p.string();
      doc = readJson(source);
    }
    auto t = parseTemplates(doc, source);
    if (!t) throw LayoutError(t.error);
    r.options.templates = t.value;
    // A config that gives its templates asks for their schemes: no candidates unless it says so.
    if (!j.contains("candidates")) r.candidates = false;
  }
  return r;
}

}  // namespace isoquad
