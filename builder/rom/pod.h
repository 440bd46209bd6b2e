#pragma once
// Proper orthogonal decomposition of a snapshot matrix: mean-centred, truncated SVD by the
// method of snapshots (n x n Gram eigenproblem) or Eigen's BDCSVD.
#include <Eigen/Dense>

namespace isoquad::rom {

enum class PodMethod { Gram, Svd };

struct Truncation {
  int modes = 0;          // > 0: exactly this many (capped at the numerical rank)
  double energy = 0.9999; // else: fewest modes capturing this fraction of sum sigma^2
};

struct Pod {
  Eigen::VectorXd mean;             // 3N
  Eigen::MatrixXd modes;            // 3N x K, orthonormal columns
  Eigen::VectorXd singular_values;  // all n of the centred matrix, descending
  Eigen::MatrixXd coefficients;     // n x K: row j = snapshot j's coefficients (length units)
  bool capped = false;              // K was lowered to the numerical rank
};

// Returns the POD of `snapshots`, which it centres in place (columns become x_j - mean) so
// no second 3N x n matrix is allocated.
Pod computePod(Eigen::MatrixXd& snapshots, PodMethod method, const Truncation& truncation);

// Returns the number of modes the truncation keeps for these singular values.
int chooseModeCount(const Eigen::VectorXd& singular_values, const Truncation& truncation, bool* capped = nullptr);

// Returns the RMS vertex error of the snapshots projected on the first k modes, k = 0..K,
// from the discarded singular values; `residual_squared` >= 0 replaces the tail beyond K by
// the measured ||X - modes modes^T X||^2 (the Gram method's trailing singular values are
// round-off of size 1e-8 sigma_1, far above the true residual of an exact family).
Eigen::VectorXd projectionRms(const Eigen::VectorXd& singular_values, int K, Eigen::Index vertex_count,
                              double residual_squared = -1);

}  // namespace isoquad::rom
