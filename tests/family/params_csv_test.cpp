#include <gtest/gtest.h>

#include "util/params_csv.h"
#include "util/input_error.h"
#include "support/shapes.h"

using namespace isoquad;

namespace {

std::string csv(const std::string& name, const std::string& text) {
  std::string path = testing::TempDir() + name;
  EXPECT_TRUE(test::writeBytes(path, text));
  return path;
}

std::string errorOf(const std::string& path) {
  try {
    readParamsCsv(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ParamsCsv, ReadsNamesRowsAndRelativePaths) {
  std::string path = csv("p_ok.csv", "mesh, length ,angle\r\na.stl,1.5,30\n\n# skipped\nsub/b.obj,-2e-3,45\n");
  FamilyTable t = readParamsCsv(path);
  EXPECT_EQ(t.parameter_names, (std::vector<std::string>{"length", "angle"}));
  ASSERT_EQ(t.instances.size(), 2u);
  EXPECT_EQ(t.instances[0].mesh, testing::TempDir() + "a.stl");
  EXPECT_EQ(t.instances[1].mesh_cell, "sub/b.obj");
  EXPECT_EQ(t.instances[1].row, 5u);
  EXPECT_DOUBLE_EQ(t.instances[1].params[0], -2e-3);
  EXPECT_DOUBLE_EQ(t.instances[1].params[1], 45);
}

TEST(ParamsCsv, HeaderCellsCarryUnits) {
  FamilyTable t = readParamsCsv(csv("p_units.csv", "mesh,height[mm], angle [deg] ,ratio\na.stl,1,2,3\n"));
  EXPECT_EQ(t.parameter_names, (std::vector<std::string>{"height", "angle", "ratio"}));
  EXPECT_EQ(t.parameter_units, (std::vector<std::string>{"mm", "deg", ""}));
  std::string p = csv("p_unit_open.csv", "mesh,a,height[mm\nx.stl,1,2\n");
  EXPECT_EQ(errorOf(p), p + ": line 1: column 3: 'height[mm': the unit must close the cell, as in name[unit]");
  p = csv("p_unit_empty.csv", "mesh,height[]\nx.stl,1\n");
  EXPECT_NE(errorOf(p).find("line 1: column 2: 'height[]': empty unit"), std::string::npos);
  p = csv("p_unit_noname.csv", "mesh,[mm]\nx.stl,1\n");
  EXPECT_NE(errorOf(p).find("line 1: column 2: '[mm]': empty parameter name"), std::string::npos);
  // The name is what counts for repeats: a second unit does not make a second parameter.
  p = csv("p_unit_dup.csv", "mesh,h[mm],h[cm]\nx.stl,1,2\n");
  EXPECT_NE(errorOf(p).find("column 3: parameter 'h' repeated"), std::string::npos);
}

TEST(ParamsCsv, ErrorsNameFileLineAndColumn) {
  std::string p = csv("p_num.csv", "mesh,a,b\nx.stl,1,2\nx.stl,1,zz\n");
  EXPECT_EQ(errorOf(p), p + ": line 3: column 3 (b): 'zz' is not a finite number");
  p = csv("p_inf.csv", "mesh,a\nx.stl,inf\n");
  EXPECT_NE(errorOf(p).find("line 2: column 2 (a): 'inf' is not a finite number"), std::string::npos);
  p = csv("p_cells.csv", "mesh,a\nx.stl,1,2\n");
  EXPECT_NE(errorOf(p).find("line 2: 3 cells, the header has 2"), std::string::npos);
  p = csv("p_head.csv", "path,a\nx.stl,1\n");
  EXPECT_NE(errorOf(p).find("line 1: header must start with 'mesh'"), std::string::npos);
  p = csv("p_dup.csv", "mesh,a,a\nx.stl,1,2\n");
  EXPECT_NE(errorOf(p).find("parameter 'a' repeated"), std::string::npos);
  p = csv("p_empty.csv", "mesh,a\n");
  EXPECT_NE(errorOf(p).find("no instances"), std::string::npos);
  p = csv("p_quote.csv", "mesh,a\n\"x,y.stl\",1\n");
  EXPECT_NE(errorOf(p).find("line 2: column 1: quotes inside a cell (or commas inside quotes) are not supported"),
            std::string::npos);
  EXPECT_NE(errorOf(testing::TempDir() + "nope.csv").find("cannot open the family file"), std::string::npos);
}
