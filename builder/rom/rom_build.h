#pragma once
// Builds a ROM from snapshots and their parameter values: POD, one interpolant per mode,
// leave-one-out and projection errors.
#include <map>
#include <string>
#include <vector>

#include "rom/kriging.h"
#include "rom/pod.h"
#include "rom/rbf.h"
#include "rom/rom.h"
#include "rom/snapshots.h"
#include "util/progress.h"

namespace isoquad::rom {

struct RomOptions {
  Truncation truncation;
  PodMethod pod = PodMethod::Gram;
  InterpolationKind interpolation = InterpolationKind::Kriging;
  KrigingOptions kriging;
  RbfOptions rbf;
  std::map<std::string, double> periods;  // parameter name -> period (parameter units)
  std::string length_unit;
  int threads = 0;                        // mode fits in parallel; 0: hardware threads
};

// Returns the ROM of `snapshots` (consumed: its matrix is centred in place and dropped) at
// the n x D raw parameter values `params` named `names`; throws std::runtime_error on a
// constant parameter, an unknown periodic parameter or a failed fit.
Rom buildRom(Snapshots&& snapshots, const std::vector<std::string>& names, const Eigen::MatrixXd& params,
             const RomOptions& options, Progress& progress);

}  // namespace isoquad::rom
