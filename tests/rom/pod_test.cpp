#include <gtest/gtest.h>

#include "rom/pod.h"
#include "rom_test_families.h"

using namespace isoquad::rom;

namespace {
Eigen::MatrixXd bumpSnapshots(int n) {
  Eigen::MatrixXd P = fam::randomPoints(n, Eigen::Vector3d(0.2, 0.3, 0), Eigen::Vector3d(1, 0.7, 1), 7);
  return fam::snapshotsOf(P, [](const Eigen::VectorXd& p) { return fam::bumpSheet(p); }).matrix;
}
}  // namespace

TEST(Pod, GramAndSvdAgreeAndModesAreOrthonormal) {
  Eigen::MatrixXd X = bumpSnapshots(20), Y = X, original = X;
  Truncation t;
  t.modes = 6;
  Pod a = computePod(X, PodMethod::Gram, t), b = computePod(Y, PodMethod::Svd, t);
  ASSERT_EQ(a.modes.cols(), 6);
  EXPECT_LT((a.singular_values.head(6) - b.singular_values.head(6)).norm(), 1e-9 * a.singular_values(0));
  EXPECT_LT((a.modes.transpose() * a.modes - Eigen::MatrixXd::Identity(6, 6)).norm(), 1e-9);
  for (int k = 0; k < 6; ++k)  // same subspace: the sign of a mode is arbitrary
    EXPECT_NEAR(std::abs(a.modes.col(k).dot(b.modes.col(k))), 1.0, 1e-7);
  // coefficients are the projections of the centred snapshots
  Eigen::MatrixXd centred = original.colwise() - a.mean;
  EXPECT_LT((a.modes.transpose() * centred - a.coefficients.transpose()).norm(), 1e-9 * a.singular_values(0));
  EXPECT_LT((X - centred).norm(), 1e-12);  // centred in place
}

TEST(Pod, EnergyTruncationAndProjectionCurve) {
  Eigen::MatrixXd X = bumpSnapshots(20), original = X;
  Truncation t;
  t.energy = 0.999;
  Pod p = computePod(X, PodMethod::Gram, t);
  const int K = int(p.modes.cols());
  const double total = p.singular_values.squaredNorm();
  EXPECT_GE(p.singular_values.head(K).squaredNorm(), 0.999 * total);
  EXPECT_LT(p.singular_values.head(K - 1).squaredNorm(), 0.999 * total);
  const Eigen::Index N = X.rows() / 3;
  Eigen::VectorXd curve = projectionRms(p.singular_values, K, N);
  ASSERT_EQ(curve.size(), K + 1);
  for (int k = 0; k <= K; ++k) {  // closed form equals the measured projection error
    Eigen::MatrixXd R = X - p.modes.leftCols(k) * (p.modes.leftCols(k).transpose() * X);
    EXPECT_NEAR(curve(k), std::sqrt(R.squaredNorm() / double(N * X.cols())), 1e-9 * curve(0));
    if (k) EXPECT_LE(curve(k), curve(k - 1));
  }
}

TEST(Pod, RankDeficientFamilyKeepsOnlyRealModes) {
  Eigen::MatrixXd P = fam::randomPoints(8, Eigen::Vector2d(1, 1), Eigen::Vector2d(2, 3), 3);
  Eigen::MatrixXd X =
      fam::snapshotsOf(P, [](const Eigen::VectorXd& p) { return fam::cylinder(p(0), p(1)); }).matrix;
  Truncation t;
  t.modes = 5;
  Pod p = computePod(X, PodMethod::Gram, t);
  EXPECT_EQ(p.modes.cols(), 2);  // r and h: rank 2 after centring
  EXPECT_TRUE(p.capped);
}
