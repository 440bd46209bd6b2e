// Slow (20 full ROM builds with hyperparameter optimisation: ~1 min under ASan/Debug), so
// its own executable labelled nosan.
#include <cstdio>

#include <gtest/gtest.h>

#include "rom/rom_build.h"
#include "rom_test_families.h"

using namespace isoquad;
using namespace isoquad::rom;

TEST(Rom, LeaveOneOutTracksAFullRebuildWithReoptimisedHyperparameters) {
  // The stored LOO reuses the full model's hyperparameters; a fully independent LOO also
  // re-optimises them. The two must stay close (measured: within 3 %).
  Eigen::MatrixXd P = fam::randomPoints(20, Eigen::Vector3d(0.2, 0.3, 0), Eigen::Vector3d(1, 0.7, 1), 12);
  auto make = [](const Eigen::VectorXd& p) { return fam::bumpSheet(p); };
  Progress quiet;
  RomOptions o;
  o.truncation.modes = 6;
  o.threads = 1;
  Rom rom = buildRom(fam::snapshotsOf(P, make), {"a", "b", "c"}, P, o, quiet);
  double sum2 = 0;
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    Eigen::MatrixXd Pi(P.rows() - 1, P.cols());
    for (Eigen::Index r = 0, k = 0; r < P.rows(); ++r)
      if (r != i) Pi.row(k++) = P.row(r);
    Rom ri = buildRom(fam::snapshotsOf(Pi, make), {"a", "b", "c"}, Pi, o, quiet);
    const Eigen::VectorXd p = P.row(i).transpose();
    sum2 += (predictPositions(ri, p) - fam::flatPositions(make(p))).squaredNorm();
  }
  const double brute = std::sqrt(sum2 / double(P.rows() * rom.vertexCount()));
  std::printf("LOO vertex RMS: stored %.6g, full rebuild %.6g\n", rom.errors.loo_rms_length, brute);
  EXPECT_GT(rom.errors.loo_rms_length, 0.8 * brute);
  EXPECT_LT(rom.errors.loo_rms_length, 1.25 * brute);
}
