#include "rom/kriging.h"

#include <cmath>
#include <limits>
#include <functional>
#include <random>
#include <stdexcept>
#include <vector>

#include <nlopt.hpp>

#include "util/parallel_for.h"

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

// The concentrated likelihood of M columns of values that share one correlation matrix
// (the columns are independent processes with their own sigma2_k and beta_k): the sum of
// the columns' likelihoods, so one Cholesky factor serves every column. M = 1 is the
// per-mode fit.
struct Likelihood {
  const Eigen::MatrixXd& Y;  // n x M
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
    Eigen::MatrixXd beta, A;   // p x M, n x M
    Eigen::VectorXd sigma2;    // M
    Eigen::VectorXd nll;       // M: each column's share of the negative log likelihood
    double nugget = 0;
    Eigen::VectorXd lengths;
  };

  State evaluate(const Eigen::VectorXd& theta) const {
    State s;
    const Eigen::Index n = Y.rows(), M = Y.cols(), D = Eigen::Index(B.size());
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
    // Solves with the factor, not products with the inverse: at the condition numbers of
    // long length scales (1e10 and more) Rinv * y loses ~6 more digits of alpha.
    // (An empty H, no trend, is not handed to the solver: Eigen's triangular solve touches the
    // first coefficient of an empty right-hand side, which UBSan rightly reports.)
    s.RinvH = H.cols() > 0 ? Eigen::MatrixXd(llt.solve(H)) : Eigen::MatrixXd(n, 0);
    Eigen::MatrixXd res = Y;
    double logdet_m = 0;
    if (H.cols() > 0) {
      Eigen::MatrixXd M_ = H.transpose() * s.RinvH;
      Eigen::LDLT<Eigen::MatrixXd> ldlt(M_);
      if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().array() > 0).all()) return s;
      logdet_m = ldlt.vectorD().array().log().sum();
      s.G = ldlt.solve(Eigen::MatrixXd::Identity(M_.rows(), M_.cols()));
      s.beta = s.G * (s.RinvH.transpose() * Y);
      res -= H * s.beta;
    }
    s.A = llt.solve(res);
    // ML divides by n; REML by n - p and adds log|H^T Rinv H| (it integrates beta out).
    const double dof = reml ? double(n - H.cols()) : double(n);
    double logdet = 0;
    for (Eigen::Index i = 0; i < n; ++i) logdet += 2 * std::log(L(i, i));
    s.sigma2.resize(M);
    s.nll.resize(M);
    for (Eigen::Index k = 0; k < M; ++k) {
      // An exactly representable coefficient (residual 0 after the trend) would give log(0):
      // the floor keeps the likelihood finite without changing any prediction.
      const double floor = 1e-30 * (Y.col(k).squaredNorm() / double(n)) + 1e-300;
      s.sigma2(k) = std::max(res.col(k).dot(s.A.col(k)) / dof, floor);
      s.nll(k) = 0.5 * dof * std::log(s.sigma2(k)) + 0.5 * logdet + (reml ? 0.5 * logdet_m : 0.0);
    }
    s.ok = s.nll.allFinite();
    return s;
  }

  double value(const Eigen::VectorXd& theta, Eigen::VectorXd* grad) const {
    State s = evaluate(theta);
    const Eigen::Index n = Y.rows(), M = Y.cols(), D = Eigen::Index(B.size());
    if (grad) grad->setZero(theta.size());
    if (!s.ok) return 1e100;  // not SPD: the line search backs off
    if (grad) {
      // ML: dNLL = 1/2 tr((M Rinv - sum_k a_k a_k^T / sigma2_k) dR); REML replaces Rinv by
      // Q = Rinv - RinvH G RinvH^T.
      Eigen::MatrixXd W = double(M) * s.Rinv;
      if (reml && s.G.size()) W -= double(M) * (s.RinvH * s.G * s.RinvH.transpose());
      const Eigen::MatrixXd As = s.A * s.sigma2.cwiseSqrt().cwiseInverse().asDiagonal();
      W.noalias() -= As * As.transpose();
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
    return s.nll.sum();
  }
};

// Returns column k of state s as one mode's model; its LOO residuals from Q (below).
Interpolant fromState(const Likelihood::State& s, Eigen::Index k, Kernel kernel, Trend trend) {
  Interpolant m;
  m.kind = InterpolationKind::Kriging;
  m.kernel = kernel;
  m.trend = trend;
  m.length_scales = s.lengths;
  m.nugget = s.nugget;
  m.sigma2 = s.sigma2(k);
  if (s.beta.size()) m.beta = s.beta.col(k);
  m.alpha = s.A.col(k);
  m.r_inverse = s.Rinv;
  m.r_inverse_h = s.RinvH;
  m.g = s.G;
  m.log_likelihood = -s.nll(k) - 0.5 * double(s.A.rows()) * (1 + std::log(2 * M_PI));
  return m;
}

// Q = Rinv - RinvH G RinvH^T: Dubrule's LOO residuals are Q y / diag(Q).
Eigen::MatrixXd looMatrix(const Interpolant& m) {
  Eigen::MatrixXd Q = m.r_inverse;
  if (m.g.size()) Q -= m.r_inverse_h * m.g * m.r_inverse_h.transpose();
  return Q;
}

// The models of every column of `lik.Y` at theta, LOO RMS filled (Q formed once for all).
std::vector<Interpolant> modelsAt(const Likelihood& lik, const Eigen::VectorXd& theta, Trend trend) {
  Likelihood::State s = lik.evaluate(theta);
  if (!s.ok) throw std::runtime_error("kriging: correlation matrix not positive definite (raise the nugget)");
  std::vector<Interpolant> out;
  for (Eigen::Index k = 0; k < lik.Y.cols(); ++k) out.push_back(fromState(s, k, lik.kernel, trend));
  const Eigen::MatrixXd Q = looMatrix(out.at(0));
  const Eigen::MatrixXd E = (Q * lik.Y).array().colwise() / Q.diagonal().array();
  for (Eigen::Index k = 0; k < lik.Y.cols(); ++k)
    out[size_t(k)].loo_rms = std::sqrt(E.col(k).squaredNorm() / double(E.rows()));
  return out;
}

void checkInputs(const TrainingSet& t, Eigen::Index values, Kernel kernel, Trend trend) {
  if (kernel != Kernel::SquaredExponential && kernel != Kernel::Matern52)
    throw std::invalid_argument("kriging needs the se or matern52 kernel");
  if (t.points.rows() != values) throw std::invalid_argument("kriging: points and values differ in count");
  const int p = trendSize(trend, int(t.points.cols()));
  if (values <= p)
    throw std::invalid_argument("kriging: " + std::to_string(values) + " training points for " +
                                std::to_string(p) + " trend terms (need more points than terms)");
}

// The sum over the columns of the squared closed-form LOO residuals at shared
// hyperparameters, as log F: with orthonormal modes, F is the ROM's squared LOO vertex error
// for fixed modes, the figure the shared fit should make small (cross-validation estimation
// of GP hyperparameters: Sundararajan & Keerthi 2001, Bachoc 2013). With e_k = Q y_k / q,
// q = diag(Q), dQ = -Q dR Q gives dF = tr(W dR), W = -2 A (Q U)^T + 2 Q diag(s) Q with
// A = Q Y, U = E / q, s_i = sum_k e_ki^2 / q_i.
struct LooCriterion {
  const Likelihood& lik;

  double value(const Eigen::VectorXd& theta, Eigen::VectorXd* grad) const {
    const Likelihood::State st = lik.evaluate(theta);
    const Eigen::Index D = Eigen::Index(lik.B.size());
    if (grad) grad->setZero(theta.size());
    if (!st.ok) return 1e100;
    Eigen::MatrixXd Q = st.Rinv;
    if (st.G.size()) Q -= st.RinvH * st.G * st.RinvH.transpose();
    const Eigen::VectorXd q = Q.diagonal();
    if (!(q.array() > 0).all()) return 1e100;
    const Eigen::MatrixXd A = Q * lik.Y;
    const Eigen::MatrixXd E = A.array().colwise() / q.array();
    const double F = E.squaredNorm() + 1e-300;
    if (!std::isfinite(F)) return 1e100;
    if (grad) {
      const Eigen::MatrixXd U = E.array().colwise() / q.array();
      const Eigen::VectorXd s = E.array().square().rowwise().sum() / q.array();
      Eigen::MatrixXd W = 2 * (Q * s.asDiagonal() * Q);
      W.noalias() -= 2 * A * (Q * U).transpose();
      const double trace_w = W.trace();
      Eigen::MatrixXd S2 = Eigen::MatrixXd::Zero(Q.rows(), Q.cols());
      for (Eigen::Index d = 0; d < D; ++d) S2 += lik.B[size_t(d)] / (st.lengths(d) * st.lengths(d));
      const Eigen::MatrixXd slope = S2.unaryExpr([this](double v) { return kernelSlope(lik.kernel, std::sqrt(v)); });
      W = W.cwiseProduct(slope);
      for (Eigen::Index d = 0; d < D; ++d)
        (*grad)(d) = W.cwiseProduct(lik.B[size_t(d)]).sum() / (st.lengths(d) * st.lengths(d)) / F;
      if (lik.with_nugget) (*grad)(D) = st.nugget * trace_w / F;
    }
    return std::log(F);
  }
};

using Objective = std::function<double(const Eigen::VectorXd&, Eigen::VectorXd*)>;

struct OptimData {
  const Objective* objective;
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> best_x;
};

double nloptObjective(const std::vector<double>& x, std::vector<double>& grad, void* data) {
  auto* d = static_cast<OptimData*>(data);
  Eigen::VectorXd theta = Eigen::Map<const Eigen::VectorXd>(x.data(), Eigen::Index(x.size()));
  Eigen::VectorXd g;
  const double v = (*d->objective)(theta, grad.empty() ? nullptr : &g);
  if (!grad.empty()) Eigen::Map<Eigen::VectorXd>(grad.data(), g.size()) = g;
  if (v < d->best) {
    d->best = v;
    d->best_x = x;
  }
  return v;
}

// Returns the log hyperparameters of the lowest objective value any evaluation of the
// multi-start L-BFGS saw. Starts run on `threads` threads; each keeps its own best and the
// earliest start wins a tie, so the answer is the sequential one whatever the thread count.
Eigen::VectorXd optimise(const Objective& objective, const KrigingOptions& o, int D, int threads) {
  const int dim = D + (o.estimate_nugget ? 1 : 0);
  std::vector<double> lower(size_t(dim), std::log(o.min_length)), upper(size_t(dim), std::log(o.max_length));
  if (o.estimate_nugget) {
    lower.back() = std::log(1e-10);
    upper.back() = std::log(1e-1);
  }
  const int starts = std::max(1, o.starts);
  std::vector<std::vector<double>> x0(static_cast<size_t>(starts), std::vector<double>(size_t(dim), 0.0));
  std::mt19937 rng(o.seed);
  for (int start = 0; start < starts; ++start) {
    for (int d = 0; d < D; ++d) {
      // First start l = 0.5 everywhere (or the given warm start); the others log-uniform in [0.1, 3].
      const double u = double(rng()) / 4294967296.0;
      const double first = o.start_length_scales.size() == D ? o.start_length_scales(d) : 0.5;
      x0[size_t(start)][size_t(d)] = start == 0 ? std::log(first) : std::log(0.1) + u * (std::log(3.0) - std::log(0.1));
    }
    if (o.estimate_nugget) x0[size_t(start)].back() = std::log(std::max(o.nugget, 1e-10));
  }
  std::vector<OptimData> data(static_cast<size_t>(starts), OptimData{&objective, std::numeric_limits<double>::infinity(), {}});
  auto run = [&](int start) {
    std::vector<double> x = x0[size_t(start)];
    nlopt::opt opt(nlopt::LD_LBFGS, unsigned(dim));
    opt.set_lower_bounds(lower);
    opt.set_upper_bounds(upper);
    opt.set_min_objective(nloptObjective, &data[size_t(start)]);
    opt.set_ftol_rel(1e-10);
    opt.set_xtol_rel(1e-6);
    opt.set_maxeval(200);
    double f = 0;
    try {
      opt.optimize(x, f);
    } catch (const std::exception&) {
      // Round-off limited or a failed line search: the best point seen so far is kept.
    }
  };
  parallelFor(starts, threads, run);
  // The earliest start wins unless a later one is lower beyond the optimiser's own resolution
  // (ftol_rel): starts that end in different optima of one value (a flat likelihood) must not be
  // chosen between by round-off, e.g. that of the values in another length unit.
  const OptimData* best = &data[0];
  for (const OptimData& d : data)
    if (d.best < best->best - 1e-10 * std::abs(best->best)) best = &d;
  if (best->best_x.empty() || !std::isfinite(best->best) || best->best >= 1e99)
    throw std::runtime_error("kriging: no hyperparameters with a positive definite correlation matrix");
  return Eigen::Map<const Eigen::VectorXd>(best->best_x.data(), dim);
}

}  // namespace

double krigingNegLogLikelihood(const TrainingSet& t, const Eigen::VectorXd& y, Kernel kernel,
                               Trend trend, const Eigen::VectorXd& log_params, bool with_nugget,
                               double fixed_nugget, Eigen::VectorXd* grad, bool reml) {
  checkInputs(t, y.size(), kernel, trend);
  const Eigen::MatrixXd Y = y;
  Likelihood lik{Y, kernel, trendMatrix(trend, t.points), squaredDifferences(t), with_nugget, fixed_nugget, reml};
  return lik.value(log_params, grad);
}

double krigingSharedLooCriterion(const TrainingSet& t, const Eigen::MatrixXd& Y, Kernel kernel, Trend trend,
                                 const Eigen::VectorXd& log_params, bool with_nugget, double fixed_nugget,
                                 Eigen::VectorXd* grad) {
  checkInputs(t, Y.rows(), kernel, trend);
  Likelihood lik{Y, kernel, trendMatrix(trend, t.points), squaredDifferences(t), with_nugget, fixed_nugget, false};
  return LooCriterion{lik}.value(log_params, grad);
}

Interpolant fitKrigingFixed(const TrainingSet& t, const Eigen::VectorXd& y, Kernel kernel,
                            Trend trend, const Eigen::VectorXd& length_scales, double nugget,
                            bool reml) {
  checkInputs(t, y.size(), kernel, trend);
  const Eigen::MatrixXd Y = y;
  Likelihood lik{Y, kernel, trendMatrix(trend, t.points), squaredDifferences(t), false, nugget, reml};
  return modelsAt(lik, length_scales.array().log().matrix(), trend).at(0);
}

Interpolant fitKriging(const TrainingSet& t, const Eigen::VectorXd& y, const KrigingOptions& o) {
  return fitKrigingShared(t, y, o, SharedCriterion::Likelihood, 0, 1).at(0);
}

std::vector<Interpolant> fitKrigingShared(const TrainingSet& t, const Eigen::MatrixXd& Y, const KrigingOptions& o,
                                          SharedCriterion criterion, int fit_columns, int threads) {
  checkInputs(t, Y.rows(), o.kernel, o.trend);
  if (Y.cols() == 0) return {};
  const int D = int(t.points.cols());
  const Eigen::MatrixXd H = trendMatrix(o.trend, t.points);
  const std::vector<Eigen::MatrixXd> B = squaredDifferences(t);
  const Eigen::Index m = fit_columns > 0 ? std::min<Eigen::Index>(fit_columns, Y.cols()) : Y.cols();
  // The hyperparameters are sought for the values divided by their RMS: scaling Y adds a
  // constant (n log c) to the negative log likelihood and to log F, which would move the
  // optimiser's relative stopping test (ftol_rel) and so the answer with the length unit of
  // the geometry. The final models are formed from Y itself (every formula is homogeneous in Y).
  const double rms = Y.leftCols(m).size() ? std::sqrt(Y.leftCols(m).squaredNorm() / double(Y.leftCols(m).size())) : 0.0;
  const Eigen::MatrixXd Yfit = Y.leftCols(m) / (rms > 0 && std::isfinite(rms) ? rms : 1.0);
  const Likelihood fit{Yfit, o.kernel, H, B, o.estimate_nugget, o.nugget, o.reml};
  const LooCriterion loo{fit};
  const Objective objective = [&](const Eigen::VectorXd& x, Eigen::VectorXd* g) {
    return criterion == SharedCriterion::LeaveOneOut ? loo.value(x, g) : fit.value(x, g);
  };
  const Eigen::VectorXd theta = optimise(objective, o, D, threads);
  const Likelihood all{Y, o.kernel, H, B, o.estimate_nugget, o.nugget, o.reml};
  return modelsAt(all, theta, o.trend);
}

Eigen::VectorXd krigingPredictionWeights(const TrainingSet& t, Kernel kernel, Trend trend,
                                         const Eigen::VectorXd& length_scales, double nugget,
                                         const Eigen::VectorXd& x) {
  checkInputs(t, t.points.rows(), kernel, trend);
  const Eigen::Index n = t.points.rows();
  Eigen::MatrixXd R(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j <= i; ++j)
      R(i, j) = R(j, i) = kernelValue(kernel, scaledDistance(t.points.row(i).transpose(), t.points.row(j).transpose(),
                                                             length_scales, t.periods));
  R.diagonal().array() += nugget;
  Eigen::LLT<Eigen::MatrixXd> llt(R);
  if (llt.info() != Eigen::Success)
    throw std::runtime_error("kriging: correlation matrix not positive definite (raise the nugget)");
  Eigen::VectorXd r(n);
  for (Eigen::Index i = 0; i < n; ++i)
    r(i) = kernelValue(kernel, scaledDistance(x, t.points.row(i).transpose(), length_scales, t.periods));
  Eigen::VectorXd w = llt.solve(r);
  const Eigen::MatrixXd H = trendMatrix(trend, t.points);
  if (H.cols() > 0) {
    const Eigen::MatrixXd RinvH = llt.solve(H);
    const Eigen::VectorXd u = trendBasis(trend, x) - H.transpose() * w;
    w += RinvH * (H.transpose() * RinvH).ldlt().solve(u);
  }
  return w;
}

Eigen::VectorXd krigingLooResiduals(const Interpolant& m, const Eigen::VectorXd& y) {
  const Eigen::MatrixXd Q = looMatrix(m);
  return (Q * y).cwiseQuotient(Q.diagonal());
}

}  // namespace isoquad::rom
