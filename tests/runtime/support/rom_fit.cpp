#include "rom_fit.h"

#include <Eigen/Dense>
#include <cmath>

namespace isoquad::test {

double kernelValue(fb::KernelKind kind, double d2) {
  const double d = std::sqrt(d2);
  switch (kind) {
    case fb::KernelKind::SquaredExponential: return std::exp(-d2 / 2);
    case fb::KernelKind::Matern52: return (1 + std::sqrt(5.0) * d + 5.0 / 3.0 * d2) * std::exp(-std::sqrt(5.0) * d);
    case fb::KernelKind::ThinPlateSpline: return d > 0 ? d2 * std::log(d) : 0.0;
    case fb::KernelKind::Multiquadric: return std::sqrt(1 + d2);
    case fb::KernelKind::Gaussian: return std::exp(-d2);
  }
  return 0;
}

namespace {

double dist2(const std::vector<ParamDef>& params, const double* a, const double* b, double l) {
  double s = 0;
  for (size_t d = 0; d < params.size(); ++d) {
    double t = (a[d] - b[d]) / l;
    if (params[d].period > 0) {
      double p = params[d].period / (params[d].max - params[d].min);
      t = std::sin(M_PI * (a[d] - b[d]) / p) * p / (M_PI * l);
    }
    s += t * t;
  }
  return s;
}

Eigen::MatrixXd trendMatrix(fb::TrendKind trend, const Eigen::MatrixXd& X) {
  const Eigen::Index n = X.rows(), D = X.cols();
  if (trend == fb::TrendKind::None) return Eigen::MatrixXd(n, 0);
  if (trend == fb::TrendKind::Constant) return Eigen::MatrixXd::Ones(n, 1);
  Eigen::MatrixXd H(n, 1 + D);
  H.col(0).setOnes();
  H.rightCols(D) = X;
  return H;
}

std::vector<double> rowMajor(const Eigen::MatrixXd& m) {
  std::vector<double> v((size_t)m.size());
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) v[(size_t)(i * m.cols() + j)] = m(i, j);
  return v;
}

}  // namespace

RomParts fitRom(const std::vector<ParamDef>& params, const std::vector<uint32_t>& quads,
                size_t N, const std::vector<std::vector<double>>& points, const Shape& shape,
                const FitOptions& o) {
  const size_t n = points.size(), D = params.size(), n3 = 3 * N;
  Eigen::MatrixXd S(n3, n), X(n, D);
  for (size_t i = 0; i < n; ++i) {
    auto s = shape(points[i]);
    S.col((Eigen::Index)i) = Eigen::Map<Eigen::VectorXd>(s.data(), (Eigen::Index)n3);
    for (size_t d = 0; d < D; ++d)
      X((Eigen::Index)i, (Eigen::Index)d) = (points[i][d] - params[d].min) / (params[d].max - params[d].min);
  }
  Eigen::VectorXd mean = S.rowwise().mean();
  Eigen::MatrixXd C = S.colwise() - mean;
  // Method of snapshots: eigenvectors of the n x n Gram matrix give the POD modes.
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(C.transpose() * C);
  Eigen::VectorXd lambda = eig.eigenvalues().reverse().cwiseMax(0.0);
  Eigen::MatrixXd V = eig.eigenvectors().rowwise().reverse();
  size_t K = o.modes;
  if (K == 0)
    while (K < n && lambda((Eigen::Index)K) > 1e-12 * lambda(0)) ++K;
  Eigen::MatrixXd modes(n3, K);
  for (size_t k = 0; k < K; ++k)
    modes.col((Eigen::Index)k) = C * V.col((Eigen::Index)k) / std::sqrt(lambda((Eigen::Index)k));
  Eigen::MatrixXd coef = C.transpose() * modes;  // n x K

  RomParts p;
  p.params = params;
  p.vertex_count = (uint32_t)N;
  p.quads = quads;
  p.mean.assign(mean.data(), mean.data() + n3);
  p.mode_count = (uint32_t)K;
  for (size_t k = 0; k < K; ++k)
    for (size_t i = 0; i < n3; ++i) p.modes.push_back((float)modes((Eigen::Index)i, (Eigen::Index)k));
  for (size_t i = 0; i < n; ++i) p.singular_values.push_back(std::sqrt(lambda((Eigen::Index)i)));
  p.snapshot_count = (uint32_t)n;
  p.kind = o.kind;
  p.training_points = rowMajor(X);
  p.training_coefficients = rowMajor(coef);
  double total = lambda.sum(), kept = lambda.head((Eigen::Index)K).sum();
  p.captured_energy = total > 0 ? kept / total : 1;
  for (size_t k = 0; k <= K; ++k)
    p.projection_rms.push_back(std::sqrt(lambda.tail((Eigen::Index)(n - k)).sum() / (double)(n * N)));
  p.truncation_rms = p.projection_rms[K];
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (size_t v = 0; v < N; ++v) {
    Eigen::Vector3d q = mean.segment((Eigen::Index)(3 * v), 3);
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  p.bbox_diagonal = (hi - lo).norm();

  Eigen::MatrixXd R(n, n);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j)
      R((Eigen::Index)i, (Eigen::Index)j) =
          kernelValue(o.kernel, dist2(params, &p.training_points[i * D], &p.training_points[j * D], o.length_scale));
  Eigen::MatrixXd H = trendMatrix(o.trend, X);
  const Eigen::Index pt = H.cols();
  for (size_t k = 0; k < K; ++k) {
    InterpolantParts in;
    in.kernel = o.kernel;
    in.trend = o.trend;
    in.length_scales.assign(D, o.length_scale);
    Eigen::VectorXd y = coef.col((Eigen::Index)k);
    Eigen::VectorXd alpha, beta;
    if (o.kind == fb::InterpolationKind::Kriging) {
      Eigen::MatrixXd Rn = R + o.nugget * Eigen::MatrixXd::Identity((Eigen::Index)n, (Eigen::Index)n);
      Eigen::MatrixXd Rinv = Rn.fullPivLu().inverse();
      Eigen::MatrixXd RinvH = Rinv * H;
      Eigen::MatrixXd G = pt ? Eigen::MatrixXd((H.transpose() * RinvH).inverse()) : Eigen::MatrixXd(0, 0);
      beta = pt ? Eigen::VectorXd(G * (RinvH.transpose() * y)) : Eigen::VectorXd(0);
      Eigen::VectorXd res = y - H * beta;
      alpha = Rinv * res;
      in.sigma2 = res.dot(alpha) / (double)std::max<Eigen::Index>((Eigen::Index)n - pt, 1);
      in.nugget = o.nugget;
      if (o.variance) {
        in.r_inverse = rowMajor(Rinv);
        in.r_inverse_h = rowMajor(RinvH);
        in.g = rowMajor(G);
      }
      double loo = 0;  // closed-form LOO residuals (trend held fixed)
      for (size_t i = 0; i < n; ++i) loo += std::pow(alpha((Eigen::Index)i) / Rinv((Eigen::Index)i, (Eigen::Index)i), 2);
      in.loo_rms = std::sqrt(loo / (double)n);
    } else {
      // RBF with polynomial tail: [Phi H; H^T 0] [alpha; beta] = [y; 0].
      Eigen::MatrixXd A = Eigen::MatrixXd::Zero((Eigen::Index)n + pt, (Eigen::Index)n + pt);
      A.topLeftCorner((Eigen::Index)n, (Eigen::Index)n) = R;
      A.topRightCorner((Eigen::Index)n, pt) = H;
      A.bottomLeftCorner(pt, (Eigen::Index)n) = H.transpose();
      Eigen::VectorXd rhs = Eigen::VectorXd::Zero((Eigen::Index)n + pt);
      rhs.head((Eigen::Index)n) = y;
      Eigen::VectorXd sol = A.fullPivLu().solve(rhs);
      alpha = sol.head((Eigen::Index)n);
      beta = sol.tail(pt);
    }
    in.alpha.assign(alpha.data(), alpha.data() + alpha.size());
    in.beta.assign(beta.data(), beta.data() + beta.size());
    p.interp.push_back(std::move(in));
  }
  return p;
}

}  // namespace isoquad::test
