#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "rom/rom_build.h"
#include "quads/quad_mesh_io.h"
#include "rom/rom_file.h"
#include "rom/validation.h"
#include "rom_test_families.h"

using namespace isoquad;
using namespace isoquad::rom;

namespace {

const std::vector<std::string> kCylNames = {"radius", "height"};

QuadMesh cylinderAt(const Eigen::VectorXd& p) { return fam::cylinder(p(0), p(1)); }

Rom cylinderRom(const RomOptions& o, int n = 9) {
  Eigen::MatrixXd P = fam::randomPoints(n, Eigen::Vector2d(1, 2), Eigen::Vector2d(3, 5), 17);
  Progress quiet;
  return buildRom(fam::snapshotsOf(P, cylinderAt), kCylNames, P, o, quiet);
}

double maxError(const Rom& rom, const Eigen::VectorXd& p) {
  return (predictPositions(rom, p) - fam::flatPositions(cylinderAt(p))).cwiseAbs().maxCoeff();
}

}  // namespace

TEST(Rom, ExactFamilyIsReproducedToRoundOffByKrigingAndRbf) {
  // Positions linear in (radius, height): 2 modes whose coefficients the linear trend / tail
  // represents exactly, so held-out instances come out to round-off.
  RomOptions kr;
  kr.truncation.modes = 4;  // more than the rank: capped at 2
  RomOptions rbf = kr;
  rbf.interpolation = InterpolationKind::Rbf;
  for (const RomOptions& o : {kr, rbf}) {
    Rom rom = cylinderRom(o);
    EXPECT_EQ(rom.modeCount(), 2);
    for (const Eigen::Vector2d& p : {Eigen::Vector2d(1.5, 2.5), Eigen::Vector2d(2.9, 4.1), Eigen::Vector2d(2, 3)})
      EXPECT_LT(maxError(rom, p), 1e-10) << p.transpose();
    EXPECT_LT(rom.errors.loo_rms_length, 1e-10);
    EXPECT_LT(rom.errors.truncation_rms, 1e-10);
    EXPECT_NEAR(rom.errors.captured_energy, 1.0, 1e-12);
  }
}

TEST(Rom, ConstantTrendIsNotExactButItsLeaveOneOutSaysSo) {
  RomOptions o;
  o.kriging.trend = Trend::Constant;
  Rom rom = cylinderRom(o);
  // Not representable exactly: the LOO estimate must see an error, and the held-out error
  // has the same order of magnitude.
  EXPECT_GT(rom.errors.loo_rms_length, 1e-8);
  const double held_out = maxError(rom, Eigen::Vector2d(1.7, 4.4));
  EXPECT_LT(held_out, 100 * rom.errors.loo_max_length + 1e-9);
}

TEST(Rom, LeaveOneOutEqualsRebuildingPodAndInterpolantsWithoutEachInstance) {
  // Brute force with the same (fixed) hyperparameters: BDCSVD of the other snapshots, each
  // mode refitted, prediction at the left-out point. Must equal the Gram-space closed form.
  Eigen::MatrixXd P = fam::randomPoints(14, Eigen::Vector3d(0.2, 0.3, 0), Eigen::Vector3d(1, 0.7, 1), 3);
  auto make = [](const Eigen::VectorXd& p) { return fam::bumpSheet(p); };
  Progress quiet;
  for (InterpolationKind kind : {InterpolationKind::Kriging, InterpolationKind::Rbf}) {
    RomOptions o;
    o.truncation.modes = 5;
    o.interpolation = kind;
    Rom rom = buildRom(fam::snapshotsOf(P, make), {"a", "b", "c"}, P, o, quiet);
    ASSERT_EQ(rom.modeCount(), 5);
    const double N = double(rom.vertexCount());
    double sum2 = 0;
    for (Eigen::Index i = 0; i < P.rows(); ++i) {
      Eigen::MatrixXd Pi(P.rows() - 1, 3);
      TrainingSet ti{Eigen::MatrixXd(P.rows() - 1, 3), rom.training.periods};
      for (Eigen::Index r = 0, k = 0; r < P.rows(); ++r)
        if (r != i) Pi.row(k) = P.row(r), ti.points.row(k++) = rom.training.points.row(r);
      Eigen::MatrixXd X = fam::snapshotsOf(Pi, make).matrix;
      Truncation t;
      t.modes = 5;
      Pod pod = computePod(X, PodMethod::Svd, t);
      Eigen::VectorXd pred = pod.mean;
      for (int k = 0; k < 5; ++k) {
        const Interpolant& f = rom.interpolants[size_t(k)];
        const Eigen::VectorXd y = pod.coefficients.col(k);
        Interpolant m = kind == InterpolationKind::Kriging
                            ? fitKrigingFixed(ti, y, f.kernel, f.trend, f.length_scales, f.nugget)
                            : fitRbfFixed(ti, y, f.kernel, f.trend, f.length_scales);
        pred += pod.modes.col(k) * predict(m, ti, rom.training.points.row(i).transpose());
      }
      const Eigen::VectorXd d = pred - fam::flatPositions(make(P.row(i).transpose()));
      double s = 0;
      for (Eigen::Index v = 0; v < d.size() / 3; ++v) s += d.segment<3>(3 * v).squaredNorm();
      EXPECT_NEAR(rom.errors.loo_rms_per_instance(i), std::sqrt(s / N), 1e-7 * rom.errors.bbox_diagonal) << i;
      sum2 += s;
    }
    EXPECT_NEAR(rom.errors.loo_rms_length, std::sqrt(sum2 / (N * double(P.rows()))), 1e-7 * rom.errors.bbox_diagonal);
  }
}

TEST(RomFile, WrittenFilePredictsLikeTheModelInMemory) {
  RomOptions o;
  o.truncation.modes = 5;
  o.length_unit = "mm";
  Eigen::MatrixXd P = fam::randomPoints(16, Eigen::Vector3d(0.2, 0.3, 0), Eigen::Vector3d(1, 0.7, 1), 3);
  Progress quiet;
  Rom rom = buildRom(fam::snapshotsOf(P, [](const Eigen::VectorXd& p) { return fam::bumpSheet(p); }),
                     {"a", "b", "c"}, P, o, quiet);
  rom.provenance = {"isoquad test", "2026-01-01T00:00:00Z", "isoquad rom x", "bump", {{"x.csv", "00"}}};
  const std::string path = std::string(ISOQUAD_TEST_OUT) + "/rom_bump.iqrom";
  writeRomFile(rom, path);
  Rom back = readRomFile(path);
  EXPECT_EQ(back.parameters.size(), 3u);
  EXPECT_EQ(back.parameters[1].name, "b");
  EXPECT_EQ(back.topology.quads, rom.topology.quads);
  EXPECT_EQ(back.length_unit, "mm");
  EXPECT_EQ(back.provenance.inputs.at(0).first, "x.csv");
  EXPECT_DOUBLE_EQ(back.errors.loo_rms_length, rom.errors.loo_rms_length);
  const Eigen::VectorXd p = Eigen::Vector3d(0.5, 0.45, 0.6);
  const Eigen::VectorXd a = predictPositions(rom, p), b = predictPositions(back, p);
  // mean and modes are stored as float: 1e-6 of the shape's size
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-6 * rom.errors.bbox_diagonal);
  EXPECT_LT((predictCoefficients(rom, p) - predictCoefficients(back, p)).norm(), 1e-12);
}

TEST(Validation, HeldOutErrorsEqualTheDirectComputationAndBadTablesAreNamed) {
  Eigen::MatrixXd P = fam::randomPoints(16, Eigen::Vector3d(0.2, 0.3, 0), Eigen::Vector3d(1, 0.7, 1), 3);
  Progress quiet;
  RomOptions o;
  o.truncation.modes = 5;
  Rom rom = buildRom(fam::snapshotsOf(P, [](const Eigen::VectorXd& p) { return fam::bumpSheet(p); }),
                     {"a", "b", "c"}, P, o, quiet);
  const std::string dir = std::string(ISOQUAD_TEST_OUT);
  Eigen::MatrixXd Q = fam::randomPoints(3, Eigen::Vector3d(0.3, 0.35, 0.1), Eigen::Vector3d(0.9, 0.65, 0.9), 8);
  ParamTable t;
  t.csv_path = dir + "/rom_val.csv";
  t.names = {"c", "a", "b"};  // columns matched by name, not position
  t.values.resize(3, 3);
  double sum2 = 0, worst = 0;
  for (int i = 0; i < 3; ++i) {
    const Eigen::VectorXd p = Q.row(i).transpose();
    const QuadMesh truth = fam::bumpSheet(p);
    t.meshes.push_back(dir + "/rom_val_" + std::to_string(i) + ".obj");
    writeQuadMesh(t.meshes.back(), truth);
    t.values.row(i) << p(2), p(0), p(1);
    const Eigen::VectorXd d = predictPositions(rom, p) - fam::flatPositions(truth);
    for (Eigen::Index v = 0; v < d.size() / 3; ++v) {
      sum2 += d.segment<3>(3 * v).squaredNorm();
      worst = std::max(worst, d.segment<3>(3 * v).norm());
    }
  }
  ValidationResult r = validateRom(rom, t, quiet);
  EXPECT_NEAR(r.rms_all, std::sqrt(sum2 / double(3 * rom.vertexCount())), 1e-12);
  EXPECT_NEAR(r.max_all, worst, 1e-12);
  EXPECT_GT(r.rms_all, 0);
  EXPECT_EQ(r.extrapolated, 0u);

  t.names = {"c", "a", "x"};
  try {
    validateRom(rom, t, quiet);
    FAIL() << "no error for a missing parameter";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("rom_val.csv: no column for the ROM's parameter 'b'"), std::string::npos);
  }
  t.names = {"c", "a", "b"};
  writeQuadMesh(t.meshes[1], fam::bumpSheet(Eigen::Vector3d(0.5, 0.5, 0.5), 9));
  EXPECT_THROW(validateRom(rom, t, quiet), std::runtime_error);
}
