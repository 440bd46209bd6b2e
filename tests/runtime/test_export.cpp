// glTF / OBJ exports, read back with tinygltf: geometry matches eval, morph targets rebuild
// the family with weights in [0,1]. The GLBs are also left in ISOQUAD_TEST_OUT/runtime for
// the Khronos validator tests.
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/families.h"
#include "support/open_rom.h"

using namespace isoquad::test;

namespace {

int appendSink(void* user, const void* data, size_t size) {
  auto* out = static_cast<std::vector<uint8_t>*>(user);
  out->insert(out->end(), (const uint8_t*)data, (const uint8_t*)data + size);
  return 1;
}

tinygltf::Model loadGlb(const std::vector<uint8_t>& bytes) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  EXPECT_TRUE(loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), (unsigned)bytes.size()))
      << err;
  EXPECT_TRUE(err.empty()) << err;
  return model;
}

// Floats of accessor `index` (tightly packed float accessors only, as the runtime writes).
std::vector<float> floats(const tinygltf::Model& g, int index) {
  const auto& a = g.accessors[(size_t)index];
  const auto& v = g.bufferViews[(size_t)a.bufferView];
  const size_t n = a.count * (size_t)tinygltf::GetNumComponentsInType((uint32_t)a.type);
  std::vector<float> out(n);
  std::memcpy(out.data(), g.buffers[0].data.data() + v.byteOffset + a.byteOffset, n * 4);
  return out;
}

std::string outDir() { return std::string(ISOQUAD_TEST_OUT) + "/runtime"; }

}  // namespace

TEST(RuntimeExport, GlbOfOneGeometryMatchesEval) {
  RomParts parts = twistRom();
  auto model = openParts(parts);
  const double p[2] = {1.3, 0.9};
  std::vector<uint8_t> glb;
  ASSERT_EQ(iq_write_glb(model.get(), p, 2, nullptr, appendSink, &glb), IQ_OK);
  ASSERT_EQ(glb.size() % 4, 0u);
  auto g = loadGlb(glb);
  ASSERT_EQ(g.meshes.size(), 1u);
  const auto& prim = g.meshes[0].primitives[0];
  EXPECT_TRUE(prim.targets.empty());
  auto pos = floats(g, prim.attributes.at("POSITION"));
  EXPECT_EQ(pos, evalAt(model.get(), {1.3, 0.9}));
  auto nrm = floats(g, prim.attributes.at("NORMAL"));
  for (size_t v = 0; v < nrm.size(); v += 3)
    EXPECT_NEAR(std::sqrt(nrm[v] * nrm[v] + nrm[v + 1] * nrm[v + 1] + nrm[v + 2] * nrm[v + 2]), 1, 1e-5);
  EXPECT_EQ(g.accessors[(size_t)prim.indices].count, 6 * iq_quad_count(model.get()));
  EXPECT_EQ(g.accessors[(size_t)prim.indices].componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
  writeFile(outDir() + "/api_single.glb", glb);
}

TEST(RuntimeExport, MorphTargetsRebuildTheFamilyWithWeightsInZeroOne) {
  RomParts parts = twistRom();
  auto model = openParts(parts);
  const size_t K = parts.mode_count;
  const double p[2] = {1.8, 0.2};
  iq_export_options o = {};
  o.animate = 1;
  o.animate_parameter = 1;
  o.keyframes = 17;
  std::vector<uint8_t> glb;
  ASSERT_EQ(iq_write_morph_glb(model.get(), p, 2, &o, appendSink, &glb), IQ_OK);
  auto g = loadGlb(glb);
  const auto& mesh = g.meshes[0];
  const auto& prim = mesh.primitives[0];
  ASSERT_EQ(prim.targets.size(), K);
  ASSERT_EQ(mesh.weights.size(), K);
  ASSERT_TRUE(mesh.extras.Has("targetNames"));
  EXPECT_EQ(mesh.extras.Get("targetNames").ArrayLen(), K);
  EXPECT_EQ(mesh.extras.Get("targetNames").Get(0).Get<std::string>(), "mode_1");
  // base + sum_k w_k target_k is the geometry at p.
  auto rebuilt = floats(g, prim.attributes.at("POSITION"));
  for (size_t k = 0; k < K; ++k) {
    EXPECT_GE(mesh.weights[k], 0.0);
    EXPECT_LE(mesh.weights[k], 1.0);
    auto t = floats(g, prim.targets[k].at("POSITION"));
    ASSERT_TRUE(prim.targets[k].count("NORMAL"));
    for (size_t i = 0; i < t.size(); ++i) rebuilt[i] += (float)mesh.weights[k] * t[i];
  }
  auto expected = evalAt(model.get(), {1.8, 0.2});
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(rebuilt[i], expected[i], 1e-4);
  // Animation: one weights channel, 17 keyframes, every weight in [0,1].
  ASSERT_EQ(g.animations.size(), 1u);
  EXPECT_EQ(g.animations[0].name, "twist");
  EXPECT_EQ(g.animations[0].channels[0].target_path, "weights");
  auto times = floats(g, g.animations[0].samplers[0].input);
  auto w = floats(g, g.animations[0].samplers[0].output);
  EXPECT_EQ(times.size(), 17u);
  EXPECT_EQ(w.size(), 17 * K);
  for (float x : w) {
    EXPECT_GE(x, 0.0f);
    EXPECT_LE(x, 1.0f);
  }
  writeFile(outDir() + "/api_morph.glb", glb);
}

TEST(RuntimeExport, MorphWeightsStayInZeroOneOverTheWholeBox) {
  RomParts parts = twistRom();
  auto model = openParts(parts);
  // Corners and a grid: the documented guarantee is about the whole parameter box.
  for (const auto& pt : gridPoints(twistParams(), 7)) {
    std::vector<uint8_t> glb;
    ASSERT_EQ(iq_write_morph_glb(model.get(), pt.data(), 2, nullptr, appendSink, &glb), IQ_OK);
    auto g = loadGlb(glb);
    for (double w : g.meshes[0].weights) {
      EXPECT_GE(w, 0.0);
      EXPECT_LE(w, 1.0);
    }
  }
}

TEST(RuntimeExport, ExportErrors) {
  auto model = openParts(cylinderRom());
  const double p[2] = {1.5, 2}, nan[2] = {NAN, 2};
  std::vector<uint8_t> glb;
  iq_export_options o = {};
  o.animate = 1;
  o.animate_parameter = 5;
  EXPECT_EQ(iq_write_morph_glb(model.get(), p, 2, &o, appendSink, &glb), IQ_ERR_ARGUMENT);
  EXPECT_EQ(iq_write_glb(model.get(), nan, 2, nullptr, appendSink, &glb), IQ_ERR_PARAM_NAN);
  EXPECT_EQ(iq_write_glb(model.get(), p, 2, nullptr, nullptr, nullptr), IQ_ERR_NULL);
  auto failing = [](void*, const void*, size_t) { return 0; };
  EXPECT_EQ(iq_write_glb(model.get(), p, 2, nullptr, failing, nullptr), IQ_ERR_IO);
  EXPECT_EQ(iq_write_glb_file(model.get(), p, 2, nullptr, "/nonexistent-dir/x.glb"), IQ_ERR_IO);
}

// The *_file exports replace the file whole: a failed export (a NaN parameter) leaves the
// earlier file as it was, a good one replaces it, and no temporary stays in the folder.
TEST(RuntimeExport, FileExportsReplaceWholeOrNotAtAll) {
  auto model = openParts(cylinderRom());
  const double p[2] = {1.5, 2}, nan[2] = {NAN, 2};
  const std::string dir = outDir() + "/file_export";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/shape.obj";
  std::ofstream(path) << "earlier";
  EXPECT_EQ(iq_write_obj_file(model.get(), nan, 2, nullptr, path.c_str()), IQ_ERR_PARAM_NAN);
  std::stringstream earlier;
  earlier << std::ifstream(path).rdbuf();
  EXPECT_EQ(earlier.str(), "earlier");
  ASSERT_EQ(iq_write_obj_file(model.get(), p, 2, nullptr, path.c_str()), IQ_OK);
  std::vector<uint8_t> obj;
  ASSERT_EQ(iq_write_obj(model.get(), p, 2, nullptr, appendSink, &obj), IQ_OK);
  std::stringstream now;
  now << std::ifstream(path, std::ios::binary).rdbuf();
  EXPECT_EQ(now.str(), std::string(obj.begin(), obj.end()));
  size_t entries = 0;
  for (auto it = std::filesystem::directory_iterator(dir); it != std::filesystem::directory_iterator(); ++it) ++entries;
  EXPECT_EQ(entries, 1u);
}

TEST(RuntimeExport, ObjKeepsQuadsAndVertexOrder) {
  Tube t;
  auto model = openParts(cylinderRom());
  const double p[2] = {1.25, 2.5};
  std::vector<uint8_t> obj;
  ASSERT_EQ(iq_write_obj(model.get(), p, 2, nullptr, appendSink, &obj), IQ_OK);
  std::istringstream in(std::string(obj.begin(), obj.end()));
  std::string line;
  std::vector<double> v;
  std::vector<uint32_t> f;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v") {
      double x, y, z;
      ls >> x >> y >> z;
      v.insert(v.end(), {x, y, z});
    } else if (tag == "f") {
      uint32_t i;
      int count = 0;
      while (ls >> i) f.push_back(i - 1), ++count;
      EXPECT_EQ(count, 4);
    }
  }
  auto exact = cylinder(t, 1.25, 2.5);
  ASSERT_EQ(v.size(), exact.size());
  for (size_t i = 0; i < v.size(); ++i) EXPECT_NEAR(v[i], exact[i], 2e-5);
  EXPECT_EQ(f, t.quads());
}

TEST(RuntimeExport, LeftoverTrianglesAreExportedToo) {
  Tube t;
  RomParts parts = cylinderRom();
  // Split the last quad into two triangles.
  std::vector<uint32_t> q(parts.quads.end() - 4, parts.quads.end());
  parts.quads.resize(parts.quads.size() - 4);
  parts.triangles = {q[0], q[1], q[2], q[0], q[2], q[3]};
  auto model = openParts(parts);
  ASSERT_TRUE(model);
  EXPECT_EQ(iq_triangle_count(model.get()), 2u);
  std::vector<uint32_t> tri(6);
  ASSERT_EQ(iq_get_triangles(model.get(), tri.data(), tri.size()), IQ_OK);
  EXPECT_EQ(tri, parts.triangles);
  const double p[2] = {1.5, 2};
  std::vector<uint8_t> glb, obj;
  ASSERT_EQ(iq_write_glb(model.get(), p, 2, nullptr, appendSink, &glb), IQ_OK);
  auto g = loadGlb(glb);
  EXPECT_EQ(g.accessors[(size_t)g.meshes[0].primitives[0].indices].count, 6 * iq_quad_count(model.get()) + 6);
  ASSERT_EQ(iq_write_obj(model.get(), p, 2, nullptr, appendSink, &obj), IQ_OK);
  std::string text(obj.begin(), obj.end());
  EXPECT_NE(text.find("\nf " + std::to_string(q[0] + 1) + " " + std::to_string(q[1] + 1) + " " +
                      std::to_string(q[2] + 1) + "\n"), std::string::npos);
  // Normals are still radial: the two triangles cover the same area as the quad.
  std::vector<float> pos(3 * t.vertexCount()), nrm(pos.size());
  ASSERT_EQ(iq_eval(model.get(), p, 2, nullptr, pos.data(), pos.size(), nrm.data(), nrm.size(), nullptr), IQ_OK);
  const uint32_t v = q[0];
  const double a = 2 * M_PI * (double)(v % t.around) / (double)t.around;
  EXPECT_NEAR(nrm[3 * v], std::cos(a), 1e-3);
}

TEST(RuntimeExport, ModelWithoutModesIsTheMeanShape) {
  RomParts parts = cylinderRom();
  parts.mode_count = 0;
  parts.modes.clear();
  parts.interp.clear();
  parts.training_coefficients.clear();
  parts.projection_rms.resize(1);
  auto model = openParts(parts);
  ASSERT_TRUE(model);
  auto pos = evalAt(model.get(), {1.2, 1.7});
  EXPECT_EQ(pos, parts.mean);
  std::vector<uint8_t> glb;
  ASSERT_EQ(iq_write_morph_glb(model.get(), std::vector<double>{1.2, 1.7}.data(), 2, nullptr, appendSink, &glb), IQ_OK);
  auto g = loadGlb(glb);
  EXPECT_TRUE(g.meshes[0].primitives[0].targets.empty());
}
