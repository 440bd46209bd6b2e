#include "rom/loo_rebuild.h"

#include <cmath>
#include <stdexcept>

#include "rom/kriging.h"
#include "rom/rbf.h"
#include "util/parallel_for.h"

namespace isoquad::rom {

namespace {

bool sameHyperparameters(const Interpolant& a, const Interpolant& b) {
  return a.kernel == b.kernel && a.trend == b.trend && a.nugget == b.nugget && a.length_scales == b.length_scales;
}

// Fills column i of U: the weights of the ROM rebuilt without snapshot i.
void leaveOut(Eigen::Index i, const Eigen::MatrixXd& gram, const TrainingSet& training,
              const std::vector<Interpolant>& models, Eigen::MatrixXd& U) {
  const Eigen::Index n = gram.rows(), m = n - 1, D = training.points.cols();
  const int K = int(models.size());
  std::vector<Eigen::Index> keep(static_cast<size_t>(m));
  {
    for (Eigen::Index r = 0, k = 0; r < n; ++r)
      if (r != i) keep[size_t(k++)] = r;
    Eigen::MatrixXd GS(m, m), XS(m, D);
    Eigen::VectorXd gi(m);
    for (Eigen::Index a = 0; a < m; ++a) {
      gi(a) = gram(keep[size_t(a)], i);
      XS.row(a) = training.points.row(keep[size_t(a)]);
      for (Eigen::Index b = 0; b < m; ++b) GS(a, b) = gram(keep[size_t(a)], keep[size_t(b)]);
    }
    // Gram of the other snapshots centred by their own mean: J GS J, J = I - 11^T/m.
    const Eigen::VectorXd row_mean = GS.rowwise().mean();
    const double all_mean = row_mean.mean();
    Eigen::MatrixXd Gc = GS;
    Gc.colwise() -= row_mean;
    Gc.rowwise() -= row_mean.transpose();
    Gc.array() += all_mean;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Gc);
    if (es.info() != Eigen::Success) throw std::runtime_error("leave-one-out POD: eigensolver failed");
    const double s1 = std::sqrt(std::max(0.0, es.eigenvalues()(m - 1)));
    // Same rule as computePod: directions below 1e-7 sigma_1 are round-off.
    int Ki = 0;
    while (Ki < K && Ki < m && std::sqrt(std::max(0.0, es.eigenvalues()(m - 1 - Ki))) > 1e-7 * s1) ++Ki;
    // Coefficients of the left-out snapshot are not needed: only its prediction c_hat.
    TrainingSet ts{XS, training.periods};
    const Eigen::VectorXd xi = training.points.row(i).transpose();
    Eigen::VectorXd w = Eigen::VectorXd::Zero(m);  // weights on the centred other snapshots
    // A kriging prediction is linear in the values: wk^T y, wk from the hyperparameters alone,
    // so modes sharing them (the shared fit) share one factorisation of the m x m matrix.
    Eigen::VectorXd wk;
    const Interpolant* wk_of = nullptr;
    for (int k = 0; k < Ki; ++k) {
      const Eigen::VectorXd v = es.eigenvectors().col(m - 1 - k);
      const double sigma = std::sqrt(es.eigenvalues()(m - 1 - k));
      const Eigen::VectorXd y = sigma * v;  // training coefficients of rebuilt mode k
      const Interpolant& full = models[size_t(k)];
      double c_hat;
      if (full.kind == InterpolationKind::Kriging) {
        if (!wk_of || !sameHyperparameters(*wk_of, full)) {
          wk = krigingPredictionWeights(ts, full.kernel, full.trend, full.length_scales, full.nugget, xi);
          wk_of = &full;
        }
        c_hat = wk.dot(y);
      } else {
        const Interpolant mi = fitRbfFixed(ts, y, full.kernel, full.trend, full.length_scales);
        c_hat = predict(mi, ts, xi);
      }
      w += v * (c_hat / sigma);  // mode k = Y_S J v / sigma, and J v = v
    }
    // prediction = mean_S + Y_S w: weights 1/m + w_a on the other snapshots.
    for (Eigen::Index a = 0; a < m; ++a) U(keep[size_t(a)], i) = 1.0 / double(m) + w(a);
  }
}

}  // namespace

Eigen::MatrixXd leaveOneOutWeights(const Eigen::MatrixXd& gram, const TrainingSet& training,
                                   const std::vector<Interpolant>& models, int threads) {
  const Eigen::Index n = gram.rows();
  Eigen::MatrixXd U = Eigen::MatrixXd::Zero(n, n);
  parallelFor(int(n), threads, [&](int i) { leaveOut(i, gram, training, models, U); });
  return U;
}

}  // namespace isoquad::rom
