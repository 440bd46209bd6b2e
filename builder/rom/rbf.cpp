#include "rom/rbf.h"

#include <cmath>
#include <stdexcept>

namespace isoquad::rom {
namespace {

Eigen::MatrixXd saddleMatrix(const TrainingSet& t, Kernel kernel, Trend trend,
                             const Eigen::VectorXd& lengths) {
  const Eigen::Index n = t.points.rows();
  const Eigen::MatrixXd P = trendMatrix(trend, t.points);
  const Eigen::Index p = P.cols();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n + p, n + p);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j <= i; ++j)
      A(i, j) = A(j, i) = kernelValue(
          kernel, scaledDistance(t.points.row(i).transpose(), t.points.row(j).transpose(), lengths, t.periods));
  A.topRightCorner(n, p) = P;
  A.bottomLeftCorner(p, n) = P.transpose();
  return A;
}

Eigen::MatrixXd saddleInverse(const Eigen::MatrixXd& A) {
  Eigen::FullPivLU<Eigen::MatrixXd> lu(A);
  if (!lu.isInvertible())
    throw std::runtime_error("rbf: singular system (training points not unisolvent for the polynomial tail)");
  return lu.inverse();
}

}  // namespace

Interpolant fitRbfFixed(const TrainingSet& t, const Eigen::VectorXd& y, Kernel kernel, Trend trend,
                        const Eigen::VectorXd& length_scales) {
  if (kernel != Kernel::ThinPlateSpline && kernel != Kernel::Multiquadric)
    throw std::invalid_argument("rbf needs the tps or mq kernel");
  if (kernel == Kernel::ThinPlateSpline && trend != Trend::Linear)
    throw std::invalid_argument("rbf: the thin-plate spline needs the linear tail (--trend linear)");
  const Eigen::Index n = t.points.rows();
  const Eigen::MatrixXd Ainv = saddleInverse(saddleMatrix(t, kernel, trend, length_scales));
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(Ainv.rows());
  rhs.head(n) = y;
  const Eigen::VectorXd c = Ainv * rhs;
  Interpolant m;
  m.kind = InterpolationKind::Rbf;
  m.kernel = kernel;
  m.trend = trend;
  m.length_scales = length_scales;
  m.alpha = c.head(n);
  m.beta = c.tail(c.size() - n);
  const Eigen::VectorXd e = c.head(n).cwiseQuotient(Ainv.diagonal().head(n));
  m.loo_rms = std::sqrt(e.squaredNorm() / double(n));
  return m;
}

Interpolant fitRbf(const TrainingSet& t, const Eigen::VectorXd& y, const RbfOptions& o) {
  const Eigen::Index D = t.points.cols();
  if (o.length_scale > 0)
    return fitRbfFixed(t, y, o.kernel, o.trend, Eigen::VectorXd::Constant(D, o.length_scale));
  Interpolant best;
  bool have = false;
  for (int k = 0; k < 25; ++k) {
    const double l = 0.05 * std::pow(400.0, k / 24.0);
    try {
      Interpolant m = fitRbfFixed(t, y, o.kernel, o.trend, Eigen::VectorXd::Constant(D, l));
      if (!have || m.loo_rms < best.loo_rms) best = std::move(m), have = true;
    } catch (const std::runtime_error&) {
      // this scale gives a singular system; others may not
    }
  }
  if (!have) throw std::runtime_error("rbf: singular system at every length scale");
  return best;
}

Eigen::VectorXd rbfLooResiduals(const Interpolant& m, const TrainingSet& t, const Eigen::VectorXd& y) {
  const Eigen::Index n = t.points.rows();
  const Eigen::MatrixXd Ainv = saddleInverse(saddleMatrix(t, m.kernel, m.trend, m.length_scales));
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(Ainv.rows());
  rhs.head(n) = y;
  const Eigen::VectorXd c = Ainv * rhs;
  return c.head(n).cwiseQuotient(Ainv.diagonal().head(n));
}

}  // namespace isoquad::rom
