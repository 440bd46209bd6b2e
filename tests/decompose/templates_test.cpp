// Templates are data: the shipped file parses, bad files are refused with the field named.
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "decompose/templates.h"

namespace isoquad {
namespace {

TEST(Templates, ShippedFileParsesAndIsTheBuiltIn) {
  std::ifstream in(ISOQUAD_TEMPLATES_FILE);
  std::stringstream text;
  text << in.rdbuf();
  ASSERT_FALSE(text.str().empty());
  EXPECT_EQ(text.str(), builtinTemplatesJson());
  auto t = parseTemplates(nlohmann::json::parse(text.str()), "default.json");
  ASSERT_TRUE(t.ok()) << t.error;
  EXPECT_EQ(t.value.pant.hub_rule, (std::vector<HubRule>{HubRule::Config, HubRule::Sharp, HubRule::Shortest}));
  EXPECT_DOUBLE_EQ(t.value.pant.ring_level, 0.5);
  EXPECT_EQ(t.value.pant.corner_hub, PantScheme::CornerGrid);
}

// A corner-loop hub takes corner-grid unless the file says four-cuboid; anything else is named.
TEST(Templates, CornerHubDefaultsToTheGridAndRefusesUnknownSchemes) {
  auto doc = nlohmann::json::parse(builtinTemplatesJson());
  doc["templates"][0].erase("corner_hub");
  auto t = parseTemplates(doc, "mine.json");
  ASSERT_TRUE(t.ok()) << t.error;
  EXPECT_EQ(t.value.pant.corner_hub, PantScheme::CornerGrid);
  doc["templates"][0]["corner_hub"] = "four-cuboid";
  t = parseTemplates(doc, "mine.json");
  ASSERT_TRUE(t.ok()) << t.error;
  EXPECT_EQ(t.value.pant.corner_hub, PantScheme::FourCuboid);
  doc["templates"][0]["corner_hub"] = "corner-split";
  t = parseTemplates(doc, "mine.json");
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error.find("mine.json: templates[0].corner_hub 'corner-split' is unknown (known: corner-grid, four-cuboid)"), std::string::npos) << t.error;
}

// The smooth hub's square: "auto" (curvature where it concentrates) unless the file says
// otherwise, also when the field is missing; an unknown rule is named.
TEST(Templates, HubSquareDefaultsToAutoAndRefusesUnknownRules) {
  auto doc = nlohmann::json::parse(builtinTemplatesJson());
  auto t = parseTemplates(doc, "built-in");
  ASSERT_TRUE(t.ok()) << t.error;
  EXPECT_EQ(t.value.pant.hub_square, HubSquare::Auto);
  doc["templates"][0].erase("hub_square");
  t = parseTemplates(doc, "mine.json");
  ASSERT_TRUE(t.ok()) << t.error;
  EXPECT_EQ(t.value.pant.hub_square, HubSquare::Auto);
  for (const char* rule : {"level", "curvature"}) {
    doc["templates"][0]["hub_square"] = rule;
    t = parseTemplates(doc, "mine.json");
    ASSERT_TRUE(t.ok()) << t.error;
    EXPECT_STREQ(schemeName(t.value.pant.hub_square), rule);
  }
  doc["templates"][0]["hub_square"] = "gauss";
  t = parseTemplates(doc, "mine.json");
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error.find("mine.json: templates[0].hub_square 'gauss' is unknown (known: auto, curvature, level)"), std::string::npos) << t.error;
}

TEST(Templates, RefusesUnknownSchemeAndRegion) {
  auto doc = nlohmann::json::parse(builtinTemplatesJson());
  doc["templates"][0]["scheme"] = "four-cuboids";
  auto t = parseTemplates(doc, "mine.json");
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error.find("mine.json: templates[0]: pant scheme 'four-cuboids' is unknown"), std::string::npos) << t.error;
  doc = nlohmann::json::parse(builtinTemplatesJson());
  doc["templates"].push_back({{"region", "sphere"}, {"scheme", "one-patch"}});
  t = parseTemplates(doc, "mine.json");
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error.find("region class 'sphere' has no scheme"), std::string::npos) << t.error;
}

TEST(Templates, RefusesRingLevelOutOfRangeAndMissingClass) {
  auto doc = nlohmann::json::parse(builtinTemplatesJson());
  doc["templates"][0]["ring_level"] = 0.99;
  EXPECT_FALSE(parseTemplates(doc, "x").ok());
  doc = nlohmann::json::parse(builtinTemplatesJson());
  doc["templates"].erase(1);
  auto t = parseTemplates(doc, "x");
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error.find("annulus"), std::string::npos);
}

}  // namespace
}  // namespace isoquad
