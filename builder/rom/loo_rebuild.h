#pragma once
// Leave-one-out of the whole ROM, not just of each mode's coefficient: for every snapshot i,
// the POD is recomputed without it (from the Gram matrix, no 3N-sized work) and each mode's
// interpolant refitted on the other n-1 points with the full model's hyperparameters.
#include <vector>

#include <Eigen/Dense>

#include "rom/interpolant.h"

namespace isoquad::rom {

// Returns the n x n weights U such that the ROM built without snapshot i predicts it as
// Y U.col(i), Y the snapshots centred by the full mean (U(i, i) = 0); `gram` = Y^T Y.
// Simplification (said here and in the report): the length scales, nugget and RBF scale of
// the full model's mode k are reused for the rebuilt mode k, not re-optimised.
// Snapshots are processed by `threads` threads (each column of U is independent).
Eigen::MatrixXd leaveOneOutWeights(const Eigen::MatrixXd& gram, const TrainingSet& training,
                                   const std::vector<Interpolant>& models, int threads = 1);

}  // namespace isoquad::rom
