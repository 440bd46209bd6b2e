// Candidate layouts (family/candidate_layouts.h): where two constructions apply to a region both
// are meshed on the reference and the better kept; the scores and the choice go to layout.json
// and instances replay the choice; a config forces one; a candidate that fails is recorded.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "family/build_config.h"
#include "family/build_instance.h"
#include "support/shapes.h"
#include "support/shapes_holes.h"

namespace isoquad {
namespace {

const char* kPant = "pant loops 0,1,2";  // makePants: one pant region bounded by mesh loops 0, 1, 2

LayoutRequest coarse() {
  LayoutRequest r;
  r.edge_length = 0.1;
  return r;
}

const CandidateScore* scoreOf(const RegionCandidates& r, const std::string& construction) {
  for (auto& c : r.candidates)
    if (c.construction == construction) return &c;
  return nullptr;
}

std::string tempPath(const std::string& name) { return std::string(ISOQUAD_TEST_OUT) + "/candidates_" + name; }

TEST(CandidateLayouts, BothSchemesOfAPantAreScoredAndTheBetterKept) {
  // The template says hub-ring; four-cuboid also applies to a pant with a smooth hub.
  LayoutRequest r = coarse();
  r.options.templates.pant.scheme = PantScheme::HubRing;
  TriMesh m = test::makePants(8);
  FamilyLayout f = layoutReference(m, r, "pants");
  ASSERT_EQ(f.candidates.size(), 1u);
  const RegionCandidates& c = f.candidates[0];
  EXPECT_EQ(c.region, kPant);
  EXPECT_EQ(c.how, "scored");
  ASSERT_EQ(c.candidates.size(), 2u);
  EXPECT_EQ(c.candidates[0].construction, "hub-ring");  // the template's first
  const CandidateScore* ring = scoreOf(c, "hub-ring");
  const CandidateScore* cuboid = scoreOf(c, "four-cuboid");
  ASSERT_TRUE(ring && cuboid);
  ASSERT_TRUE(ring->ok() && cuboid->ok()) << ring->failure << cuboid->failure;
  // The kept one is the better by the rule, and its scheme is the one recorded.
  const bool cuboid_better = betterTrial(*cuboid, *ring);
  EXPECT_EQ(c.chosen, cuboid_better ? "four-cuboid" : "hub-ring");
  ASSERT_EQ(f.record.pant_schemes.size(), 1u);
  EXPECT_EQ(schemeName(f.record.pant_schemes[0]), c.chosen);
  // The scores are the quads each layout really gives: mesh the reference with each forced.
  for (const CandidateScore* s : {ring, cuboid}) {
    LayoutRequest forced = r;
    forced.options.region_constructions[kPant] = s->construction;
    TriMesh again = test::makePants(8);
    FamilyLayout g = layoutReference(again, forced, "pants");
    EXPECT_EQ(g.candidates.at(0).how, "forced");
    InstanceQuads q = meshInstance(again, g, "pants", false);
    EXPECT_NEAR(q.quality.sj_min, s->sj_min, 1e-9) << s->construction;
    EXPECT_NEAR(q.quality.sj_mean, s->sj_mean, 1e-9) << s->construction;
    EXPECT_EQ(q.quads.quads.size(), s->quads) << s->construction;
    EXPECT_NEAR(q.quality.angle_dev_mean, s->angle_dev_mean, 1e-9) << s->construction;
    EXPECT_NEAR(q.quality.angle_dev_max, s->angle_dev_max, 1e-9) << s->construction;
  }
}

TEST(CandidateLayouts, ChoiceIsRecordedInLayoutJsonAndReplayed) {
  LayoutRequest r = coarse();
  r.options.templates.pant.scheme = PantScheme::HubRing;
  TriMesh ref = test::makePants(8);
  FamilyLayout f = layoutReference(ref, r, "pants");
  const std::string path = tempPath("replay.json");
  saveFamilyLayout(f, path);
  FamilyLayout back = loadFamilyLayout(path);
  ASSERT_EQ(back.candidates.size(), 1u);
  EXPECT_EQ(back.candidates[0].region, kPant);
  EXPECT_EQ(back.candidates[0].chosen, f.candidates[0].chosen);
  EXPECT_EQ(back.candidates[0].how, "scored");
  ASSERT_EQ(back.candidates[0].candidates.size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(back.candidates[0].candidates[k].construction, f.candidates[0].candidates[k].construction);
    EXPECT_EQ(back.candidates[0].candidates[k].sj_min, f.candidates[0].candidates[k].sj_min);
  }
  // An instance replays the chosen scheme (the template's rule would give hub-ring's 10 nodes).
  TriMesh other = test::stretched(test::makePants(8));
  QuadLayout embedded;
  InstanceQuads q = meshInstance(other, back, "pants_stretched", false, &embedded);
  EXPECT_EQ(q.quality.inverted, 0u);
  EXPECT_EQ(embedded.nodes.size(), f.layout.nodes.size());
  EXPECT_EQ(embedded.patches.size(), f.layout.patches.size());
  // A layout.json written before candidates (no family.candidates) still loads.
  nlohmann::json doc;
  std::ifstream(path) >> doc;
  doc["family"].erase("candidates");
  const std::string old = tempPath("before_candidates.json");
  std::ofstream(old) << doc.dump();
  FamilyLayout before = loadFamilyLayout(old);
  EXPECT_TRUE(before.candidates.empty());
  EXPECT_EQ(before.record.pant_schemes, f.record.pant_schemes);
}

TEST(CandidateLayouts, ForcedChoiceIsHonouredAndRecordedAsForced) {
  LayoutRequest r = coarse();  // the template's four-cuboid scores better on this pant
  r.options.region_constructions[kPant] = "hub-ring";
  TriMesh m = test::makePants(8);
  FamilyLayout f = layoutReference(m, r, "pants");
  ASSERT_EQ(f.candidates.size(), 1u);
  EXPECT_EQ(f.candidates[0].how, "forced");
  EXPECT_EQ(f.candidates[0].chosen, "hub-ring");
  ASSERT_EQ(f.candidates[0].candidates.size(), 1u);  // nothing else tried
  EXPECT_EQ(f.record.pant_schemes.at(0), PantScheme::HubRing);
  EXPECT_EQ(f.layout.nodes.size(), 10u);  // hub-ring: 4 hub nodes + 3 arc ends per half

  // A construction that does not apply, and a region the mesh has not, are refused by name.
  r.options.region_constructions[kPant] = "sectors";
  try {
    layoutReference(m, r, "pants.stl");
    FAIL() << "sectors forced on a pant";
  } catch (const LayoutError& e) {
    const std::string s = e.what();
    EXPECT_NE(s.find("pants.stl"), std::string::npos) << s;
    EXPECT_NE(s.find(kPant), std::string::npos) << s;
    EXPECT_NE(s.find("four-cuboid, hub-ring"), std::string::npos) << s;
  }
  r.options.region_constructions.clear();
  r.options.region_constructions["pant loops 4,5,6"] = "hub-ring";
  try {
    layoutReference(m, r, "pants.stl");
    FAIL() << "a construction forced on a region the mesh has not";
  } catch (const LayoutError& e) {
    const std::string s = e.what();
    EXPECT_NE(s.find("pant loops 4,5,6"), std::string::npos) << s;
    EXPECT_NE(s.find(kPant), std::string::npos) << s;  // the regions it has
  }
}

TEST(CandidateLayouts, FailedCandidateIsRecordedWithItsReason) {
  // A flat face with a bore and four holes (a loops-6 region): sectors and pants both apply;
  // on this coarse grid the pants' layout does not embed.
  TriMesh m = test::makeFlatPlateSixLoops(20);
  FamilyLayout f = layoutReference(m, coarse(), "plate6");
  ASSERT_EQ(f.candidates.size(), 1u);
  const RegionCandidates& c = f.candidates[0];
  EXPECT_EQ(c.region, "loops-6 loops 0,1,2,3,4,5");
  const CandidateScore* pants = scoreOf(c, "pants");
  const CandidateScore* sectors = scoreOf(c, "sectors");
  ASSERT_TRUE(pants && sectors);
  EXPECT_FALSE(pants->ok());
  EXPECT_NE(pants->failure.find("embed"), std::string::npos) << pants->failure;
  EXPECT_TRUE(sectors->ok()) << sectors->failure;
  EXPECT_EQ(c.chosen, "sectors");
  // layout.json keeps the reason.
  const std::string path = tempPath("failed.json");
  saveFamilyLayout(f, path);
  nlohmann::json doc;
  std::ifstream(path) >> doc;
  bool found = false;
  for (auto& x : doc["family"]["candidates"][0]["candidates"])
    if (x["construction"] == "pants") found = x.value("failed", std::string()) == pants->failure;
  EXPECT_TRUE(found);
}

TEST(CandidateLayouts, WithoutScoringTheTemplateRuleChooses) {
  LayoutRequest r = coarse();
  r.options.templates.pant.scheme = PantScheme::HubRing;
  r.candidates = false;
  TriMesh m = test::makePants(8);
  FamilyLayout f = layoutReference(m, r, "pants");
  ASSERT_EQ(f.candidates.size(), 1u);
  EXPECT_EQ(f.candidates[0].how, "rule");
  EXPECT_EQ(f.candidates[0].chosen, "hub-ring");
  EXPECT_EQ(f.record.pant_schemes.at(0), PantScheme::HubRing);
  const nlohmann::json j = candidatesToJson(f.candidates);  // nothing meshed, no score written
  EXPECT_FALSE(j[0]["candidates"][0].contains("sj_min")) << j.dump();
  EXPECT_FALSE(f.candidates[0].candidates[0].meshed);
}

TEST(CandidateLayouts, ScoreRuleMinimumFirstThenMean) {
  CandidateScore a, b, failed;
  failed.failure = "does not embed";
  a.sj_min = 0.50, a.sj_mean = 0.90;
  b.sj_min = 0.40, b.sj_mean = 0.95;
  EXPECT_TRUE(betterTrial(a, b));  // the worst quad decides
  EXPECT_FALSE(betterTrial(b, a));
  b.sj_min = 0.50 - kScaledJacobianTie / 2;  // a tie on the minimum: the mean decides
  EXPECT_TRUE(betterTrial(b, a));
  EXPECT_TRUE(betterTrial(a, failed));
  EXPECT_FALSE(betterTrial(failed, a));
  EXPECT_FALSE(betterTrial(a, a));  // equal: the one tried first stays
}

TEST(CandidateLayouts, ConfigForcesPerRegionAndTemplatesTurnScoringOff) {
  const std::string path = tempPath("config.json");
  std::ofstream(path) << R"({"constructions": {"pant loops 0,1,2": "hub-ring"}})";
  LayoutRequest r = readBuildConfig(path);
  EXPECT_TRUE(r.candidates);
  EXPECT_EQ(r.options.region_constructions.at(kPant), "hub-ring");
  const std::string templates = std::string("\"templates\": \"") + ISOQUAD_TEMPLATES_FILE + "\"";
  std::ofstream(path) << "{" << templates << "}";
  EXPECT_FALSE(readBuildConfig(path).candidates);
  std::ofstream(path) << "{\"candidates\": true, " << templates << "}";
  EXPECT_TRUE(readBuildConfig(path).candidates);
  std::ofstream(path) << R"({"constructions": {"pant loops 0,1,2": 3}})";
  try {
    readBuildConfig(path);
    FAIL() << "a construction that is not a name";
  } catch (const LayoutError& e) {
    EXPECT_NE(std::string(e.what()).find("pant loops 0,1,2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace isoquad
