#include "rom/kriging.h"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include <nlopt.hpp>

namespace isoquad::rom {
namespace {

// Per-dimension squared (periodic-aware) coordinate differences, unscaled: s_d^2 = B_d / l_d^2.
std::vector<Eigen::MatrixXd> squaredDifferences(const TrainingSet& t) {
  const Eigen::Index n = t.points.rows(), D = t.points.cols();
  std::vector<Eigen::MatrixXd> B(size_t(D), Eigen::MatrixXd(n, n));
  for (Eigen::Index d = 0; d < D; ++d) {
    const double p = t.periods.size() > d ? t.periods(d) : 0.0;
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j) {
        double s = t.points(i, d) - t.points(j, d);
        if (p > 0) s = std::sin(M_PI * s / p) * p / M_PI;
        B[size_t(d)](i, j) = s * s;
      }
  }
  return B;
}

// d r / d(log l_d) = kernelSlope(d) * s_d^2 for both correlation kernels.
double kernelSlope(Kernel k, double d) {
  if (k == Kernel::SquaredExponential) return std::exp(-0.5 * d * d);
  const double t = std::sqrt(5.0) * d;
  return 5.0 / 3.0 * (1 + t) * std::exp(-t);
}

struct Likelihood {
  const Eigen::VectorXd& y;
  Kernel kernel;
  Eigen::MatrixXd H;
  std::vector<Eigen::MatrixXd> B;
  bool with_nugget;
  double fixed_nugget;
  bool reml = false;

  // Everything a fit needs at one hyperparameter point; ok = false if R is not SPD.
  struct State {
    bool ok = false;
    Eigen::MatrixXd R, Rinv, RinvH, G;
    Eigen::VectorXd beta, a;
    double sigma2 = 0, nll = 0, nugget = 0;
    Eigen::VectorXd lengths;
  };

  State evaluate(const Eigen::VectorXd& theta) const {
    State s;
    const Eigen::Index n = y.size(), D = Eigen::Index(B.size());
    s.lengths = theta.head(D).array().exp();
    s.nugget = with_nugget ? std::exp(theta(D)) : fixed_nugget;
    Eigen::MatrixXd S2 = Eigen::MatrixXd::Zero(n, n);
    for (Eigen::Index d = 0; d < D; ++d) S2 += B[size_t(d)] / (s.lengths(d) * s.lengths(d));
    s.R = S2.unaryExpr([this](double v) { return kernelValue(kernel, std::sqrt(v)); });
    s.R.diagonal().array() += s.nugget;
    Eigen::LLT<Eigen::MatrixXd> llt(s.R);
    if (llt.info() != Eigen::Success) return s;
    const Eigen::MatrixXd& L = llt.matrixLLT();
    for (Eigen::Index i = 0; i < n; ++i)
      if (!(L(i, i) > 0) || !std::isfinite(L(i, i))) return s;
    s.Rinv = llt.solve(Eigen::MatrixXd::Identity(n, n));
    s.RinvH = s.Rinv * H;
    Eigen::VectorXd res = y;
    double logdet_m = 0;
    if (H.cols() > 0) {
      Eigen::MatrixXd M = H.transpose() * s.RinvH;
      Eigen::LDLT<Eigen::MatrixXd> ldlt(M);
      if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().array() > 0).all()) return s;
      logdet_m = ldlt.vectorD().array().log().sum();
      s.G = ldlt.solve(Eigen::MatrixXd::Identity(M.rows(), M.cols()));
      s.beta = s.G * (s.RinvH.transpose() * y);
      res -= H * s.beta;
    }
    s.a = s.Rinv * res;
    // An exactly representable coefficient (residual 0 after the trend) would give log(0):
    // the floor keeps the likelihood finite without changing any prediction.
    const double floor = 1e-30 * (y.squaredNorm() / double(n)) + 1e-300;
    // ML divides by n; REML by n - p and adds log|H^T Rinv H| (it integrates beta out).
    const double dof = reml ? double(n - H.cols()) : double(n);
    s.sigma2 = std::max(res.dot(s.a) / dof, floor);
    double logdet = 0;
    for (Eigen::Index i = 0; i < n; ++i) logdet += 2 * std::log(L(i, i));
    s.nll = 0.5 * dof * std::log(s.sigma2) + 0.5 * logdet + (reml ? 0.5 * logdet_m : 0.0);
    s.ok = std::isfinite(s.nll);
    return s;
  }

  double value(const Eigen::VectorXd& theta, Eigen::VectorXd* grad) const {
    State s = evaluate(theta);
    const Eigen::Index n = y.size(), D = Eigen::Index(B.size());
    if (grad) grad->setZero(theta.size());
    if (!s.ok) return 1e100;  // not SPD: the line search backs off
    if (grad) {
      // ML: dNLL = 1/2 tr((Rinv - a a^T / sigma2) dR); REML replaces Rinv by
      // Q = Rinv - RinvH G RinvH^T.
      Eigen::MatrixXd W = s.Rinv - s.a * s.a.transpose() / s.sigma2;
      if (reml && s.G.size()) W -= s.RinvH * s.G * s.RinvH.transpose();
      const double trace_w = W.trace();
      Eigen::MatrixXd S2 = Eigen::MatrixXd::Zero(n, n);
      for (Eigen::Index d = 0; d < D; ++d) S2 += B[size_t(d)] / (s.lengths(d) * s.lengths(d));
      Eigen::MatrixXd slope = S2.unaryExpr([this](double v) { return kernelSlope(kernel, std::sqrt(v)); });
      W = W.cwiseProduct(slope);
      for (Eigen::Index d = 0; d < D; ++d)
        (*grad)(d) = 0.5 * W.cwiseProduct(B[size_t(d)]).sum() / (s.lengths(d) * s.lengths(d));
      if (with_nugget)
        (*grad)(D) = 0.5 * s.nugget * trace_w;
    }
    return s.nll;
  }
};

Interpolant fromState(const Likelihood::State& s, Kernel kernel, Trend trend, const Eigen::VectorXd& y) {
  Interpolant m;
  m.kind = InterpolationKind::Kriging;
  m.kernel = kernel;
  m.trend = trend;
  m.length_scales = s.lengths;
  m.nugget = s.nugget;
  m.sigma2 = s.sigma2;
  m.beta = s.beta;
  m.alpha = s.a;
  m.r_inverse = s.Rinv;
  m.r_inverse_h = s.RinvH;
  m.g = s.G;
  m.log_likelihood = -s.nll - 0.5 * double(y.size()) * (1 + std::log(2 * M_PI));
  const Eigen::VectorXd e = krigingLooResiduals(m, y);
  m.loo_rms = std::sqrt(e.squaredNorm() / double(e.size()));
  return m;
}

void checkInputs(const TrainingSet& t, const Eigen::VectorXd& y, Kernel kernel, Trend trend) {
  if (kernel != Kernel::SquaredExponential && kernel != Kernel::Matern52)
    throw std::invalid_argument("kriging needs the se or matern52 kernel");
  if (t.points.rows() != y.size()) throw std::invalid_argument("kriging: points and values differ in count");
  const int p = trendSize(trend, int(t.points.cols()));
  if (y.size() <= p)
    throw std::invalid_argument("kriging: " + std::to_string(y.size()) + " training points for " +
                                std::to_string(p) + " trend terms (need more points than terms)");
}

struct OptimData {
  const Likelihood* lik;
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> best_x;
};

double nloptObjective(const std::vector<double>& x, std::vector<double>& grad, void* data) {
  auto* d = static_cast<OptimData*>(data);
  Eigen::VectorXd theta = Eigen::Map<const Eigen::VectorXd>(x.data(), Eigen::Index(x.size()));
  Eigen::VectorXd g;
  const double v = d->lik->value(theta, grad.empty() ? nullptr : &g);
  if (!grad.empty()) Eigen::Map<Eigen::VectorXd>(grad.data(), g.size()) = g;
  if (v < d->best) {
    d->best = v;
    d->best_x = x;
  }
  return v;
}

}  // namespace

double krigingNegLogLikelihood(const TrainingSet& t, const Eigen::VectorXd& y, Kernel kernel,
                               Trend trend, const Eigen::VectorXd& log_params, bool with_nugget,
                               double fixed_nugget, Eigen::VectorXd* grad, bool reml) {
  checkInputs(t, y, kernel, trend);
  Likelihood lik{y, kernel, trendMatrix(trend, t.points), squaredDifferences(t), with_nugget, fixed_nugget, reml};
  return lik.value(log_params, grad);
}

Interpolant fitKrigingFixed(const TrainingSet& t, const Eigen::VectorXd& y, Kernel kernel,
                            Trend trend, const Eigen::VectorXd& length_scales, double nugget,
                            bool reml) {
  checkInputs(t, y, kernel, trend);
  Likelihood lik{y, kernel, trendMatrix(trend, t.points), squaredDifferences(t), false, nugget, reml};
  Likelihood::State s = lik.evaluate(length_scales.array().log().matrix());
  if (!s.ok) throw std::runtime_error("kriging: correlation matrix not positive definite (raise the nugget)");
  return fromState(s, kernel, trend, y);
}

Interpolant fitKriging(const TrainingSet& t, const Eigen::VectorXd& y, const KrigingOptions& o) {
  checkInputs(t, y, o.kernel, o.trend);
  const int D = int(t.points.cols());
  const int dim = D + (o.estimate_nugget ? 1 : 0);
  Likelihood lik{y, o.kernel, trendMatrix(o.trend, t.points), squaredDifferences(t), o.estimate_nugget, o.nugget,
                 o.reml};
  std::vector<double> lower(size_t(dim), std::log(o.min_length)), upper(size_t(dim), std::log(o.max_length));
  if (o.estimate_nugget) {
    lower.back() = std::log(1e-10);
    upper.back() = std::log(1e-1);
  }
  OptimData data{&lik, std::numeric_limits<double>::infinity(), {}};
  std::mt19937 rng(o.seed);
  for (int start = 0; start < std::max(1, o.starts); ++start) {
    std::vector<double> x(static_cast<size_t>(dim), 0.0);
    for (int d = 0; d < D; ++d) {
      // First start l = 0.5 everywhere; the others log-uniform in [0.1, 3].
      const double u = double(rng()) / 4294967296.0;
      x[size_t(d)] = start == 0 ? std::log(0.5) : std::log(0.1) + u * (std::log(3.0) - std::log(0.1));
    }
    if (o.estimate_nugget) x.back() = std::log(std::max(o.nugget, 1e-10));
    nlopt::opt opt(nlopt::LD_LBFGS, unsigned(dim));
    opt.set_lower_bounds(lower);
    opt.set_upper_bounds(upper);
    opt.set_min_objective(nloptObjective, &data);
    opt.set_ftol_rel(1e-10);
    opt.set_xtol_rel(1e-6);
    opt.set_maxeval(200);
    double f = 0;
    try {
      opt.optimize(x, f);
    } catch (const std::exception&) {
      // Round-off limited or a failed line search: the best point seen so far is kept.
    }
  }
  if (data.best_x.empty() || !std::isfinite(data.best) || data.best >= 1e99)
    throw std::runtime_error("kriging: no hyperparameters with a positive definite correlation matrix");
  Likelihood::State s = lik.evaluate(Eigen::Map<Eigen::VectorXd>(data.best_x.data(), dim));
  return fromState(s, o.kernel, o.trend, y);
}

Eigen::VectorXd krigingLooResiduals(const Interpolant& m, const Eigen::VectorXd& y) {
  Eigen::MatrixXd Q = m.r_inverse;
  if (m.g.size()) Q -= m.r_inverse_h * m.g * m.r_inverse_h.transpose();
  return (Q * y).cwiseQuotient(Q.diagonal());
}

}  // namespace isoquad::rom
