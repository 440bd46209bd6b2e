#pragma once
// Kriging (Gaussian process regression with a trend) of one scalar over normalised
// parameters: anisotropic squared-exponential or Matern 5/2 correlation, a nugget, GLS trend
// coefficients, hyperparameters by maximising the concentrated log marginal likelihood.
#include <vector>

#include <Eigen/Dense>

#include "rom/interpolant.h"

namespace isoquad::rom {

struct KrigingOptions {
  Kernel kernel = Kernel::SquaredExponential;
  Trend trend = Trend::Linear;
  double nugget = 1e-10;         // relative to the process variance; fixed unless estimated
  bool estimate_nugget = false;  // also optimise the nugget (in [1e-10, 1e-1])
  int starts = 6;                // multi-start L-BFGS runs (the first from l = 0.5)
  bool reml = true;              // restricted likelihood (beta integrated out); false: plain ML
  double min_length = 0.01, max_length = 100;  // bounds of the length scales (normalised units)
  unsigned seed = 1;             // of the deterministic random start points
  Eigen::VectorXd start_length_scales;  // D values: the first start (a warm start); empty: 0.5
};

// Returns the kriging model with the given hyperparameters (GLS beta, sigma2, Rinv, ...,
// loo_rms and log_likelihood filled); throws std::runtime_error if R is not positive definite.
Interpolant fitKrigingFixed(const TrainingSet& t, const Eigen::VectorXd& y, Kernel kernel,
                            Trend trend, const Eigen::VectorXd& length_scales, double nugget,
                            bool reml = false);

// Returns the kriging model whose length scales (and nugget if asked) maximise the
// concentrated log marginal likelihood, by multi-start L-BFGS (NLopt) with analytic gradients.
Interpolant fitKriging(const TrainingSet& t, const Eigen::VectorXd& y, const KrigingOptions& o);

// What the shared hyperparameters of fitKrigingShared optimise.
enum class SharedCriterion {
  LeaveOneOut,  // the sum over columns of the squared closed-form LOO residuals: the ROM's LOO
                // vertex error with the modes fixed (modes are orthonormal); the default
  Likelihood,   // the sum of the columns' concentrated log likelihoods (REML/ML as `o.reml`)
};

// Returns one kriging model per column of Y (n x K), all with one set of length scales (and
// nugget) chosen by `criterion` on the first `fit_columns` columns (0: all), each column
// keeping its own sigma2 and GLS trend. One Cholesky factor per evaluation serves every
// column, so K modes cost about one fit; the multi-starts run on `threads` threads (the same
// answer for any count).
std::vector<Interpolant> fitKrigingShared(const TrainingSet& t, const Eigen::MatrixXd& Y, const KrigingOptions& o,
                                          SharedCriterion criterion = SharedCriterion::LeaveOneOut,
                                          int fit_columns = 0, int threads = 1);

// Returns log F, F = the sum over Y's columns of the squared LOO residuals, at log length
// scales (and log nugget last when `with_nugget`), and its gradient in `grad` when non-null.
double krigingSharedLooCriterion(const TrainingSet& t, const Eigen::MatrixXd& Y, Kernel kernel, Trend trend,
                                 const Eigen::VectorXd& log_params, bool with_nugget, double fixed_nugget,
                                 Eigen::VectorXd* grad);

// Returns w such that w^T y is the prediction at x of the kriging model with these
// hyperparameters fitted to any values y at t's points (GLS trend re-estimated):
// w = Rinv r + Rinv H G (h(x) - H^T Rinv r). One Cholesky factor, no n x n inverse.
Eigen::VectorXd krigingPredictionWeights(const TrainingSet& t, Kernel kernel, Trend trend,
                                         const Eigen::VectorXd& length_scales, double nugget,
                                         const Eigen::VectorXd& x);

// Returns the concentrated negative log likelihood (sigma2 and GLS beta profiled out; REML
// when `reml`) at log length scales (and log nugget as the last entry when `with_nugget`),
// and its gradient in `grad` when non-null.
double krigingNegLogLikelihood(const TrainingSet& t, const Eigen::VectorXd& y, Kernel kernel,
                               Trend trend, const Eigen::VectorXd& log_params, bool with_nugget,
                               double fixed_nugget, Eigen::VectorXd* grad, bool reml = false);

// Returns the leave-one-out residuals y_i - yhat_{-i} in closed form (Dubrule's formula with
// the trend re-estimated: e = Q y / diag(Q), Q = Rinv - RinvH G RinvH^T).
Eigen::VectorXd krigingLooResiduals(const Interpolant& m, const Eigen::VectorXd& y);

}  // namespace isoquad::rom
