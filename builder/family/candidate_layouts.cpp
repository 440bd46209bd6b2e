// Candidate layouts of the reference, scored by trial meshes (candidate_layouts.h).
#include "family/candidate_layouts.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "decompose/general/general_layout.h"

namespace isoquad {

bool betterTrial(const CandidateScore& a, const CandidateScore& b) {
  if (a.ok() != b.ok()) return a.ok();
  if (!a.ok()) return false;
  if (std::abs(a.sj_min - b.sj_min) >= kScaledJacobianTie) return a.sj_min > b.sj_min;
  return a.sj_mean > b.sj_mean;
}

namespace {

using Clock = std::chrono::steady_clock;

// A layout (made by `make`) and its trial mesh, scored as `construction`.
struct Trial {
  Result<LayoutCurves> curves;
  std::shared_ptr<EmbeddedLayout> embedded;
  CandidateScore score;
  bool meshed = false;  // a trial was made (scored or failed)
};

template <class Make>
Trial runTrial(const TriMesh& mesh, const std::string& construction, const TrialSizing& sizing, Make make) {
  const auto t0 = Clock::now();
  Trial t;
  t.score.construction = construction;
  t.score.meshed = true;
  t.curves = make();
  if (!t.curves) {
    t.score.failure = t.curves.error;
  } else if (auto m = trialMesh(mesh, t.curves.value, sizing); !m) {
    t.score.failure = m.error;
  } else {
    t.embedded = m.value.embedded;
    t.score.sj_min = m.value.quality.sj_min, t.score.sj_mean = m.value.quality.sj_mean;
    t.score.quads = m.value.quality.quads, t.score.irregular_nodes = m.value.irregular_nodes;
    t.score.angle_dev_max = m.value.quality.angle_dev_max, t.score.angle_dev_mean = m.value.quality.angle_dev_mean;
  }
  t.score.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return t;
}

// One layout tried: per met region the construction it took, and its trial.
struct Tried {
  std::vector<std::string> pick;
  CandidateScore score;
};

// Per region, per construction: the best trial in which the region took it; where none was
// scored, the failure of the one whose other regions were at `base`, else the first failure.
std::vector<RegionCandidates> aggregate(const std::vector<RegionChoice>& met, const std::vector<Tried>& tried,
                                        const std::vector<std::string>& base, const std::vector<std::string>& chosen) {
  std::vector<RegionCandidates> out;
  for (size_t i = 0; i < met.size(); ++i) {
    const RegionChoice& c = met[i];
    RegionCandidates r{c.key, c.region, {}, chosen[i], c.forced ? "forced" : "scored"};
    for (const std::string& name : c.forced ? std::vector<std::string>{c.taken} : c.constructions) {
      const CandidateScore* best = nullptr;
      const CandidateScore* failed = nullptr;
      for (const Tried& t : tried) {
        if (t.pick[i] != name) continue;
        if (t.score.ok()) {
          if (!best || betterTrial(t.score, *best)) best = &t.score;
          continue;
        }
        bool others_at_base = true;
        for (size_t j = 0; j < met.size(); ++j) others_at_base = others_at_base && (j == i || t.pick[j] == base[j]);
        if (!failed || others_at_base) failed = &t.score;
      }
      CandidateScore s = best ? *best : failed ? *failed : CandidateScore{};
      s.construction = name;
      if (!best && !failed) s.failure = "not tried";
      r.candidates.push_back(std::move(s));
    }
    out.push_back(std::move(r));
  }
  return out;
}

// The templates' layout with each region's construction chosen (the header's rule): every
// combination when there are at most kExhaustiveTrials and the template's layout exists, else
// one region at a time. `kept` receives the kept layout's trial when one was made.
ChosenLayout templateLayouts(TriMesh& mesh, const DecomposeOptions& options, const CandidateRequest& request, Trial* kept) {
  ChosenLayout out;
  std::vector<RegionChoice> met;
  const auto t0 = Clock::now();
  out.curves = decomposeReference(mesh, options, &met);
  if (!request.score || met.empty()) {
    for (const RegionChoice& c : met) {
      RegionCandidates r{c.key, c.region, {}, c.taken, c.forced ? "forced" : "rule"};
      r.candidates.emplace_back().construction = c.taken;
      out.regions.push_back(std::move(r));
    }
    return out;
  }
  const double layout_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  std::vector<std::string> base;
  for (const RegionChoice& c : met) base.push_back(c.taken);
  Trial best = runTrial(mesh, "", request.sizing, [&] { return std::move(out.curves); });
  best.score.seconds += layout_seconds;
  std::vector<Tried> tried = {{base, best.score}};
  std::vector<std::string> chosen = base;
  // The layout with `pick` forced on the met regions; kept when better. `m` receives the
  // regions it met (they may be more than `met` when the template's layout failed early).
  auto attempt = [&](const std::vector<std::string>& pick, std::vector<RegionChoice>* m) {
    DecomposeOptions o = options;
    for (size_t j = 0; j < met.size(); ++j) o.region_constructions[met[j].key] = pick[j];
    Trial t = runTrial(mesh, "", request.sizing, [&] { return decomposeReference(mesh, o, m); });
    tried.push_back({pick, t.score});
    if (!betterTrial(t.score, best.score)) return false;
    best = std::move(t), chosen = pick;
    return true;
  };
  size_t combinations = 1;
  for (const RegionChoice& c : met) combinations = c.forced ? combinations : std::min(combinations * c.constructions.size(), kExhaustiveTrials + 1);
  if (best.score.ok() && combinations <= kExhaustiveTrials) {
    std::vector<size_t> digit(met.size(), 0);  // an odometer over the regions' constructions
    for (;;) {
      std::vector<std::string> pick;
      for (size_t j = 0; j < met.size(); ++j) pick.push_back(met[j].forced ? met[j].taken : met[j].constructions[digit[j]]);
      if (pick != base) attempt(pick, nullptr);
      size_t j = 0;
      while (j < met.size() && (met[j].forced || ++digit[j] == met[j].constructions.size())) digit[j++] = 0;
      if (j == met.size()) break;
    }
  } else {
    for (size_t i = 0; i < met.size(); ++i) {
      if (met[i].forced) continue;
      const std::vector<std::string> alternatives = met[i].constructions;  // a copy: met grows below
      for (const std::string& alt : alternatives) {
        if (alt == chosen[i]) continue;
        std::vector<std::string> pick = chosen;
        pick[i] = alt;
        std::vector<RegionChoice> m;
        if (!attempt(pick, &m)) continue;
        for (const RegionChoice& n : m) {  // regions the layout reached only now (the template's failed before them)
          bool known = false;
          for (const RegionChoice& k : met) known = known || k.key == n.key;
          if (known) continue;
          met.push_back(n), base.push_back(n.taken), chosen.push_back(n.taken);
          for (Tried& t : tried) t.pick.push_back(&t == &tried.back() ? n.taken : "");
        }
      }
    }
  }
  out.regions = aggregate(met, tried, base, chosen);
  out.curves = std::move(best.curves);
  out.embedded = best.embedded;
  best.meshed = true;
  if (kept) *kept = std::move(best);
  return out;
}

// The general construction; straight chords in flat regions are the better layout, the
// circle chart's the safer one (convex cells): when the first does not embed, the second.
Result<LayoutCurves> generalCurves(TriMesh& mesh, const DecomposeOptions& options, bool transport) {
  auto curves = generalLayout(mesh, options);
  if (curves && !embedLayout(mesh, curves.value)) {
    GeneralLayoutOptions chart;
    chart.planar_chords = false;
    if (auto c = generalLayout(mesh, options, chart); c && embedLayout(mesh, c.value)) curves = std::move(c);
  }
  if (curves && !transport)
    return Result<LayoutCurves>::failure(curves.value.record.general_regions.front() +
                                         ": laid out by the general construction: use --transfer transport");
  return curves;
}

std::string scoreText(const CandidateScore& s) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "SJ min %.3f mean %.3f", s.sj_min, s.sj_mean);
  return buf;
}

}  // namespace

ChosenLayout chooseLayout(TriMesh& mesh, const DecomposeOptions& options, const CandidateRequest& request) {
  if (request.layout == "general") {
    ChosenLayout out;
    out.construction = "general";
    out.curves = generalCurves(mesh, options, request.transport);
    return out;
  }
  Trial templates;
  ChosenLayout out = templateLayouts(mesh, options, request, &templates);
  if (request.layout != "auto") return out;
  if (!request.score) {  // the rule: the general construction where the templates refuse
    if (out.curves) return out;
    out.note = "the templates refuse: " + out.curves.error;
    out.construction = "general";
    out.curves = generalCurves(mesh, options, request.transport);
    return out;
  }
  // The whole mesh: the templates' layout (as chosen above) against the general construction.
  if (!templates.meshed && out.curves) {  // no region had a choice: not meshed yet
    templates = runTrial(mesh, "", request.sizing, [&] { return out.curves; });
    out.embedded = templates.embedded;
  }
  templates.score.construction = "templates";
  if (!out.curves && templates.score.failure.empty()) templates.score.failure = out.curves.error;
  Trial general = runTrial(mesh, "general", request.sizing, [&] { return generalCurves(mesh, options, request.transport); });
  RegionCandidates r{"mesh", "the whole mesh (--layout auto)", {templates.score, general.score}, "templates", "scored"};
  if (betterTrial(general.score, templates.score)) {
    out.note = templates.score.ok() ? "scored: general " + scoreText(general.score) + ", templates " + scoreText(templates.score)
                                    : "the templates refuse: " + templates.score.failure;
    out.construction = r.chosen = "general";
    out.curves = std::move(general.curves);
    out.embedded = general.embedded;
  } else if (!out.curves && !general.score.ok()) {
    out.curves.error += " (the general construction: " + general.score.failure + ")";
  }
  out.regions.push_back(std::move(r));
  return out;
}

nlohmann::json candidatesToJson(const std::vector<RegionCandidates>& regions) {
  nlohmann::json out = nlohmann::json::array();
  for (const RegionCandidates& r : regions) {
    nlohmann::json cs = nlohmann::json::array();
    for (const CandidateScore& c : r.candidates) {
      nlohmann::json j = {{"construction", c.construction}};
      if (!c.ok()) {
        j["failed"] = c.failure;
      } else if (c.meshed) {
        j["sj_min"] = c.sj_min, j["sj_mean"] = c.sj_mean, j["quads"] = c.quads, j["irregular_nodes"] = c.irregular_nodes;
        j["angle_dev_max"] = c.angle_dev_max, j["angle_dev_mean"] = c.angle_dev_mean;
      }
      if (c.meshed) j["seconds"] = c.seconds;
      cs.push_back(std::move(j));
    }
    out.push_back({{"region", r.region}, {"description", r.description}, {"chosen", r.chosen}, {"how", r.how}, {"candidates", cs}});
  }
  return out;
}

Result<std::vector<RegionCandidates>> candidatesFromJson(const nlohmann::json& j, const std::string& source) {
  using R = Result<std::vector<RegionCandidates>>;
  std::vector<RegionCandidates> out;
  if (j.is_null()) return R::success(out);
  if (!j.is_array()) return R::failure(source + ": family.candidates must be a list");
  try {
    for (size_t i = 0; i < j.size(); ++i) {
      const auto& r = j[i];
      RegionCandidates rc;
      rc.region = r.at("region").get<std::string>();
      rc.description = r.value("description", std::string());
      rc.chosen = r.at("chosen").get<std::string>();
      rc.how = r.at("how").get<std::string>();
      if (rc.how != "scored" && rc.how != "forced" && rc.how != "rule")
        return R::failure(source + ": family.candidates[" + std::to_string(i) + "].how is \"" + rc.how + "\" (known: scored, forced, rule)");
      for (const auto& c : r.at("candidates")) {
        CandidateScore s;
        s.construction = c.at("construction").get<std::string>();
        s.failure = c.value("failed", std::string());
        s.sj_min = c.value("sj_min", 0.0), s.sj_mean = c.value("sj_mean", 0.0);
        s.quads = c.value("quads", size_t(0)), s.irregular_nodes = c.value("irregular_nodes", size_t(0));
        s.angle_dev_max = c.value("angle_dev_max", 0.0), s.angle_dev_mean = c.value("angle_dev_mean", 0.0);
        s.seconds = c.value("seconds", 0.0);
        s.meshed = c.contains("seconds");
        rc.candidates.push_back(std::move(s));
      }
      out.push_back(std::move(rc));
    }
  } catch (const std::exception& e) {
    return R::failure(source + ": family.candidates: " + e.what());
  }
  return R::success(std::move(out));
}

std::vector<std::string> candidateLines(const std::vector<RegionCandidates>& regions) {
  std::vector<std::string> lines;
  for (const RegionCandidates& r : regions) {
    std::string s = r.region + ": " + r.chosen + " (" + r.how;
    for (const CandidateScore& c : r.candidates)
      if (c.meshed || !c.ok())
        s += "; " + c.construction + " " + (c.ok() ? scoreText(c) : "failed: " + (c.failure.size() > 200 ? c.failure.substr(0, 200) + "..." : c.failure));
    lines.push_back(s + ")");
  }
  return lines;
}

}  // namespace isoquad
