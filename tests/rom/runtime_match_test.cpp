// The runtime (bindings_c/isoquad.h) evaluating a file the builder wrote must agree with the
// builder's own predictor: the two sides of the formats/isoquad_rom.fbs contract.
#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>
#include <string>

#include <gtest/gtest.h>

#include "isoquad.h"
#include "rom/rom_build.h"
#include "rom/rom_file.h"
#include "rom_test_families.h"

using namespace isoquad;
using namespace isoquad::rom;

namespace {

void checkAgainstRuntime(const Rom& rom, const std::string& name) {
  const std::string path = std::string(ISOQUAD_TEST_OUT) + "/rom_runtime_" + name + ".iqrom";
  writeRomFile(rom, path);
  iq_model* model = nullptr;
  iq_error err{};
  ASSERT_EQ(iq_open_file(path.c_str(), nullptr, &model, &err), IQ_OK) << err.message;
  ASSERT_EQ(iq_mode_count(model), size_t(rom.modeCount()));
  ASSERT_EQ(iq_vertex_count(model), rom.vertexCount());
  Eigen::MatrixXd P = fam::randomPoints(5, Eigen::Vector3d(0.25, 0.35, 0.1), Eigen::Vector3d(0.95, 0.65, 0.9), 99);
  const double scale = rom.coefficients.cwiseAbs().maxCoeff();
  iq_eval_options extrapolate{};
  extrapolate.range_policy = IQ_RANGE_EXTRAPOLATE;  // the points may leave the sampled box a little
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    const Eigen::VectorXd p = P.row(i).transpose();
    const Eigen::VectorXd c = predictCoefficients(rom, p), x = predictPositions(rom, p);
    std::vector<double> rc(size_t(rom.modeCount()));
    ASSERT_EQ(iq_eval_coefficients(model, p.data(), size_t(p.size()), &extrapolate, rc.data(), rc.size(), nullptr), IQ_OK);
    for (int k = 0; k < rom.modeCount(); ++k) EXPECT_NEAR(rc[size_t(k)], c(k), 1e-5 * scale) << name << " mode " << k;
    std::vector<float> pos(size_t(x.size()));
    ASSERT_EQ(iq_eval(model, p.data(), size_t(p.size()), &extrapolate, pos.data(), pos.size(), nullptr, 0, nullptr), IQ_OK);
    double worst = 0;
    for (Eigen::Index j = 0; j < x.size(); ++j) worst = std::max(worst, std::abs(double(pos[size_t(j)]) - x(j)));
    EXPECT_LT(worst, 1e-5 * rom.errors.bbox_diagonal) << name;
    if (rom.kind == InterpolationKind::Kriging) {
      iq_uncertainty u{};
      ASSERT_EQ(iq_eval_uncertainty(model, p.data(), size_t(p.size()), &extrapolate, &u, nullptr), IQ_OK);
      double s2 = 0, prior = 0;
      for (int k = 0; k < rom.modeCount(); ++k) {
        s2 += predictVariance(rom.interpolants[size_t(k)], rom.training, normalisedPoint(rom, p));
        prior += rom.interpolants[size_t(k)].sigma2;
      }
      // 1 + nugget - r^T Rinv r + u^T G u cancels to a small number when R is ill-conditioned
      // (long length scales): both sides lose the same digits, so compare against the prior
      // variance scale, not the (tiny) result.
      const double runtime_s2 = u.kriging_rms * u.kriging_rms * double(rom.vertexCount());
      EXPECT_NEAR(runtime_s2, s2, 1e-6 * prior) << name << " prior " << prior;
    }
  }
  iq_close(model);
}

Rom bumpRom(const RomOptions& o, unsigned seed) {
  Eigen::MatrixXd P = fam::randomPoints(18, Eigen::Vector3d(0.2, 0.3, 0), Eigen::Vector3d(1, 0.7, 1), seed);
  Progress quiet;
  return buildRom(fam::snapshotsOf(P, [](const Eigen::VectorXd& p) { return fam::bumpSheet(p); }),
                  {"a", "b", "c"}, P, o, quiet);
}

}  // namespace

TEST(RuntimeMatch, KrigingSeMaternAndRbfFilesEvaluateLikeThePredictor) {
  RomOptions se;
  se.truncation.modes = 6;
  RomOptions matern = se;
  matern.kriging.kernel = Kernel::Matern52;
  matern.kriging.trend = Trend::Constant;
  matern.periods["b"] = 1.0;  // a cyclic parameter, period in parameter units
  RomOptions tps = se;
  tps.interpolation = InterpolationKind::Rbf;
  RomOptions mq = se;
  mq.interpolation = InterpolationKind::Rbf;
  mq.rbf.kernel = Kernel::Multiquadric;
  mq.rbf.trend = Trend::Constant;
  checkAgainstRuntime(bumpRom(se, 3), "se");
  checkAgainstRuntime(bumpRom(matern, 4), "matern_periodic");
  checkAgainstRuntime(bumpRom(tps, 5), "tps");
  checkAgainstRuntime(bumpRom(mq, 6), "mq");
}

// Shared hyperparameters (2 leading modes refitted): the modes that share R store its variance
// data once (Interpolation.shared_*); the runtime evaluates coefficients and variance like the
// predictor, and the builder reads every mode's Rinv back.
TEST(RuntimeMatch, SharedHyperparametersStoreTheVarianceDataOnce) {
  RomOptions shared;
  shared.truncation.modes = 6;
  shared.sharing = HyperparameterSharing::Shared;
  shared.shared_refine_modes = 2;
  const Rom rom = bumpRom(shared, 3);
  checkAgainstRuntime(rom, "shared");
  RomOptions own = shared;
  own.sharing = HyperparameterSharing::PerMode;
  checkAgainstRuntime(bumpRom(own, 3), "per_mode");
  const std::string dir = std::string(ISOQUAD_TEST_OUT) + "/rom_runtime_";
  const auto bytes = [](const std::string& p) { return std::ifstream(p, std::ios::binary | std::ios::ate).tellg(); };
  const long n = long(rom.training.points.rows());
  int sharing_modes = 0;
  for (int k = 0; k < 6; ++k)
    sharing_modes += rom.interpolants[size_t(k)].r_inverse == rom.interpolants[5].r_inverse;
  ASSERT_GE(sharing_modes, 4);  // modes 2..5 at least
  // n x n doubles stored once instead of per sharing mode.
  EXPECT_LE(bytes(dir + "shared.iqrom"), bytes(dir + "per_mode.iqrom") - (sharing_modes - 1) * n * n * 8 + 4096);
  const Rom back = readRomFile(dir + "shared.iqrom");
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(back.interpolants[size_t(k)].r_inverse, rom.interpolants[size_t(k)].r_inverse) << "mode " << k;
    EXPECT_EQ(back.interpolants[size_t(k)].g, rom.interpolants[size_t(k)].g) << "mode " << k;
  }
}

// 16-bit modes: the runtime evaluates the quantized file within the documented bound of the
// float predictor, the file is smaller, and the builder reads the same modes back.
TEST(RuntimeMatch, QuantizedModesStayWithinTheirRoundingBound) {
  RomOptions o;
  o.truncation.modes = 6;
  const Rom rom = bumpRom(o, 5);
  const std::string dir = std::string(ISOQUAD_TEST_OUT) + "/rom_runtime_q16";
  const std::string f32 = dir + "_f32.iqrom", q16 = dir + "_q16.iqrom";
  writeRomFile(rom, f32);
  RomFileOptions quantize;
  quantize.quantize_modes = true;
  writeRomFile(rom, q16, quantize);
  iq_model* model = nullptr;
  iq_error err{};
  ASSERT_EQ(iq_open_file(q16.c_str(), nullptr, &model, &err), IQ_OK) << err.message;
  EXPECT_TRUE(iq_is_quantized(model));
  const Rom back = readRomFile(q16);
  EXPECT_LE((back.modes - rom.modes).cwiseAbs().maxCoeff(), rom.modes.cwiseAbs().maxCoeff() / 32767.0);
  iq_eval_options extrapolate{};
  extrapolate.range_policy = IQ_RANGE_EXTRAPOLATE;
  Eigen::MatrixXd P = fam::randomPoints(4, Eigen::Vector3d(0.25, 0.35, 0.1), Eigen::Vector3d(0.95, 0.65, 0.9), 7);
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    const Eigen::VectorXd p = P.row(i).transpose();
    const Eigen::VectorXd c = predictCoefficients(rom, p), x = predictPositions(rom, p);
    double bound = 1e-5 * rom.errors.bbox_diagonal;
    for (int k = 0; k < rom.modeCount(); ++k) bound += std::abs(c(k)) * rom.modes.col(k).cwiseAbs().maxCoeff() / 65534.0;
    std::vector<float> pos(size_t(x.size()));
    ASSERT_EQ(iq_eval(model, p.data(), size_t(p.size()), &extrapolate, pos.data(), pos.size(), nullptr, 0, nullptr), IQ_OK);
    double worst = 0;
    for (Eigen::Index j = 0; j < x.size(); ++j) worst = std::max(worst, std::abs(double(pos[size_t(j)]) - x(j)));
    EXPECT_LE(worst, bound);
  }
  iq_close(model);
  std::ifstream a(f32, std::ios::binary | std::ios::ate), b(q16, std::ios::binary | std::ios::ate);
  EXPECT_LT(double(b.tellg()), 0.9 * double(a.tellg()));
}

// The builder's writer ends the file with the runtime's integrity trailer: every changed byte
// of a written ROM is refused by the runtime, and the builder's reader refuses a file without
// the trailer (as written before 1.1) saying how to rebuild it.
TEST(RuntimeMatch, EveryChangedByteOfAWrittenRomIsRefused) {
  RomOptions o;
  o.truncation.modes = 2;
  const std::string path = std::string(ISOQUAD_TEST_OUT) + "/rom_runtime_integrity.iqrom";
  writeRomFile(bumpRom(o, 8), path);
  std::ifstream in(path, std::ios::binary);
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), size_t(IQ_TRAILER_SIZE));
  EXPECT_EQ(iq_check_trailer(bytes.data(), bytes.size(), nullptr), IQ_OK);
  for (size_t i = 0; i < bytes.size(); ++i) {
    auto bad = bytes;
    bad[i] ^= 0x20;
    iq_model* m = nullptr;
    const iq_status s = iq_open_memory(bad.data(), bad.size(), nullptr, &m, nullptr);
    ASSERT_NE(s, IQ_OK) << "byte " << i << " of " << bytes.size();
    ASSERT_EQ(m, nullptr);
  }
  const std::string old = std::string(ISOQUAD_TEST_OUT) + "/rom_runtime_no_trailer.iqrom";
  std::ofstream(old, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                             std::streamsize(bytes.size() - IQ_TRAILER_SIZE));
  try {
    readRomFile(old);
    ADD_FAILURE() << "a ROM without trailer was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("older than 1.1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("isoquad rom"), std::string::npos) << e.what();
  }
  EXPECT_EQ(readRomFile(path).modeCount(), 2);
}
