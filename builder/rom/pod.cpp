#include "rom/pod.h"

#include <cmath>
#include <stdexcept>

namespace isoquad::rom {

int chooseModeCount(const Eigen::VectorXd& sv, const Truncation& t, bool* capped) {
  const Eigen::Index n = sv.size();
  // Directions with sigma below this are round-off (the Gram method squares the condition
  // number, so its modes there are not even orthogonal): never kept.
  const double tiny = sv.size() ? 1e-7 * sv(0) : 0;
  int rank = 0;
  while (rank < n && sv(rank) > tiny) ++rank;
  int K;
  if (t.modes > 0) {
    K = t.modes;
  } else {
    const double total = sv.squaredNorm();
    double acc = 0;
    K = 0;
    while (K < n && (total == 0 || acc < t.energy * total)) acc += sv(K) * sv(K), ++K;
  }
  if (capped) *capped = K > rank;
  return std::min(K, rank);
}

Pod computePod(Eigen::MatrixXd& X, PodMethod method, const Truncation& t) {
  if (X.cols() < 2) throw std::invalid_argument("POD needs at least 2 snapshots");
  Pod p;
  p.mean = X.rowwise().mean();
  X.colwise() -= p.mean;
  Eigen::MatrixXd V;  // n x n right singular vectors
  Eigen::MatrixXd U;  // only for the SVD method
  if (method == PodMethod::Gram) {
    Eigen::MatrixXd G(X.cols(), X.cols());
    G.setZero();
    G.selfadjointView<Eigen::Lower>().rankUpdate(X.transpose());
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(G.selfadjointView<Eigen::Lower>());
    if (es.info() != Eigen::Success) throw std::runtime_error("POD: eigensolver failed");
    const Eigen::Index n = X.cols();
    p.singular_values.resize(n);
    V.resize(n, n);
    for (Eigen::Index k = 0; k < n; ++k) {  // eigenvalues come ascending
      p.singular_values(k) = std::sqrt(std::max(0.0, es.eigenvalues()(n - 1 - k)));
      V.col(k) = es.eigenvectors().col(n - 1 - k);
    }
  } else {
    Eigen::BDCSVD<Eigen::MatrixXd> svd(X, Eigen::ComputeThinU | Eigen::ComputeThinV);
    p.singular_values = svd.singularValues();
    V = svd.matrixV();
    U = svd.matrixU();
  }
  const int K = chooseModeCount(p.singular_values, t, &p.capped);
  if (K == 0) throw std::runtime_error("POD: all snapshots are identical (no mode to keep)");
  if (method == PodMethod::Gram) {
    p.modes.noalias() = X * V.leftCols(K);
    for (int k = 0; k < K; ++k) p.modes.col(k) /= p.singular_values(k);
  } else {
    p.modes = U.leftCols(K);
  }
  p.coefficients = V.leftCols(K) * p.singular_values.head(K).asDiagonal();
  return p;
}

Eigen::VectorXd projectionRms(const Eigen::VectorXd& sv, int K, Eigen::Index vertex_count,
                              double residual_squared) {
  Eigen::VectorXd r(K + 1);
  const double denom = double(sv.size()) * double(vertex_count);
  const double tail = residual_squared >= 0 ? residual_squared : sv.tail(sv.size() - K).squaredNorm();
  for (int k = 0; k <= K; ++k) r(k) = std::sqrt((tail + sv.segment(k, K - k).squaredNorm()) / denom);
  return r;
}

}  // namespace isoquad::rom
