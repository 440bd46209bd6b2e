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

// How the kriging hyperparameters of the K modes are chosen (docs/rom.md, "Large families").
enum class HyperparameterSharing {
  PerMode,  // each mode its own likelihood fit: K fits of O(n^3) per evaluation
  Shared,   // one set for all modes (shared_criterion); one factorisation serves all K
  Auto,     // Shared above RomOptions::shared_above instances, else PerMode
};

struct RomOptions {
  Truncation truncation;
  PodMethod pod = PodMethod::Gram;
  InterpolationKind interpolation = InterpolationKind::Kriging;
  KrigingOptions kriging;
  RbfOptions rbf;
  std::map<std::string, double> periods;  // parameter name -> period (parameter units)
  std::map<std::string, std::string> units;  // parameter name -> unit label (absent: none)
  std::string length_unit;
  int threads = 0;                        // mode fits in parallel; 0: hardware threads
  HyperparameterSharing sharing = HyperparameterSharing::Auto;
  int shared_above = 100;                 // Auto: shared when the instance count exceeds this
  SharedCriterion shared_criterion = SharedCriterion::LeaveOneOut;  // what the shared fit optimises
  int shared_fit_modes = 0;               // Shared: modes the criterion sees (0: all K)
  // Shared: the leading modes refitted each by its own likelihood, warm-started from the
  // shared length scales (one start); a refit is kept only when its LOO RMS is lower.
  int shared_refine_modes = 10;
};

// Returns the ROM of `snapshots` (consumed: its matrix is centred in place and dropped) at
// the n x D raw parameter values `params` named `names`; throws std::runtime_error on a
// constant parameter, an unknown periodic parameter or unit, or a failed fit.
Rom buildRom(Snapshots&& snapshots, const std::vector<std::string>& names, const Eigen::MatrixXd& params,
             const RomOptions& options, Progress& progress);

}  // namespace isoquad::rom
