#include <gtest/gtest.h>

#include <stdexcept>

#include "util/parameter_header.h"

using namespace isoquad;

namespace {
std::string errorOf(const std::string& cell) {
  try {
    parseParameterHeader(cell);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ParameterHeader, SplitsNameAndUnit) {
  ParameterHeader h = parseParameterHeader("height[mm]");
  EXPECT_EQ(h.name, "height");
  EXPECT_EQ(h.unit, "mm");
  h = parseParameterHeader("  wall thickness [ mm ] ");
  EXPECT_EQ(h.name, "wall thickness");
  EXPECT_EQ(h.unit, "mm");
  h = parseParameterHeader("twist");
  EXPECT_EQ(h.name, "twist");
  EXPECT_EQ(h.unit, "");
  h = parseParameterHeader("flow[m^3/s]");
  EXPECT_EQ(h.unit, "m^3/s");
}

TEST(ParameterHeader, WritesWhatItReads) {
  for (auto [name, unit] : {std::pair<std::string, std::string>{"height", "mm"}, {"ratio", ""}, {"a b", "%"}}) {
    ParameterHeader h = parseParameterHeader(parameterHeader(name, unit));
    EXPECT_EQ(h.name, name);
    EXPECT_EQ(h.unit, unit);
  }
  EXPECT_EQ(parameterHeader("ratio", ""), "ratio");
  EXPECT_EQ(parameterHeader("height", "mm"), "height[mm]");
}

TEST(ParameterHeader, RefusesWhatCannotBeRead) {
  EXPECT_EQ(errorOf("height[mm"), "'height[mm': the unit must close the cell, as in name[unit]");
  EXPECT_EQ(errorOf("height[mm]x"), "'height[mm]x': the unit must close the cell, as in name[unit]");
  EXPECT_EQ(errorOf("heightmm]"), "'heightmm]': a ']' without '[' (a unit is written name[unit])");
  EXPECT_EQ(errorOf("height[]"), "'height[]': empty unit '[]' (leave the brackets out)");
  EXPECT_EQ(errorOf("h[m[m]]"), "'h[m[m]]': brackets inside the [unit]");
  EXPECT_EQ(errorOf("[mm]"), "'[mm]': empty parameter name");
  EXPECT_EQ(errorOf(" "), "'': empty parameter name");
  EXPECT_THROW(checkParameterUnit("m]"), std::invalid_argument);
  EXPECT_NO_THROW(checkParameterUnit("mm"));
}
