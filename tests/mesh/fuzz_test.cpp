// Never a crash: every format, truncated at many lengths, with bytes flipped, and random
// garbage. Each attempt must either load (and be analysable) or throw MeshError.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>

#include "mesh/inspect_mesh.h"
#include "mesh/mesh_error.h"
#include "support/shapes.h"

using namespace isoquad;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// Returns "ok", "error" (MeshError) or "other: ..." (anything else, a test failure).
std::string attempt(const std::string& path) {
  InspectOptions opt;
  opt.load.repair = true;  // exercise the repair code on broken input too
  try {
    MeshSummary s = inspectMesh(path, opt);
    return "ok";
  } catch (const MeshError&) {
    return "error";
  } catch (const std::exception& e) {
    return std::string("other: ") + e.what();
  }
}

class Fuzz : public testing::TestWithParam<std::pair<const char*, bool>> {};

}  // namespace

TEST_P(Fuzz, CorruptedFilesNeverCrash) {
  const std::string name = GetParam().first;
  const bool binary = GetParam().second;
  const std::string good = testing::TempDir() + "fuzz_good_" + (binary ? "b_" : "a_") + name;
  const std::string bad = testing::TempDir() + "fuzz_bad_" + (binary ? "b_" : "a_") + name;
  ASSERT_TRUE(test::writeMesh(test::makeCube(1), good, binary));
  const std::string bytes = slurp(good);
  ASSERT_EQ(attempt(good), "ok");
  std::mt19937 rng(20261212);
  size_t errors = 0, tries = 0;
  auto run = [&](const std::string& content, const std::string& what) {
    ASSERT_TRUE(test::writeBytes(bad, content));
    std::string r = attempt(bad);
    EXPECT_TRUE(r == "ok" || r == "error") << name << " " << what << ": " << r;
    errors += r == "error";
    ++tries;
  };
  // Truncations: every length near the start and end, and a spread in between.
  for (size_t n = 0; n < bytes.size(); n += (n < 100 || n + 100 > bytes.size()) ? 1 : 17)
    run(bytes.substr(0, n), "truncated to " + std::to_string(n));
  // Random byte flips and insertions of digits/separators.
  for (int t = 0; t < 150; ++t) {
    std::string c = bytes;
    int edits = 1 + int(rng() % 8);
    for (int e = 0; e < edits; ++e) {
      size_t at = rng() % c.size();
      switch (rng() % 3) {
        case 0: c[at] = char(rng() % 256); break;
        case 1: c[at] = "0123456789-.e ,/\n"[rng() % 17]; break;
        default: c.insert(at, std::to_string(int(rng() % 2000000) - 1000000)); break;
      }
    }
    run(c, "edit " + std::to_string(t));
  }
  // Pure garbage of a few sizes.
  for (size_t n : {1, 10, 84, 200, 5000}) {
    std::string c(n, '\0');
    for (auto& ch : c) ch = char(rng() % 256);
    run(c, "garbage " + std::to_string(n));
  }
  EXPECT_GT(errors, tries / 4) << "most corrupted files must be refused";
  std::remove(good.c_str());
  std::remove(bad.c_str());
}

INSTANTIATE_TEST_SUITE_P(Formats, Fuzz,
                         testing::Values(std::make_pair("c.stl", true), std::make_pair("c.stl", false),
                                         std::make_pair("c.obj", false), std::make_pair("c.off", false),
                                         std::make_pair("c.ply", false),
                                         std::make_pair("c.ply", true), std::make_pair("c.glb", true),
                                         std::make_pair("c.gltf", false)),
                         [](const auto& info) {
                           std::string n = std::string(info.param.second ? "binary_" : "ascii_") + info.param.first;
                           for (auto& ch : n) if (ch == '.') ch = '_';
                           return n;
                         });
