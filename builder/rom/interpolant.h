#pragma once
// One POD mode's interpolation model over normalised parameters, exactly as the ROM file
// stores it (formats/isoquad_rom.fbs, table Interpolant):
//   c(x) = h(x)^T beta + sum_i alpha_i k(d(x, X_i))
// with k the kriging correlation r or the RBF phi, and d the scaled (optionally periodic)
// distance. Kriging also carries what its variance needs (Rinv, RinvH, G, sigma2).
#include <Eigen/Dense>

namespace isoquad::rom {

enum class Kernel { SquaredExponential, Matern52, ThinPlateSpline, Multiquadric };
enum class Trend { None, Constant, Linear };
enum class InterpolationKind { Kriging, Rbf };

// Training inputs shared by every mode: points normalised to [0,1]^D, and per dimension the
// period in normalised units (0: not periodic).
struct TrainingSet {
  Eigen::MatrixXd points;   // n x D
  Eigen::VectorXd periods;  // D
};

struct Interpolant {
  InterpolationKind kind = InterpolationKind::Kriging;
  Kernel kernel = Kernel::SquaredExponential;
  Trend trend = Trend::Constant;
  Eigen::VectorXd length_scales;  // D, > 0
  Eigen::VectorXd beta;           // p trend coefficients
  Eigen::VectorXd alpha;          // n weights
  double sigma2 = 0, nugget = 0;  // kriging only
  Eigen::MatrixXd r_inverse;      // n x n, kriging only
  Eigen::MatrixXd r_inverse_h;    // n x p, kriging only
  Eigen::MatrixXd g;              // p x p, (H^T Rinv H)^-1, kriging only
  double loo_rms = 0;             // leave-one-out RMS of this mode's coefficient
  double log_likelihood = 0;      // concentrated log marginal likelihood (kriging)
};

// Returns the number of trend terms p for D parameters.
int trendSize(Trend trend, int dims);
// Returns h(x), the trend basis at x.
Eigen::VectorXd trendBasis(Trend trend, const Eigen::VectorXd& x);
// Returns H, the n x p trend matrix of the rows of `points`.
Eigen::MatrixXd trendMatrix(Trend trend, const Eigen::MatrixXd& points);
// Returns the scaled distance d(a, b) of the schema (periodic dimensions use the sine form).
double scaledDistance(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                      const Eigen::VectorXd& length_scales, const Eigen::VectorXd& periods);
// Returns k(d): the kriging correlation or the RBF function of `kernel`.
double kernelValue(Kernel kernel, double d);
// Returns the vector [k(d(x, X_i))]_i over the training points.
Eigen::VectorXd kernelVector(const Interpolant& m, const TrainingSet& t, const Eigen::VectorXd& x);
// Returns the model's prediction c(x).
double predict(const Interpolant& m, const TrainingSet& t, const Eigen::VectorXd& x);
// Returns the kriging variance s2(x) (0 for RBF).
double predictVariance(const Interpolant& m, const TrainingSet& t, const Eigen::VectorXd& x);

}  // namespace isoquad::rom
