#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "design/design_csv.h"
#include "design/parameter_spec.h"

using namespace isoquad::design;

namespace {
std::string writeSpec(const std::string& name, const std::string& text) {
  std::string path = std::string(ISOQUAD_TEST_OUT) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// The error message of reading `text` as a spec, or "" when it reads.
std::string errorOf(const std::string& name, const std::string& text) {
  try {
    readParameterSpec(writeSpec(name, text));
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ParameterSpec, ReadsNamesRangesAndUnits) {
  auto p = readParameterSpec(writeSpec("spec_ok.csv", "name,min,max,unit\nL,80,81,mm\nphase,0,90\n"));
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].name, "L");
  EXPECT_DOUBLE_EQ(p[0].min, 80);
  EXPECT_DOUBLE_EQ(p[0].max, 81);
  EXPECT_EQ(p[0].unit, "mm");
  EXPECT_EQ(p[1].unit, "");
}

TEST(ParameterSpec, BadInputNamesFileLineAndFault) {
  EXPECT_NE(errorOf("spec_hdr.csv", "param,lo,hi\nx,0,1\n").find("spec_hdr.csv:1: header"), std::string::npos);
  EXPECT_NE(errorOf("spec_num.csv", "name,min,max\nx,zero,1\n").find("spec_num.csv:2: min 'zero'"), std::string::npos);
  EXPECT_NE(errorOf("spec_order.csv", "name,min,max\nx,2,1\n").find("needs min < max"), std::string::npos);
  EXPECT_NE(errorOf("spec_dup.csv", "name,min,max\nx,0,1\nx,0,2\n").find("appears twice"), std::string::npos);
  EXPECT_NE(errorOf("spec_empty.csv", "name,min,max\n").find("lists no parameter"), std::string::npos);
  EXPECT_NE(errorOf("spec_cols.csv", "name,min,max\nx,0,1,mm\n").find("expected 3 columns"), std::string::npos);
}

TEST(ParameterSpec, UnitFromTheNameCellOrTheUnitColumn) {
  auto p = readParameterSpec(writeSpec("spec_ann.csv", "name,min,max\nheight [mm],1,2\nangle,0,90\n"));
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].name, "height");
  EXPECT_EQ(p[0].unit, "mm");
  EXPECT_EQ(p[1].unit, "");
  p = readParameterSpec(writeSpec("spec_both.csv", "name,min,max,unit\nh[mm],1,2,mm\na[deg],0,90,\n"));
  EXPECT_EQ(p[0].unit, "mm");
  EXPECT_EQ(p[1].unit, "deg");
  EXPECT_NE(errorOf("spec_clash.csv", "name,min,max,unit\nh[mm],1,2,cm\n").find("spec_clash.csv:2: 'h[mm]' says unit 'mm', the unit column 'cm'"),
            std::string::npos);
  EXPECT_NE(errorOf("spec_bad_ann.csv", "name,min,max\nh[mm,1,2\n").find("spec_bad_ann.csv:2: 'h[mm': the unit must close"),
            std::string::npos);
  EXPECT_NE(errorOf("spec_bad_unit.csv", "name,min,max,unit\nh,1,2,m]m\n").find("spec_bad_unit.csv:2: unit 'm]m' holds a bracket"),
            std::string::npos);
}

TEST(DesignCsv, WritesScaledRowsUnderParameterNamesWithUnits) {
  std::vector<Parameter> params{{"a", -40, 40, "mm"}, {"b", 0, 90, ""}};
  std::ostringstream out;
  writeDesignCsv(out, {{0.5, 0.0}, {1.0, 0.25}}, params);
  EXPECT_EQ(out.str(), "a[mm],b\n0,0\n40,22.5\n");
}
