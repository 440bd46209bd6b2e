// JSON round trip with clear errors for bad files, and the OBJ / glTF line exports.
#include "analytic_layouts.h"
#include "layout/arc_counts.h"
#include "layout/layout_checks.h"
#include "layout/layout_export.h"
#include "layout/layout_json.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#ifndef ISOQUAD_TEST_OUT
#define ISOQUAD_TEST_OUT "."
#endif

namespace isoquad {
namespace {

std::string out(const std::string& name) { return std::string(ISOQUAD_TEST_OUT) + "/" + name; }

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void spit(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

QuadLayout sample() {
  QuadLayout l = test::diskLayout().layout;
  setCounts(l, countsForEdgeLength(l, 0.1));
  l.arcs[2].sharp = true;
  l.nodes[1].on_sharp = true;
  l.nodes[3].location = FaceLocation{17, {0.2, 0.3, 0.5}};
  l.patches[1].faces = {4, 5, 9};
  return l;
}

void expectEqual(const QuadLayout& a, const QuadLayout& b) {
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  ASSERT_EQ(a.arcs.size(), b.arcs.size());
  ASSERT_EQ(a.patches.size(), b.patches.size());
  for (size_t n = 0; n < a.nodes.size(); ++n) {
    EXPECT_EQ(a.nodes[n].position, b.nodes[n].position);  // bit-exact
    EXPECT_EQ(a.nodes[n].valence, b.nodes[n].valence);
    EXPECT_EQ(a.nodes[n].on_sharp, b.nodes[n].on_sharp);
    EXPECT_EQ(a.nodes[n].on_boundary, b.nodes[n].on_boundary);
    EXPECT_EQ(a.nodes[n].irregular, b.nodes[n].irregular);
    ASSERT_EQ(a.nodes[n].location.has_value(), b.nodes[n].location.has_value());
    if (a.nodes[n].location) {
      EXPECT_EQ(a.nodes[n].location->face, b.nodes[n].location->face);
      EXPECT_EQ(a.nodes[n].location->bary, b.nodes[n].location->bary);
    }
  }
  for (size_t e = 0; e < a.arcs.size(); ++e) {
    EXPECT_EQ(a.arcs[e].polyline, b.arcs[e].polyline);
    EXPECT_EQ(a.arcs[e].from, b.arcs[e].from);
    EXPECT_EQ(a.arcs[e].to, b.arcs[e].to);
    EXPECT_EQ(a.arcs[e].count, b.arcs[e].count);
    EXPECT_EQ(a.arcs[e].sharp, b.arcs[e].sharp);
    EXPECT_EQ(a.arcs[e].boundary, b.arcs[e].boundary);
  }
  for (size_t p = 0; p < a.patches.size(); ++p) {
    EXPECT_EQ(a.patches[p].id, b.patches[p].id);
    EXPECT_EQ(a.patches[p].faces, b.patches[p].faces);
    for (int k = 0; k < 4; ++k) {
      EXPECT_EQ(a.patches[p].sides[k].arc, b.patches[p].sides[k].arc);
      EXPECT_EQ(a.patches[p].sides[k].forward, b.patches[p].sides[k].forward);
    }
  }
}

TEST(LayoutJson, RoundTripIsExact) {
  QuadLayout l = sample();
  const std::string path = out("layout_roundtrip.json");
  saveLayoutJson(l, path);
  QuadLayout back = loadLayoutJson(path);
  expectEqual(l, back);
  EXPECT_TRUE(checkLayout(back).empty());
}

std::string loadError(const std::string& name, const std::string& text) {
  const std::string path = out(name);
  spit(path, text);
  try {
    loadLayoutJson(path);
  } catch (const LayoutError& e) {
    return e.what();
  }
  return "";
}

TEST(LayoutJson, BadFilesGiveErrorsNamingFileAndField) {
  nlohmann::json doc = layoutToJson(sample());
  EXPECT_NE(loadError("bad_syntax.json", "{\"format\": ").find("bad_syntax.json: not valid JSON"),
            std::string::npos);
  nlohmann::json d = doc;
  d["format"] = "something-else";
  EXPECT_NE(loadError("bad_format.json", d.dump()).find("not an isoquad layout"), std::string::npos);
  d = doc;
  d["arcs"][3].erase("from");
  EXPECT_NE(loadError("bad_arc.json", d.dump()).find("bad_arc.json: arcs[3]: missing \"from\""),
            std::string::npos);
  d = doc;
  d["nodes"][2]["p"] = {1, 2};
  EXPECT_NE(loadError("bad_node.json", d.dump()).find("nodes[2].p: expected [x, y, z]"),
            std::string::npos);
  d = doc;
  d["patches"][0]["sides"].erase(0);
  EXPECT_NE(loadError("bad_patch.json", d.dump()).find("patches[0].sides: a patch has exactly 4"),
            std::string::npos);
  EXPECT_THROW(loadLayoutJson(out("does_not_exist.json")), LayoutError);
}

TEST(LayoutExport, ObjHasOnePolylinePerArcAndAPointPerNode) {
  QuadLayout l = sample();
  const std::string path = out("layout_disk.obj");
  writeLayoutObj(l, path);
  std::istringstream in(slurp(path));
  size_t v = 0, lines = 0, points = 0, line_refs = 0;
  for (std::string row; std::getline(in, row);) {
    std::istringstream r(row);
    std::string tag;
    r >> tag;
    if (tag == "v") ++v;
    if (tag == "p") ++points;
    if (tag == "l") {
      ++lines;
      for (size_t i; r >> i;) {
        ++line_refs;
        EXPECT_GE(i, 1u);
      }
    }
  }
  size_t poly_points = 0;
  for (const LayoutArc& a : l.arcs) poly_points += a.polyline.size();
  EXPECT_EQ(v, l.nodes.size() + poly_points);
  EXPECT_EQ(lines, l.arcs.size());
  EXPECT_EQ(line_refs, poly_points);
  EXPECT_EQ(points, l.nodes.size());
}

TEST(LayoutExport, GlbStartsWithTheGltfHeader) {
  const std::string path = out("layout_disk.glb");
  writeLayoutGltf(sample(), path);
  std::string bytes = slurp(path);
  ASSERT_GT(bytes.size(), 20u);
  EXPECT_EQ(bytes.substr(0, 4), "glTF");
  writeLayoutGltf(sample(), out("layout_disk.gltf"));
  nlohmann::json doc = nlohmann::json::parse(slurp(out("layout_disk.gltf")));
  EXPECT_EQ(doc["meshes"][0]["primitives"][0]["mode"], 1);  // LINES
}

}  // namespace
}  // namespace isoquad
