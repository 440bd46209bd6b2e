// The pants decomposition's record as JSON (layout.json) and the criterion names.
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "decompose/pants/pants_decomposition.h"

namespace isoquad {

nlohmann::json pantsRecordToJson(const PantsRecord& r) {
  nlohmann::json j{{"criterion", criterionName(r.criterion)}, {"boundaries", nlohmann::json::array()},
                   {"steps", nlohmann::json::array()}};
  for (size_t k = 0; k < r.centroids.size(); ++k)
    j["boundaries"].push_back({{"centroid", {r.centroids[k][0], r.centroids[k][1], r.centroids[k][2]}},
                               {"length", r.lengths[k]}});
  for (const PantsStep& s : r.steps) j["steps"].push_back({s.a, s.b, s.cycle, s.forced ? 1 : 0});
  return j;
}

Result<PantsRecord> pantsRecordFromJson(const nlohmann::json& j, const std::string& source) {
  using R = Result<PantsRecord>;
  PantsRecord r;
  try {
    if (!parseCriterion(j.at("criterion").get<std::string>(), r.criterion))
      return R::failure(source + ": unknown pants criterion " + j.at("criterion").dump());
    for (const auto& b : j.at("boundaries")) {
      const auto& c = b.at("centroid");
      r.centroids.push_back(Vec3(c.at(0).get<double>(), c.at(1).get<double>(), c.at(2).get<double>()));
      r.lengths.push_back(b.at("length").get<double>());
    }
    for (const auto& s : j.at("steps"))
      r.steps.push_back({s.at(0).get<int>(), s.at(1).get<int>(), s.at(2).get<int>(), s.size() > 3 && s.at(3).get<int>() != 0});
  } catch (const std::exception& e) {
    return R::failure(source + ": bad pants record: " + e.what());
  }
  // Each step pairs two boundaries alive at that point and creates the next id.
  const int n = int(r.centroids.size());
  if (n < 3 || r.steps.size() != size_t(n - 3))
    return R::failure(source + ": pants record has " + std::to_string(r.steps.size()) + " steps for " +
                      std::to_string(n) + " boundaries (needs n - 3)");
  std::set<int> alive;
  for (int k = 0; k < n; ++k) alive.insert(k);
  for (size_t k = 0; k < r.steps.size(); ++k) {
    const PantsStep& s = r.steps[k];
    if (s.a == s.b || !alive.count(s.a) || !alive.count(s.b) || s.cycle != n + int(k))
      return R::failure(source + ": pants record step " + std::to_string(k + 1) + " {" + std::to_string(s.a) + "," +
                        std::to_string(s.b) + "}->" + std::to_string(s.cycle) + " does not follow the earlier steps");
    alive.erase(s.a);
    alive.erase(s.b);
    alive.insert(s.cycle);
  }
  return R::success(std::move(r));
}

std::string criterionName(PantsCriterion c) {
  switch (c) {
    case PantsCriterion::Length: return "length";
    case PantsCriterion::Balance: return "balance";
    case PantsCriterion::Curvature: return "curvature";
    case PantsCriterion::Symmetry: return "symmetry";
  }
  return "length";
}

bool parseCriterion(const std::string& name, PantsCriterion& out) {
  if (name == "length") out = PantsCriterion::Length;
  else if (name == "balance") out = PantsCriterion::Balance;
  else if (name == "curvature") out = PantsCriterion::Curvature;
  else if (name == "symmetry") out = PantsCriterion::Symmetry;
  else return false;
  return true;
}

}  // namespace isoquad
