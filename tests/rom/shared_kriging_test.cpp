// The shared-hyperparameter kriging fit (fitKrigingShared) against the per-mode fit, and the
// LOO rebuild's prediction weights against an explicit refit.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "rom/kriging.h"
#include "rom/rom_build.h"
#include "rom_test_families.h"

using namespace isoquad;
using namespace isoquad::rom;

namespace {

TrainingSet trainingSet(int n, int D, unsigned seed) {
  TrainingSet t;
  t.points = fam::randomPoints(n, Eigen::VectorXd::Zero(D), Eigen::VectorXd::Ones(D), seed);
  t.periods = Eigen::VectorXd::Zero(D);
  return t;
}

// Four smooth functions of similar smoothness, standing in for the coefficients of POD modes.
Eigen::MatrixXd smoothColumns(const Eigen::MatrixXd& P) {
  Eigen::MatrixXd Y(P.rows(), 4);
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    const double a = P(i, 0), b = P(i, 1), c = P(i, 2);
    Y(i, 0) = 3 * std::sin(2 * a) + b * b + 0.5 * c;
    Y(i, 1) = std::cos(2.5 * b) + 0.4 * a * c;
    Y(i, 2) = 0.3 * std::sin(3 * a + 2 * c) + 0.2 * b;
    Y(i, 3) = 0.1 * std::exp(-2 * (a - 0.5) * (a - 0.5)) * (1 + b);
  }
  return Y;
}

KrigingOptions options() {
  KrigingOptions o;
  o.trend = Trend::Linear;
  o.starts = 3;
  return o;
}

}  // namespace

TEST(SharedKriging, InterpolatesTheTrainingPointsOfEveryMode) {
  const TrainingSet t = trainingSet(30, 3, 4);
  const Eigen::MatrixXd Y = smoothColumns(t.points);
  const std::vector<Interpolant> ms = fitKrigingShared(t, Y, options());
  ASSERT_EQ(ms.size(), 4u);
  for (size_t k = 0; k < ms.size(); ++k) {
    EXPECT_EQ(ms[k].length_scales, ms[0].length_scales);  // one set for all modes
    // With the nugget tau on R's diagonal the predictor at X_i is y_i - tau alpha_i exactly:
    // an interpolant up to the nugget (alpha is large where R is ill-conditioned).
    const double scale = Y.col(Eigen::Index(k)).cwiseAbs().maxCoeff();
    for (Eigen::Index i = 0; i < t.points.rows(); ++i)
      EXPECT_NEAR(Y(i, Eigen::Index(k)) - predict(ms[k], t, t.points.row(i).transpose()),
                  ms[k].nugget * ms[k].alpha(i), 1e-8 * scale)
          << "mode " << k << " point " << i;
  }
}

// Smooth functions with the same smoothness along each parameter (what the shared fit
// assumes of the modes; docs/rom.md shows the cost when modes differ).
Eigen::MatrixXd alikeColumns(const Eigen::MatrixXd& P) {
  Eigen::MatrixXd Y(P.rows(), 4);
  for (Eigen::Index i = 0; i < P.rows(); ++i)
    for (Eigen::Index k = 0; k < 4; ++k)
      Y(i, k) = std::sin(2 * P(i, 0) + 0.5 * double(k)) + std::cos(1.5 * P(i, 1) + 0.3 * double(k)) * (1 + 0.3 * P(i, 2));
  return Y;
}

// On such functions the shared length scales predict held-out points about as well as each
// column's own: the two fits agree within 1% of each column's range, and the shared fit's
// held-out RMS is within 2x of the per-mode one's.
TEST(SharedKriging, AgreesWithThePerModeFitOnSmoothFunctions) {
  const TrainingSet t = trainingSet(40, 3, 9);
  const Eigen::MatrixXd Y = alikeColumns(t.points);
  const Eigen::MatrixXd P = fam::randomPoints(50, Eigen::VectorXd::Zero(3), Eigen::VectorXd::Ones(3), 77);
  const Eigen::MatrixXd truth = alikeColumns(P);
  const std::vector<Interpolant> shared = fitKrigingShared(t, Y, options());
  for (Eigen::Index k = 0; k < Y.cols(); ++k) {
    const Interpolant own = fitKriging(t, Y.col(k), options());
    const double range = truth.col(k).maxCoeff() - truth.col(k).minCoeff();
    double e_shared = 0, e_own = 0;
    for (Eigen::Index i = 0; i < P.rows(); ++i) {
      const Eigen::VectorXd x = P.row(i).transpose();
      const double a = predict(shared[size_t(k)], t, x), b = predict(own, t, x);
      EXPECT_NEAR(a, b, 0.01 * range) << "mode " << k << " point " << i;
      e_shared += (a - truth(i, k)) * (a - truth(i, k));
      e_own += (b - truth(i, k)) * (b - truth(i, k));
    }
    std::printf("mode %ld held-out RMS: shared %.3g, per-mode %.3g\n", long(k), std::sqrt(e_shared / 50), std::sqrt(e_own / 50));
    EXPECT_LT(std::sqrt(e_shared), 2 * std::sqrt(e_own) + 1e-9 * range) << "mode " << k;
  }
}

TEST(SharedKriging, LooCriterionGradientMatchesFiniteDifferences) {
  const TrainingSet t = trainingSet(14, 3, 6);
  const Eigen::MatrixXd Y = smoothColumns(t.points);
  for (Kernel k : {Kernel::SquaredExponential, Kernel::Matern52})
    for (Trend trend : {Trend::Constant, Trend::Linear}) {
      const Eigen::VectorXd theta = Eigen::Vector4d(std::log(0.4), std::log(0.7), std::log(1.1), std::log(1e-4));
      Eigen::VectorXd g;
      krigingSharedLooCriterion(t, Y, k, trend, theta, true, 0, &g);
      for (Eigen::Index d = 0; d < theta.size(); ++d) {
        const double h = 1e-5;
        Eigen::VectorXd a = theta, b = theta;
        a(d) += h;
        b(d) -= h;
        const double fd = (krigingSharedLooCriterion(t, Y, k, trend, a, true, 0, nullptr) -
                           krigingSharedLooCriterion(t, Y, k, trend, b, true, 0, nullptr)) / (2 * h);
        EXPECT_NEAR(g(d), fd, 1e-5 * (1 + std::abs(fd))) << "kernel " << int(k) << " dim " << d;
      }
    }
}

TEST(SharedKriging, OneColumnIsThePerModeFit) {
  const TrainingSet t = trainingSet(20, 3, 3);
  const Eigen::VectorXd y = smoothColumns(t.points).col(0);
  const Interpolant a = fitKriging(t, y, options());
  const Interpolant b = fitKrigingShared(t, y, options(), SharedCriterion::Likelihood).at(0);
  EXPECT_EQ(a.length_scales, b.length_scales);
  EXPECT_EQ(a.alpha, b.alpha);
  EXPECT_EQ(a.loo_rms, b.loo_rms);
}

TEST(SharedKriging, DeterministicForAnyThreadCount) {
  const TrainingSet t = trainingSet(25, 3, 5);
  const Eigen::MatrixXd Y = smoothColumns(t.points);
  const std::vector<Interpolant> a = fitKrigingShared(t, Y, options(), SharedCriterion::LeaveOneOut, 2, 1);
  const std::vector<Interpolant> b = fitKrigingShared(t, Y, options(), SharedCriterion::LeaveOneOut, 2, 2);
  const std::vector<Interpolant> c = fitKrigingShared(t, Y, options(), SharedCriterion::LeaveOneOut, 2, 2);
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].length_scales, b[k].length_scales);
    EXPECT_EQ(a[k].alpha, b[k].alpha);
    EXPECT_EQ(b[k].alpha, c[k].alpha);
    EXPECT_EQ(a[k].beta, c[k].beta);
  }
}

TEST(SharedKriging, PredictionWeightsGiveTheRefitPrediction) {
  const TrainingSet t = trainingSet(18, 3, 8);
  const Eigen::MatrixXd Y = smoothColumns(t.points);
  const Eigen::Vector3d l(0.3, 0.6, 0.9), x(0.2, 0.7, 0.4);
  for (Trend trend : {Trend::None, Trend::Constant, Trend::Linear}) {
    const Eigen::VectorXd w = krigingPredictionWeights(t, Kernel::Matern52, trend, l, 1e-8, x);
    for (Eigen::Index k = 0; k < Y.cols(); ++k) {
      const Interpolant m = fitKrigingFixed(t, Y.col(k), Kernel::Matern52, trend, l, 1e-8);
      EXPECT_NEAR(w.dot(Y.col(k)), predict(m, t, x), 1e-8 * Y.col(k).cwiseAbs().maxCoeff());
    }
  }
}

// The whole ROM with shared hyperparameters on the bump-sheet family: its leave-one-out
// error within 1.5x of the per-mode ROM's; refitting the leading modes never raises a mode's
// LOO RMS and does not raise the ROM's LOO error beyond 5% (the LOO rebuild redoes the POD,
// so the mode-wise guarantee carries over only approximately).
TEST(SharedKriging, RomLeaveOneOutCloseToPerMode) {
  const Eigen::MatrixXd P = fam::randomPoints(30, Eigen::Vector3d(0.1, 0.3, 0), Eigen::Vector3d(0.4, 0.7, 1), 21);
  auto build = [&](HyperparameterSharing sharing, int refine) {
    Progress quiet;
    Snapshots s = collectSnapshots(
        size_t(P.rows()), [&](size_t i) { return fam::bumpSheet(P.row(Eigen::Index(i)).transpose()); },
        [](size_t i) { return "bump " + std::to_string(i); }, quiet);
    RomOptions o;
    o.truncation.modes = 6;
    o.kriging.starts = 3;
    o.sharing = sharing;
    o.shared_refine_modes = refine;
    o.threads = 2;
    return buildRom(std::move(s), {"a", "b", "c"}, P, o, quiet);
  };
  const Rom shared = build(HyperparameterSharing::Shared, 0), refined = build(HyperparameterSharing::Shared, 3),
            own = build(HyperparameterSharing::PerMode, 0);
  for (int k = 1; k < 6; ++k) EXPECT_EQ(shared.interpolants[0].length_scales, shared.interpolants[size_t(k)].length_scales);
  EXPECT_NE(own.interpolants[0].length_scales, own.interpolants[5].length_scales);
  EXPECT_GT(shared.errors.loo_rms_length, 0);
  EXPECT_LT(shared.errors.loo_rms_length, 1.5 * own.errors.loo_rms_length);
  for (int k = 0; k < 6; ++k) EXPECT_LE(refined.interpolants[size_t(k)].loo_rms, shared.interpolants[size_t(k)].loo_rms);
  for (int k = 3; k < 6; ++k) EXPECT_EQ(refined.interpolants[size_t(k)].alpha, shared.interpolants[size_t(k)].alpha);
  std::printf("ROM LOO RMS: shared %.4g, 3 refitted %.4g, per-mode %.4g\n", shared.errors.loo_rms_length,
              refined.errors.loo_rms_length, own.errors.loo_rms_length);
  EXPECT_LE(refined.errors.loo_rms_length, 1.05 * shared.errors.loo_rms_length);
}
