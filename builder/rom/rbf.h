#pragma once
// Radial basis function interpolation with a polynomial tail (thin-plate spline or
// multiquadric), the kriging alternative: exact at the training points, no variance.
#include <Eigen/Dense>

#include "rom/interpolant.h"

namespace isoquad::rom {

struct RbfOptions {
  Kernel kernel = Kernel::ThinPlateSpline;
  Trend trend = Trend::Linear;  // thin-plate splines need at least the linear tail
  double length_scale = 0;      // isotropic scale; 0: the one of 25 candidates in [0.05, 20]
                                // with the smallest leave-one-out RMS (Rippa's criterion)
};

// Returns the RBF model with the given length scales; throws std::runtime_error when the
// system is singular (points not unisolvent for the tail) or the kernel is not an RBF.
Interpolant fitRbfFixed(const TrainingSet& t, const Eigen::VectorXd& y, Kernel kernel, Trend trend,
                        const Eigen::VectorXd& length_scales);

// Returns the RBF model, its scale chosen as RbfOptions says.
Interpolant fitRbf(const TrainingSet& t, const Eigen::VectorXd& y, const RbfOptions& o);

// Returns the leave-one-out residuals y_i - yhat_{-i} in closed form (Rippa: e_i = c_i /
// [A^-1]_ii on the saddle-point system A = [Phi P; P^T 0], tail re-fitted).
Eigen::VectorXd rbfLooResiduals(const Interpolant& m, const TrainingSet& t, const Eigen::VectorXd& y);

}  // namespace isoquad::rom
