// glTF / OBJ exports, read back with tinygltf: geometry matches eval in the model's frame and
// in glTF's (+Y up, metres), morph targets start at the design centre and rebuild the family
// with weights in [0,1]. The GLBs are also left in ISOQUAD_TEST_OUT/runtime for the Khronos
// validator tests.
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

iq_export_options modelFrame() {
  iq_export_options o = {};
  o.frame = IQ_FRAME_MODEL;
  return o;
}

// The glTF frame written independently of the runtime: +Z up in mm to +Y up in metres.
std::vector<float> zUpMillimetresToGltf(const std::vector<float>& p, float scale = 0.001f) {
  std::vector<float> out(p.size());
  for (size_t i = 0; i < p.size(); i += 3) {
    out[i] = scale * p[i];
    out[i + 1] = scale * p[i + 2];
    out[i + 2] = -scale * p[i + 1];
  }
  return out;
}

void expectNear(const std::vector<float>& a, const std::vector<float>& b, double tol) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], tol) << "at float " << i;
}

std::vector<float> evalNormals(const iq_model* m, const std::vector<double>& p, iq_range_policy policy = IQ_RANGE_CLAMP) {
  std::vector<float> pos(3 * iq_vertex_count(m)), nrm(pos.size());
  iq_eval_options o = {policy};
  EXPECT_EQ(iq_eval(m, p.data(), p.size(), &o, pos.data(), pos.size(), nrm.data(), nrm.size(), nullptr), IQ_OK);
  return nrm;
}

// base + sum_t w_t target_t for an accessor kind ("POSITION" or "NORMAL") with the mesh's weights.
std::vector<float> morphed(const tinygltf::Model& g, const std::string& attribute, const std::vector<double>& w) {
  const auto& prim = g.meshes[0].primitives[0];
  auto out = floats(g, prim.attributes.at(attribute));
  for (size_t t = 0; t < prim.targets.size(); ++t) {
    auto d = floats(g, prim.targets[t].at(attribute));
    for (size_t i = 0; i < d.size(); ++i) out[i] += (float)w[t] * d[i];
  }
  return out;
}

}  // namespace

TEST(RuntimeExport, GlbOfOneGeometryMatchesEval) {
  RomParts parts = twistRom();
  auto model = openParts(parts);
  const double p[2] = {1.3, 0.9};
  const iq_export_options o = modelFrame();
  std::vector<uint8_t> glb;
  ASSERT_EQ(iq_write_glb(model.get(), p, 2, &o, appendSink, &glb), IQ_OK);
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
  EXPECT_EQ(g.nodes[0].extras.Get("frame").Get<std::string>(), "model");
  // A PBR metallic-roughness material on the primitive.
  ASSERT_EQ(g.materials.size(), 1u);
  EXPECT_EQ(prim.material, 0);
  EXPECT_EQ(g.materials[0].pbrMetallicRoughness.baseColorFactor.size(), 4u);
  EXPECT_TRUE(g.materials[0].doubleSided);
}

// Default frame: +Y up in metres, the CAD model being +Z up in mm; the extras say how to go back.
TEST(RuntimeExport, GlbIsYUpInMetresByDefault) {
  auto model = openParts(twistRom());
  const double p[2] = {1.3, 0.9};
  std::vector<uint8_t> glb;
  ASSERT_EQ(iq_write_glb(model.get(), p, 2, nullptr, appendSink, &glb), IQ_OK);
  auto g = loadGlb(glb);
  const auto& prim = g.meshes[0].primitives[0];
  const auto model_pos = evalAt(model.get(), {1.3, 0.9});
  expectNear(floats(g, prim.attributes.at("POSITION")), zUpMillimetresToGltf(model_pos), 1e-9);
  expectNear(floats(g, prim.attributes.at("NORMAL")), zUpMillimetresToGltf(evalNormals(model.get(), {1.3, 0.9}), 1), 1e-7);
  const auto& x = g.nodes[0].extras;
  EXPECT_EQ(x.Get("frame").Get<std::string>(), "glTF");
  EXPECT_EQ(x.Get("lengthUnit").Get<std::string>(), "mm");
  EXPECT_DOUBLE_EQ(x.Get("metresPerUnit").GetNumberAsDouble(), 0.001);
  EXPECT_EQ(x.Get("modelUpAxis").Get<std::string>(), "+Z");
  // toModelMatrix (column-major) maps the file's positions back to the model's.
  const auto& mat = x.Get("toModelMatrix");
  ASSERT_EQ(mat.ArrayLen(), 16u);
  auto file_pos = floats(g, prim.attributes.at("POSITION"));
  for (size_t v = 0; v < file_pos.size(); v += 3)
    for (int r = 0; r < 3; ++r) {
      double back = mat.Get(12 + r).GetNumberAsDouble();
      for (int c = 0; c < 3; ++c) back += mat.Get(4 * c + r).GetNumberAsDouble() * file_pos[v + c];
      EXPECT_NEAR(back, model_pos[v + r], 1e-5);
    }
  writeFile(outDir() + "/api_single.glb", glb);
}

TEST(RuntimeExport, FrameOptions) {
  const double p[2] = {1.3, 0.9};
  auto model = openParts(twistRom());
  const auto model_pos = evalAt(model.get(), {1.3, 0.9});
  EXPECT_DOUBLE_EQ(iq_metres_per_length_unit(model.get()), 0.001);
  // Already +Y up: only the unit changes.
  iq_export_options o = {};
  o.model_up = IQ_UP_Y;
  std::vector<uint8_t> glb;
  ASSERT_EQ(iq_write_glb(model.get(), p, 2, &o, appendSink, &glb), IQ_OK);
  auto g = loadGlb(glb);
  auto pos = floats(g, g.meshes[0].primitives[0].attributes.at("POSITION"));
  for (size_t i = 0; i < pos.size(); ++i) EXPECT_NEAR(pos[i], 0.001f * model_pos[i], 1e-9);
  // The caller's scale overrides the unit's.
  o = {};
  o.metres_per_unit = 0.0254;
  glb.clear();
  ASSERT_EQ(iq_write_glb(model.get(), p, 2, &o, appendSink, &glb), IQ_OK);
  g = loadGlb(glb);
  expectNear(floats(g, g.meshes[0].primitives[0].attributes.at("POSITION")), zUpMillimetresToGltf(model_pos, 0.0254f), 1e-7);
  // A ROM with no known unit is rotated, not scaled, and the file says so.
  RomParts unitless = twistRom();
  unitless.length_unit = "";
  auto bare = openParts(unitless);
  EXPECT_EQ(iq_metres_per_length_unit(bare.get()), 0.0);
  glb.clear();
  ASSERT_EQ(iq_write_glb(bare.get(), p, 2, nullptr, appendSink, &glb), IQ_OK);
  g = loadGlb(glb);
  expectNear(floats(g, g.meshes[0].primitives[0].attributes.at("POSITION")), zUpMillimetresToGltf(model_pos, 1), 1e-6);
  EXPECT_TRUE(g.nodes[0].extras.Has("note"));
  EXPECT_DOUBLE_EQ(g.nodes[0].extras.Get("metresPerUnit").GetNumberAsDouble(), 1);
  // Out-of-range options are refused before anything is written.
  for (int bad = 0; bad < 3; ++bad) {
    o = {};
    if (bad == 0) std::memset(&o.frame, 0x7f, sizeof o.frame);
    if (bad == 1) std::memset(&o.model_up, 0x7f, sizeof o.model_up);
    if (bad == 2) o.metres_per_unit = -1;
    glb.clear();
    EXPECT_EQ(iq_write_glb(model.get(), p, 2, &o, appendSink, &glb), IQ_ERR_ARGUMENT);
    EXPECT_EQ(iq_write_morph_glb(model.get(), p, 2, &o, appendSink, &glb), IQ_ERR_ARGUMENT);
    EXPECT_TRUE(glb.empty());
  }
}

TEST(RuntimeExport, MorphTargetsRebuildTheFamilyWithWeightsInZeroOne) {
  RomParts parts = twistRom();
  auto model = openParts(parts);
  const size_t K = parts.mode_count;
  const double p[2] = {1.8, 0.2};
  iq_export_options o = modelFrame();
  o.animate = 1;
  o.animate_parameter = 1;
  o.keyframes = 17;
  std::vector<uint8_t> glb;
  ASSERT_EQ(iq_write_morph_glb(model.get(), p, 2, &o, appendSink, &glb), IQ_OK);
  auto g = loadGlb(glb);
  const auto& mesh = g.meshes[0];
  const auto& prim = mesh.primitives[0];
  ASSERT_EQ(prim.targets.size(), 2 * K);
  ASSERT_EQ(mesh.weights.size(), 2 * K);
  ASSERT_TRUE(mesh.extras.Has("targetNames"));
  ASSERT_EQ(mesh.extras.Get("targetNames").ArrayLen(), 2 * K);
  EXPECT_EQ(mesh.extras.Get("targetNames").Get(0).Get<std::string>(), "mode1+");
  EXPECT_EQ(mesh.extras.Get("targetNames").Get(1).Get<std::string>(), "mode1-");
  EXPECT_EQ(mesh.extras.Get("targets").Get(3).Get("side").Get<std::string>(), "-");
  // The base (all weights 0) is the design centre: every parameter at its default.
  std::vector<double> centre(2);
  ASSERT_EQ(iq_default_parameters(model.get(), centre.data(), 2), IQ_OK);
  EXPECT_EQ(floats(g, prim.attributes.at("POSITION")), evalAt(model.get(), centre));
  // base + sum_t w_t target_t is the geometry at p; one side of each pair at most.
  for (size_t k = 0; k < K; ++k) {
    EXPECT_GE(mesh.weights[2 * k], 0.0);
    EXPECT_LE(mesh.weights[2 * k], 1.0);
    EXPECT_GE(mesh.weights[2 * k + 1], 0.0);
    EXPECT_LE(mesh.weights[2 * k + 1], 1.0);
    EXPECT_EQ(mesh.weights[2 * k] * mesh.weights[2 * k + 1], 0.0);
    ASSERT_TRUE(prim.targets[2 * k].count("NORMAL"));
  }
  expectNear(morphed(g, "POSITION", mesh.weights), evalAt(model.get(), {1.8, 0.2}), 1e-4);
  // Animation: one weights channel, 17 keyframes, every weight in [0,1].
  ASSERT_EQ(g.animations.size(), 1u);
  EXPECT_EQ(g.animations[0].name, "twist");
  EXPECT_EQ(g.animations[0].channels[0].target_path, "weights");
  auto times = floats(g, g.animations[0].samplers[0].input);
  auto w = floats(g, g.animations[0].samplers[0].output);
  EXPECT_EQ(times.size(), 17u);
  EXPECT_EQ(w.size(), 17 * 2 * K);
  for (float x : w) {
    EXPECT_GE(x, 0.0f);
    EXPECT_LE(x, 1.0f);
  }
  writeFile(outDir() + "/api_morph.glb", glb);
}

// Angle in degrees between `n` (renormalised) and the unit normal `exact` of vertex v.
double normalAngle(const std::vector<float>& n, const std::vector<float>& exact, size_t v) {
  const double len = std::sqrt(n[v] * n[v] + n[v + 1] * n[v + 1] + n[v + 2] * n[v + 2]);
  const double dot = (n[v] * exact[v] + n[v + 1] * exact[v + 1] + n[v + 2] * exact[v + 2]) / len;
  return std::acos(std::min(1.0, dot)) * 180 / M_PI;
}

// In the default frame the morph GLB rebuilds the glTF-frame geometry. Its normals, blended
// and renormalised as a viewer shades them, are exact at each target's full weight and closer
// to the exact normals everywhere than the base's normals alone.
TEST(RuntimeExport, MorphInGltfFrameRebuildsPositionsAndNormals) {
  auto model = openParts(twistRom());
  const size_t K = iq_mode_count(model.get());
  double worst = 0, worst_without = 0;
  bool checked_targets = false;
  for (const auto& pt : gridPoints(twistParams(), 5)) {
    std::vector<uint8_t> glb;
    ASSERT_EQ(iq_write_morph_glb(model.get(), pt.data(), 2, nullptr, appendSink, &glb), IQ_OK);
    auto g = loadGlb(glb);
    const auto& w = g.meshes[0].weights;
    expectNear(morphed(g, "POSITION", w), zUpMillimetresToGltf(evalAt(model.get(), pt)), 1e-7);
    auto n = morphed(g, "NORMAL", w);
    auto base = floats(g, g.meshes[0].primitives[0].attributes.at("NORMAL"));
    auto exact = zUpMillimetresToGltf(evalNormals(model.get(), pt), 1);
    for (size_t v = 0; v < n.size(); v += 3) {
      worst = std::max(worst, normalAngle(n, exact, v));
      worst_without = std::max(worst_without, normalAngle(base, exact, v));
    }
    if (checked_targets) continue;  // the targets are the same in every file
    checked_targets = true;
    // Each target alone at weight 1: the runtime's normals at that coefficient vector.
    const auto& targets = g.meshes[0].extras.Get("targets");
    for (size_t t = 0; t < 2 * K; ++t) {
      std::vector<double> c(K), one(2 * K, 0.0);
      for (size_t k = 0; k < K; ++k) c[k] = targets.Get(int(2 * k)).Get("coefficientAtWeight0").GetNumberAsDouble();
      c[t / 2] = targets.Get(int(t)).Get("coefficientAtWeight1").GetNumberAsDouble();
      one[t] = 1;
      std::vector<float> pos(base.size()), nrm(base.size());
      ASSERT_EQ(iq_eval_from_coefficients(model.get(), c.data(), K, pos.data(), pos.size(), nrm.data(), nrm.size()), IQ_OK);
      auto full = morphed(g, "NORMAL", one);
      auto expected = zUpMillimetresToGltf(nrm, 1);
      // 0.1 degree: float rounding of unit vectors alone gives acos differences of ~0.02 degree.
      for (size_t v = 0; v < full.size(); v += 3) EXPECT_LT(normalAngle(full, expected, v), 0.1) << "target " << t;
    }
  }
  EXPECT_LT(worst, worst_without);
  std::printf("worst normal error over a 5x5 grid: %.3g degrees blended, %.3g degrees with the base's normals\n",
              worst, worst_without);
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
