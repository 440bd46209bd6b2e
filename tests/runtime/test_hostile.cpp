// Untrusted files: truncated, bit-flipped and hostile ROMs get a clear error, never a crash
// or an out-of-bounds read (these tests also run under ASan + UBSan).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <random>

#include "support/families.h"
#include "support/open_rom.h"

using namespace isoquad::test;

namespace {

// Opens `parts`, expects failure with `status` and a message containing `words`.
void expectRejected(const RomParts& parts, iq_status status, const char* words) {
  auto bytes = serializeRom(parts);
  iq_model* m = nullptr;
  iq_error err;
  EXPECT_EQ(iq_open_memory(bytes.data(), bytes.size(), nullptr, &m, &err), status) << err.message;
  EXPECT_EQ(m, nullptr);
  EXPECT_EQ(err.status, status);
  EXPECT_NE(std::strstr(err.message, words), nullptr) << "message: " << err.message;
}

// Exercises every read path of an opened model (the point of opening a fuzzed buffer).
void exercise(const iq_model* m) {
  std::vector<double> p(iq_parameter_count(m));
  iq_default_parameters(m, p.data(), p.size());
  std::vector<float> pos(3 * iq_vertex_count(m)), nrm(pos.size());
  iq_eval(m, p.data(), p.size(), nullptr, pos.data(), pos.size(), nrm.data(), nrm.size(), nullptr);
  iq_uncertainty u;
  iq_eval_uncertainty(m, p.data(), p.size(), nullptr, &u, nullptr);
  auto sink = [](void*, const void*, size_t) { return 1; };
  iq_write_obj(m, p.data(), p.size(), nullptr, sink, nullptr);
  iq_write_glb(m, p.data(), p.size(), nullptr, sink, nullptr);
}

}  // namespace

TEST(RuntimeHostile, EveryTruncationIsRejected) {
  // The integrity trailer ends the file, so no prefix can pass for a whole ROM, whether the
  // checksum is computed or skipped.
  auto bytes = serializeRom(cylinderRom());
  iq_open_options skip = {};
  skip.skip_checksum = 1;
  for (size_t len = 0; len < bytes.size(); ++len) {
    std::vector<uint8_t> cut(bytes.begin(), bytes.begin() + (long)len);
    for (const iq_open_options* o : {(const iq_open_options*)nullptr, (const iq_open_options*)&skip}) {
      iq_model* m = nullptr;
      iq_error err;
      iq_status s = iq_open_memory(cut.empty() ? bytes.data() : cut.data(), len, o, &m, &err);
      ASSERT_NE(s, IQ_OK) << "prefix of " << len << " bytes opened";
      ASSERT_EQ(m, nullptr);
    }
  }
}

TEST(RuntimeHostile, BitFlipsFailCleanlyOrStillEvaluateSafely) {
  // skip_checksum: the CRC would refuse every flip (test_integrity.cpp); without it the
  // Verifier and the semantic checks must still stop whatever could crash.
  auto bytes = serializeRom(cylinderRom());
  iq_open_options skip = {};
  skip.skip_checksum = 1;
  std::mt19937 rng(1234);
  int opened = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    auto bad = bytes;
    const int flips = 1 + trial % 3;
    for (int f = 0; f < flips; ++f) bad[rng() % bad.size()] ^= (uint8_t)(1u << (rng() % 8));
    iq_model* m = nullptr;
    iq_error err;
    iq_status s = iq_open_memory(bad.data(), bad.size(), &skip, &m, &err);
    if (s == IQ_OK) {
      ++opened;
      exercise(m);
      iq_close(m);
    } else {
      EXPECT_EQ(m, nullptr);
      EXPECT_GT(std::strlen(err.message), 0u);
    }
  }
  // Flips inside float payloads keep the file valid; the test must have hit both branches.
  EXPECT_GT(opened, 0);
  EXPECT_LT(opened, 3000);
}

TEST(RuntimeHostile, WrongIdentifierOrVersion) {
  auto bytes = serializeRom(cylinderRom());
  bytes[4] = 'X';
  iq_model* m = nullptr;
  iq_error err;
  EXPECT_EQ(iq_open_memory(bytes.data(), bytes.size(), nullptr, &m, &err), IQ_ERR_FORMAT);
  EXPECT_NE(std::strstr(err.message, "identifier"), nullptr);
  RomParts p = cylinderRom();
  p.format_major = 2;
  expectRejected(p, IQ_ERR_VERSION, "format_major 2");
}

TEST(RuntimeHostile, HugeCountsAreRejected) {
  RomParts p = cylinderRom();
  p.vertex_count = 1u << 30;
  expectRejected(p, IQ_ERR_INVALID, "vertex_count");
  p = cylinderRom();
  p.vertex_count = 0xFFFFFFFFu;
  expectRejected(p, IQ_ERR_INVALID, "vertex_count");
  p = cylinderRom();
  p.mode_count = 0xFFFFFFFFu;
  expectRejected(p, IQ_ERR_INVALID, "mode_count");
  p = cylinderRom();
  p.snapshot_count = 0xFFFFFFF0u;
  expectRejected(p, IQ_ERR_INVALID, "training_points");
  p = cylinderRom();
  p.mode_count = p.snapshot_count + 1;
  expectRejected(p, IQ_ERR_INVALID, "exceeds snapshot_count");
}

TEST(RuntimeHostile, OutOfRangeIndicesAreRejected) {
  RomParts p = cylinderRom();
  p.quads[17] = p.vertex_count;
  expectRejected(p, IQ_ERR_INVALID, "connectivity.quads");
  p = cylinderRom();
  p.quads.pop_back();
  expectRejected(p, IQ_ERR_INVALID, "multiple of 4");
  p = cylinderRom();
  p.triangles = {0, 1, 0xFFFFFFFFu};
  expectRejected(p, IQ_ERR_INVALID, "connectivity.triangles");
  p = cylinderRom();
  p.sharp_edges = {0, p.vertex_count};
  expectRejected(p, IQ_ERR_INVALID, "sharp_edges");
  p = cylinderRom();
  p.quad_patch = {1, 2, 3};
  expectRejected(p, IQ_ERR_INVALID, "quad_patch");
}

TEST(RuntimeHostile, NonFiniteOrInvalidNumbersAreRejected) {
  RomParts p = cylinderRom();
  p.mean[5] = NAN;
  expectRejected(p, IQ_ERR_INVALID, "mean");
  p = cylinderRom();
  p.modes[3] = INFINITY;
  expectRejected(p, IQ_ERR_INVALID, "modes");
  p = cylinderRom();
  p.interp[1].alpha[2] = NAN;
  expectRejected(p, IQ_ERR_INVALID, "modes[1].alpha");
  p = cylinderRom();
  p.interp[0].length_scales[1] = 0;
  expectRejected(p, IQ_ERR_INVALID, "length_scales[1]");
  p = cylinderRom();
  p.interp[0].length_scales[0] = -1;
  expectRejected(p, IQ_ERR_INVALID, "length_scales[0]");
  p = cylinderRom();
  p.interp[0].length_scales[0] = 1e-320;  // 1/l overflows
  expectRejected(p, IQ_ERR_INVALID, "length_scales[0]");
  p = cylinderRom();
  p.interp[0].sigma2 = -1;
  expectRejected(p, IQ_ERR_INVALID, "sigma2");
  p = cylinderRom();
  p.params[0].max = p.params[0].min;
  expectRejected(p, IQ_ERR_INVALID, "range");
  p = cylinderRom();
  p.params[1].default_value = 7;
  expectRejected(p, IQ_ERR_INVALID, "default 7");
  p = cylinderRom();
  p.params[1].name = "radius";
  expectRejected(p, IQ_ERR_INVALID, "used twice");
  p = cylinderRom();
  p.singular_values = {1, 2, 3};
  expectRejected(p, IQ_ERR_INVALID, "singular_values");
  p = cylinderRom();
  p.captured_energy = 3;
  expectRejected(p, IQ_ERR_INVALID, "captured_energy");
}

TEST(RuntimeHostile, InconsistentLengthsAreRejected) {
  RomParts p = cylinderRom();
  p.mean.pop_back();
  expectRejected(p, IQ_ERR_INVALID, "mean");
  p = cylinderRom();
  p.interp.pop_back();
  expectRejected(p, IQ_ERR_INVALID, "interpolation.modes");
  p = cylinderRom();
  p.interp[0].beta.push_back(1);
  expectRejected(p, IQ_ERR_INVALID, "beta");
  p = cylinderRom();
  p.interp[1].r_inverse.pop_back();
  expectRejected(p, IQ_ERR_INVALID, "r_inverse");
  p = cylinderRom();
  p.training_points.pop_back();
  expectRejected(p, IQ_ERR_INVALID, "training_points");
  p = cylinderRom();
  p.params.clear();
  expectRejected(p, IQ_ERR_INVALID, "no parameter");
  p = cylinderRom();
  p.projection_rms.push_back(0);
  expectRejected(p, IQ_ERR_INVALID, "projection_rms");
  p = cylinderRom();
  p.interp[0].kernel = (isoquad::fb::KernelKind)200;
  expectRejected(p, IQ_ERR_INVALID, "unknown kernel");
  p = cylinderRom();
  p.interp[0].kernel = isoquad::fb::KernelKind::ThinPlateSpline;  // not a correlation
  expectRejected(p, IQ_ERR_INVALID, "kriging needs");
}

TEST(RuntimeHostile, FilesThatAreNotRoms) {
  const std::string dir = ISOQUAD_TEST_OUT;
  iq_model* m = nullptr;
  iq_error err;
  EXPECT_EQ(iq_open_file((dir + "/does-not-exist.iqrom").c_str(), nullptr, &m, &err), IQ_ERR_IO);
  EXPECT_NE(std::strstr(err.message, "does-not-exist.iqrom"), nullptr);
  EXPECT_EQ(iq_open_file(dir.c_str(), nullptr, &m, &err), IQ_ERR_IO);
  const std::string empty = dir + "/empty.iqrom";
  { std::ofstream(empty.c_str()); }
  EXPECT_EQ(iq_open_file(empty.c_str(), nullptr, &m, &err), IQ_ERR_FORMAT);
  const std::string text = dir + "/text.iqrom";
  { std::ofstream(text.c_str()) << "this is not a flatbuffer at all, just some text\n"; }
  EXPECT_EQ(iq_open_file(text.c_str(), nullptr, &m, &err), IQ_ERR_FORMAT);
  EXPECT_NE(std::strstr(err.message, "text.iqrom"), nullptr);
  EXPECT_EQ(iq_open_file(nullptr, nullptr, &m, &err), IQ_ERR_NULL);
  EXPECT_EQ(iq_open_file(empty.c_str(), nullptr, nullptr, &err), IQ_ERR_NULL);
  EXPECT_EQ(iq_open_memory(nullptr, 10, nullptr, &m, nullptr), IQ_ERR_NULL);
  EXPECT_EQ(m, nullptr);
  iq_close(nullptr);
}

TEST(RuntimeHostile, BorrowedMemoryMustBeAligned) {
  auto bytes = serializeRom(cylinderRom());
  std::vector<uint8_t> shifted(bytes.size() + 32);
  uint8_t* base = shifted.data() + (16 - (uintptr_t)shifted.data() % 16) % 16;
  std::memcpy(base + 1, bytes.data(), bytes.size());
  iq_open_options o = {};
  o.borrow_memory = 1;
  iq_model* m = nullptr;
  EXPECT_EQ(iq_open_memory(base + 1, bytes.size(), &o, &m, nullptr), IQ_ERR_ARGUMENT);
  std::memcpy(base, bytes.data(), bytes.size());
  ASSERT_EQ(iq_open_memory(base, bytes.size(), &o, &m, nullptr), IQ_OK);
  iq_close(m);
}

TEST(RuntimeHostile, OpenFromFileMatchesOpenFromMemory) {
  auto bytes = serializeRom(twistRom());
  const std::string path = std::string(ISOQUAD_TEST_OUT) + "/hostile_twist.iqrom";
  ASSERT_TRUE(writeFile(path, bytes));
  iq_model* f = nullptr;
  ASSERT_EQ(iq_open_file(path.c_str(), nullptr, &f, nullptr), IQ_OK);
  auto mem = openBytes(bytes);
  EXPECT_EQ(evalAt(f, {1.3, 0.2}), evalAt(mem.get(), {1.3, 0.2}));
  iq_close(f);
}
