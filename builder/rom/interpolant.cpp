#include "rom/interpolant.h"

#include <cmath>

namespace isoquad::rom {

int trendSize(Trend trend, int dims) {
  return trend == Trend::None ? 0 : trend == Trend::Constant ? 1 : 1 + dims;
}

Eigen::VectorXd trendBasis(Trend trend, const Eigen::VectorXd& x) {
  const int D = int(x.size());
  Eigen::VectorXd h(trendSize(trend, D));
  if (trend == Trend::None) return h;
  h(0) = 1;
  if (trend == Trend::Linear) h.tail(D) = x;
  return h;
}

Eigen::MatrixXd trendMatrix(Trend trend, const Eigen::MatrixXd& points) {
  const int n = int(points.rows()), D = int(points.cols());
  Eigen::MatrixXd H(n, trendSize(trend, D));
  if (trend == Trend::None) return H;
  H.col(0).setOnes();
  if (trend == Trend::Linear) H.rightCols(D) = points;
  return H;
}

double scaledDistance(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                      const Eigen::VectorXd& length_scales, const Eigen::VectorXd& periods) {
  double s2 = 0;
  for (Eigen::Index d = 0; d < a.size(); ++d) {
    double s = a(d) - b(d);
    if (periods.size() > d && periods(d) > 0)
      s = std::sin(M_PI * s / periods(d)) * periods(d) / M_PI;
    s /= length_scales(d);
    s2 += s * s;
  }
  return std::sqrt(s2);
}

double kernelValue(Kernel kernel, double d) {
  switch (kernel) {
    case Kernel::SquaredExponential: return std::exp(-0.5 * d * d);
    case Kernel::Matern52: {
      const double t = std::sqrt(5.0) * d;
      return (1 + t + t * t / 3) * std::exp(-t);
    }
    case Kernel::ThinPlateSpline: return d > 0 ? d * d * std::log(d) : 0.0;
    case Kernel::Multiquadric: return std::sqrt(1 + d * d);
  }
  return 0;
}

Eigen::VectorXd kernelVector(const Interpolant& m, const TrainingSet& t, const Eigen::VectorXd& x) {
  const Eigen::Index n = t.points.rows();
  Eigen::VectorXd k(n);
  for (Eigen::Index i = 0; i < n; ++i)
    k(i) = kernelValue(m.kernel, scaledDistance(x, t.points.row(i).transpose(), m.length_scales, t.periods));
  return k;
}

double predict(const Interpolant& m, const TrainingSet& t, const Eigen::VectorXd& x) {
  double c = kernelVector(m, t, x).dot(m.alpha);
  if (m.beta.size()) c += trendBasis(m.trend, x).dot(m.beta);
  return c;
}

double predictVariance(const Interpolant& m, const TrainingSet& t, const Eigen::VectorXd& x) {
  if (m.kind != InterpolationKind::Kriging) return 0;
  const Eigen::VectorXd r = kernelVector(m, t, x);
  double s = 1 + m.nugget - r.dot(m.r_inverse * r);
  if (m.g.size()) {
    const Eigen::VectorXd u = m.r_inverse_h.transpose() * r - trendBasis(m.trend, x);
    s += u.dot(m.g * u);
  }
  return std::max(0.0, m.sigma2 * s);
}

}  // namespace isoquad::rom
