#include <cmath>

#include <gtest/gtest.h>

#include "rom/kriging.h"
#include "rom/rbf.h"
#include "rom_test_families.h"

using namespace isoquad::rom;

namespace {

TrainingSet trainingSet(int n, int D, unsigned seed, double period0 = 0) {
  TrainingSet t;
  t.points = fam::randomPoints(n, Eigen::VectorXd::Zero(D), Eigen::VectorXd::Ones(D), seed);
  t.periods = Eigen::VectorXd::Zero(D);
  t.periods(0) = period0;
  return t;
}

Eigen::VectorXd smooth(const TrainingSet& t) {
  Eigen::VectorXd y(t.points.rows());
  for (Eigen::Index i = 0; i < y.size(); ++i) {
    const auto x = t.points.row(i);
    y(i) = std::sin(3 * x(0)) + x(1) * x(1) + 0.5 * x(0) * x(1) + (x.size() > 2 ? std::cos(2 * x(2)) : 0.0);
  }
  return y;
}

TrainingSet without(const TrainingSet& t, Eigen::Index i) {
  TrainingSet s = t;
  const Eigen::Index n = t.points.rows();
  s.points.resize(n - 1, t.points.cols());
  for (Eigen::Index r = 0, k = 0; r < n; ++r)
    if (r != i) s.points.row(k++) = t.points.row(r);
  return s;
}

Eigen::VectorXd without(const Eigen::VectorXd& y, Eigen::Index i) {
  Eigen::VectorXd z(y.size() - 1);
  for (Eigen::Index r = 0, k = 0; r < y.size(); ++r)
    if (r != i) z(k++) = y(r);
  return z;
}

struct Case {
  Kernel kernel;
  Trend trend;
  double period;
  double nugget;
};

}  // namespace

TEST(Kriging, ClosedFormLeaveOneOutEqualsBruteForceRefit) {
  const Case cases[] = {{Kernel::SquaredExponential, Trend::Constant, 0, 1e-8},
                        {Kernel::SquaredExponential, Trend::Linear, 0, 1e-3},
                        {Kernel::Matern52, Trend::Linear, 0, 1e-8},
                        {Kernel::Matern52, Trend::Constant, 1.3, 1e-6},
                        {Kernel::SquaredExponential, Trend::None, 0, 1e-8}};
  for (const Case& c : cases) {
    TrainingSet t = trainingSet(15, 3, 11, c.period);
    const Eigen::VectorXd y = smooth(t), l = Eigen::Vector3d(0.4, 0.7, 1.1);
    Interpolant m = fitKrigingFixed(t, y, c.kernel, c.trend, l, c.nugget);
    const Eigen::VectorXd e = krigingLooResiduals(m, y);
    for (Eigen::Index i = 0; i < y.size(); ++i) {
      TrainingSet ti = without(t, i);
      Interpolant mi = fitKrigingFixed(ti, without(y, i), c.kernel, c.trend, l, c.nugget);
      const double brute = y(i) - predict(mi, ti, t.points.row(i).transpose());
      EXPECT_NEAR(e(i), brute, 1e-7 * (1 + std::abs(brute))) << "kernel " << int(c.kernel) << " point " << i;
    }
    EXPECT_NEAR(m.loo_rms, std::sqrt(e.squaredNorm() / double(e.size())), 1e-12);
  }
}

TEST(Kriging, LikelihoodGradientMatchesFiniteDifferences) {
  for (bool reml : {false, true})
  for (Kernel k : {Kernel::SquaredExponential, Kernel::Matern52}) {
    TrainingSet t = trainingSet(12, 2, 5, 0.9);
    const Eigen::VectorXd y = smooth(t);
    Eigen::VectorXd theta(3);
    theta << std::log(0.3), std::log(0.8), std::log(1e-4);
    Eigen::VectorXd g;
    krigingNegLogLikelihood(t, y, k, Trend::Linear, theta, true, 0, &g, reml);
    for (int d = 0; d < 3; ++d) {
      const double h = 1e-6;
      Eigen::VectorXd a = theta, b = theta;
      a(d) += h, b(d) -= h;
      const double fd = (krigingNegLogLikelihood(t, y, k, Trend::Linear, a, true, 0, nullptr, reml) -
                         krigingNegLogLikelihood(t, y, k, Trend::Linear, b, true, 0, nullptr, reml)) / (2 * h);
      EXPECT_NEAR(g(d), fd, 1e-5 * (1 + std::abs(fd))) << "kernel " << int(k) << " dim " << d << " reml " << reml;
    }
  }
}

TEST(Kriging, OptimiserBeatsEveryPointOfAGrid) {
  TrainingSet t = trainingSet(20, 2, 9);
  const Eigen::VectorXd y = smooth(t);
  KrigingOptions o;
  o.trend = Trend::Constant;
  Interpolant best = fitKriging(t, y, o);
  for (double l0 : {0.05, 0.2, 0.5, 1.0, 3.0})
    for (double l1 : {0.05, 0.2, 0.5, 1.0, 3.0}) {
      Interpolant m = fitKrigingFixed(t, y, o.kernel, o.trend, Eigen::Vector2d(l0, l1), o.nugget, o.reml);
      EXPECT_GE(best.log_likelihood, m.log_likelihood - 1e-6) << l0 << " " << l1;
    }
  // Nearly interpolates its training data (the nugget smooths a little when the length
  // scales are long) with near-zero variance there, and is unsure far away.
  for (Eigen::Index i = 0; i < y.size(); ++i) {
    EXPECT_NEAR(predict(best, t, t.points.row(i).transpose()), y(i), 1e-3);
    EXPECT_LT(predictVariance(best, t, t.points.row(i).transpose()), 1e-4 * best.sigma2);
  }
  EXPECT_GT(predictVariance(best, t, Eigen::Vector2d(4, 4)), 1e-2 * best.sigma2);
}

TEST(Kriging, PeriodicDimensionIsPeriodic) {
  TrainingSet t = trainingSet(12, 2, 4, 1.0);
  Eigen::VectorXd y(12);
  for (int i = 0; i < 12; ++i) y(i) = std::sin(2 * M_PI * t.points(i, 0)) + t.points(i, 1);
  KrigingOptions o;
  o.trend = Trend::Constant;
  Interpolant m = fitKriging(t, y, o);
  const Eigen::Vector2d a(0.1, 0.4), b(1.1, 0.4);
  EXPECT_NEAR(predict(m, t, a), predict(m, t, b), 1e-9);
}

// Mode coefficients carry the geometry's length unit: the hyperparameters must not depend on
// it. Scaling the values by a power of two is exact, so the fit must scale exactly (sigma2 by
// s^2, the LOO RMS by s, the length scales unchanged); before the values were normalised for
// the search, the optimiser's relative stopping test saw the log likelihood shifted by n log s.
TEST(Kriging, HyperparametersDoNotDependOnTheValuesUnit) {
  TrainingSet t = trainingSet(20, 3, 5);
  const Eigen::VectorXd y = smooth(t);
  Eigen::MatrixXd Y(y.size(), 3);
  Y << y, y.array().square(), (2 * y).array().sin();
  KrigingOptions o;
  o.estimate_nugget = true;
  const Interpolant one = fitKriging(t, y, o);
  const std::vector<Interpolant> shared = fitKrigingShared(t, Y, o);
  for (double s : {std::ldexp(1.0, -40), std::ldexp(1.0, 40)}) {
    const Interpolant m = fitKriging(t, s * y, o);
    for (Eigen::Index d = 0; d < 3; ++d) EXPECT_EQ(m.length_scales(d), one.length_scales(d)) << s;
    EXPECT_EQ(m.nugget, one.nugget) << s;
    EXPECT_EQ(m.sigma2, s * s * one.sigma2) << s;
    EXPECT_EQ(m.loo_rms, s * one.loo_rms) << s;
    const std::vector<Interpolant> ms = fitKrigingShared(t, s * Y, o);
    ASSERT_EQ(ms.size(), shared.size());
    for (size_t k = 0; k < ms.size(); ++k) {
      for (Eigen::Index d = 0; d < 3; ++d) EXPECT_EQ(ms[k].length_scales(d), shared[k].length_scales(d)) << s;
      EXPECT_EQ(ms[k].loo_rms, s * shared[k].loo_rms) << s;
    }
  }
  // Any other scale rounds the values (1e-16), and the optimiser's stopping point moves within
  // its resolution of the flat likelihood (~1e-5 in the length scales: ftol_rel 1e-10): the
  // length scales and the LOO RMS agree to 1e-4, the predictions, flat there too, far closer.
  const Interpolant m = fitKriging(t, 1e6 * y, o);
  for (Eigen::Index d = 0; d < 3; ++d) EXPECT_NEAR(m.length_scales(d), one.length_scales(d), 1e-4 * one.length_scales(d));
  EXPECT_NEAR(m.loo_rms, 1e6 * one.loo_rms, 1e-4 * 1e6 * one.loo_rms);
  const double rms = std::sqrt(y.squaredNorm() / double(y.size()));
  for (const Eigen::Vector3d x : {Eigen::Vector3d(0.5, 0.5, 0.5), Eigen::Vector3d(0.1, 0.8, 0.3), Eigen::Vector3d(0.9, 0.2, 0.6)})
    EXPECT_NEAR(predict(m, t, x) / 1e6, predict(one, t, x), 1e-7 * rms);
}

TEST(Kriging, TooFewPointsForTheTrendIsAnError) {
  TrainingSet t = trainingSet(3, 3, 1);
  EXPECT_THROW(fitKrigingFixed(t, smooth(t), Kernel::SquaredExponential, Trend::Linear, Eigen::Vector3d::Ones(), 1e-8),
               std::invalid_argument);
}

TEST(Rbf, ClosedFormLeaveOneOutEqualsBruteForceRefitAndInterpolates) {
  const std::pair<Kernel, Trend> cases[] = {{Kernel::ThinPlateSpline, Trend::Linear},
                                            {Kernel::Multiquadric, Trend::Constant},
                                            {Kernel::Multiquadric, Trend::Linear}};
  for (auto [k, tr] : cases) {
    TrainingSet t = trainingSet(14, 3, 21);
    const Eigen::VectorXd y = smooth(t), l = Eigen::Vector3d(0.5, 0.5, 0.5);
    Interpolant m = fitRbfFixed(t, y, k, tr, l);
    const Eigen::VectorXd e = rbfLooResiduals(m, t, y);
    for (Eigen::Index i = 0; i < y.size(); ++i) {
      EXPECT_NEAR(predict(m, t, t.points.row(i).transpose()), y(i), 1e-8);
      TrainingSet ti = without(t, i);
      Interpolant mi = fitRbfFixed(ti, without(y, i), k, tr, l);
      const double brute = y(i) - predict(mi, ti, t.points.row(i).transpose());
      EXPECT_NEAR(e(i), brute, 1e-7 * (1 + std::abs(brute)));
    }
  }
  RbfOptions o;
  TrainingSet t = trainingSet(14, 3, 21);
  Interpolant chosen = fitRbf(t, smooth(t), o);  // scale by Rippa's criterion: no worse than l = 0.5
  EXPECT_LE(chosen.loo_rms, fitRbfFixed(t, smooth(t), o.kernel, o.trend, Eigen::Vector3d::Constant(0.5)).loo_rms + 1e-12);
  EXPECT_THROW(fitRbfFixed(t, smooth(t), Kernel::ThinPlateSpline, Trend::Constant, Eigen::Vector3d::Ones()),
               std::invalid_argument);
}
