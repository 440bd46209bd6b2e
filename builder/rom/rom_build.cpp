#include "rom/rom_build.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>

#include "rom/loo_rebuild.h"
#include "util/parallel_for.h"

namespace isoquad::rom {
namespace {

std::vector<ParameterSpec> parameterSpecs(const std::vector<std::string>& names, const Eigen::MatrixXd& params,
                                          const RomOptions& o) {
  if (Eigen::Index(names.size()) != params.cols())
    throw std::invalid_argument("buildRom: " + std::to_string(names.size()) + " names for " +
                                std::to_string(params.cols()) + " parameter columns");
  std::vector<ParameterSpec> specs;
  for (Eigen::Index d = 0; d < params.cols(); ++d) {
    ParameterSpec p;
    p.name = names[size_t(d)];
    p.min = params.col(d).minCoeff();
    p.max = params.col(d).maxCoeff();
    if (!(p.max > p.min))
      throw std::runtime_error("parameter '" + p.name + "' has the same value in every instance (" +
                               std::to_string(p.min) + "): nothing to interpolate, drop the column");
    p.default_value = 0.5 * (p.min + p.max);
    if (auto it = o.units.find(p.name); it != o.units.end()) p.unit = it->second;
    if (auto it = o.periods.find(p.name); it != o.periods.end()) {
      if (!(it->second > 0)) throw std::runtime_error("period of '" + p.name + "' must be > 0");
      p.period = it->second;
    }
    specs.push_back(p);
  }
  auto known = [&](const std::string& name) { return std::find(names.begin(), names.end(), name) != names.end(); };
  for (const auto& [name, period] : o.periods)
    if (!known(name)) throw std::runtime_error("periodic parameter '" + name + "' is not a column of the table");
  for (const auto& [name, unit] : o.units)
    if (!known(name)) throw std::runtime_error("the unit of parameter '" + name + "' is given but it is not a column of the table");
  return specs;
}

bool sharedFit(const RomOptions& o, Eigen::Index n) {
  if (o.interpolation != InterpolationKind::Kriging) return false;
  return o.sharing == HyperparameterSharing::Shared ||
         (o.sharing == HyperparameterSharing::Auto && n > Eigen::Index(o.shared_above));
}

// Fits the K interpolants: one shared likelihood (its starts in parallel), or each mode its
// own, modes in parallel (each fit is independent and deterministic).
std::vector<Interpolant> fitModes(const TrainingSet& t, const Eigen::MatrixXd& C, const RomOptions& o,
                                  Progress& progress) {
  const int K = int(C.cols());
  if (sharedFit(o, C.rows())) {
    progress.report("interpolation", 0, 0, "hyperparameters shared by " + std::to_string(K) + " modes");
    std::vector<Interpolant> shared = fitKrigingShared(t, C, o.kriging, o.shared_criterion, o.shared_fit_modes,
                                                       o.threads);
    const int refine = std::min(K, std::max(0, o.shared_refine_modes));
    std::vector<Interpolant> refits(static_cast<size_t>(refine));
    std::atomic<int> finished{0};
    parallelFor(refine, o.threads, [&](int k) {
      KrigingOptions ko = o.kriging;
      ko.starts = 1;
      ko.start_length_scales = shared[size_t(k)].length_scales;
      refits[size_t(k)] = fitKriging(t, C.col(k), ko);
      progress.report("interpolation", size_t(++finished), size_t(refine), "leading modes refitted");
    });
    for (int k = 0; k < refine; ++k)
      if (refits[size_t(k)].loo_rms < shared[size_t(k)].loo_rms) shared[size_t(k)] = std::move(refits[size_t(k)]);
    return shared;
  }
  std::vector<Interpolant> out(static_cast<size_t>(K));
  std::atomic<int> finished{0};
  parallelFor(K, o.threads, [&](int k) {
    if (o.interpolation == InterpolationKind::Kriging) {
      KrigingOptions ko = o.kriging;
      ko.seed = o.kriging.seed + unsigned(k);
      out[size_t(k)] = fitKriging(t, C.col(k), ko);
    } else {
      out[size_t(k)] = fitRbf(t, C.col(k), o.rbf);
    }
    progress.report("interpolation", size_t(++finished), size_t(K), "mode fits");
  });
  return out;
}

}  // namespace

Rom buildRom(Snapshots&& snapshots, const std::vector<std::string>& names, const Eigen::MatrixXd& params,
             const RomOptions& o, Progress& progress) {
  Eigen::MatrixXd& X = snapshots.matrix;
  const Eigen::Index n = X.cols(), N = X.rows() / 3;
  if (params.rows() != n)
    throw std::invalid_argument("buildRom: " + std::to_string(params.rows()) + " parameter rows for " +
                                std::to_string(n) + " snapshots");
  Rom rom;
  rom.parameters = parameterSpecs(names, params, o);
  rom.length_unit = o.length_unit;
  rom.kind = o.interpolation;
  const Eigen::Index D = params.cols();
  rom.training.points.resize(n, D);
  rom.training.periods = Eigen::VectorXd::Zero(D);
  for (Eigen::Index d = 0; d < D; ++d) {
    const ParameterSpec& p = rom.parameters[size_t(d)];
    rom.training.points.col(d) = (params.col(d).array() - p.min) / (p.max - p.min);
    rom.training.periods(d) = p.period / (p.max - p.min);
  }
  if (rom.training.periods.maxCoeff() > 0 && o.interpolation == InterpolationKind::Kriging &&
      o.kriging.trend == Trend::Linear)
    throw std::runtime_error("a linear trend is not periodic: use --trend constant with periodic parameters");
  if (rom.training.periods.maxCoeff() > 0 && o.interpolation == InterpolationKind::Rbf &&
      o.rbf.trend == Trend::Linear)
    throw std::runtime_error("a linear tail is not periodic: use --interp rbf --kernel mq --trend constant");

  progress.report("pod", 0, 0, std::to_string(X.rows()) + " x " + std::to_string(n));
  Pod pod = computePod(X, o.pod, o.truncation);
  const int K = int(pod.modes.cols());
  progress.done("pod", std::to_string(K) + " modes" + (pod.capped ? " (capped at the numerical rank)" : ""));

  rom.interpolants = fitModes(rom.training, pod.coefficients, o, progress);
  progress.done("interpolation", std::to_string(K) + " modes");

  // Leave-one-out in length units: every snapshot predicted by the ROM rebuilt without it
  // (POD redone from the Gram matrix, interpolants refitted; loo_rebuild.h).
  progress.report("leave-one-out", 0, 0, std::to_string(n) + " rebuilds");
  Eigen::MatrixXd gram(n, n);
  gram.setZero();
  gram.selfadjointView<Eigen::Lower>().rankUpdate(X.transpose());
  gram = gram.selfadjointView<Eigen::Lower>();
  const Eigen::MatrixXd U = leaveOneOutWeights(gram, rom.training, rom.interpolants, o.threads);
  RomErrors& err = rom.errors;
  err.loo_rms_per_instance.resize(n);
  err.loo_max_per_instance.resize(n);
  double sum2 = 0, truncation2 = 0;
  // Residuals a block of snapshots at a time: matrix products instead of n passes over the
  // 3N x n snapshots (at 500 x 30k vertices each pass reads 360 MB).
  const Eigen::Index block = 64;
  Eigen::MatrixXd R;
  for (Eigen::Index i0 = 0; i0 < n; i0 += block) {
    const Eigen::Index b = std::min(block, n - i0);
    R = X.middleCols(i0, b);
    R.noalias() -= pod.modes * pod.coefficients.middleRows(i0, b).transpose();
    truncation2 += R.squaredNorm();
    R = X.middleCols(i0, b);
    R.noalias() -= X * U.middleCols(i0, b);
    for (Eigen::Index j = 0; j < b; ++j) {
      double s = 0, mx = 0;
      for (Eigen::Index v = 0; v < N; ++v) {
        const double d2 = R.col(j).segment<3>(3 * v).squaredNorm();
        s += d2;
        mx = std::max(mx, d2);
      }
      sum2 += s;
      err.loo_rms_per_instance(i0 + j) = std::sqrt(s / double(N));
      err.loo_max_per_instance(i0 + j) = std::sqrt(mx);
    }
  }
  progress.done("leave-one-out");
  err.loo_rms_length = std::sqrt(sum2 / double(N * n));
  err.loo_max_length = err.loo_max_per_instance.maxCoeff();
  err.projection_rms = projectionRms(pod.singular_values, K, N, truncation2);
  err.truncation_rms = err.projection_rms(K);
  const double kept = pod.singular_values.head(K).squaredNorm(), total = kept + truncation2;
  err.captured_energy = total > 0 ? kept / total : 1.0;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (Eigen::Index v = 0; v < N; ++v) {
    lo = lo.cwiseMin(pod.mean.segment<3>(3 * v));
    hi = hi.cwiseMax(pod.mean.segment<3>(3 * v));
  }
  err.bbox_diagonal = (hi - lo).norm();

  rom.topology = std::move(snapshots.topology);
  X.resize(0, 0);  // the snapshots are consumed
  rom.mean = std::move(pod.mean);
  rom.modes = std::move(pod.modes);
  rom.singular_values = std::move(pod.singular_values);
  rom.coefficients = std::move(pod.coefficients);
  return rom;
}

}  // namespace isoquad::rom
