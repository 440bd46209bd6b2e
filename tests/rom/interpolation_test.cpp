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
