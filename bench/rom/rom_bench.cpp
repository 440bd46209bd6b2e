// ROM build time: 65 snapshots x 21,025 vertices with 6 parameters and 15 modes (the paper's
// casting part), 37 snapshots x 9 parameters; POD by the Gram method vs BDCSVD at 3N x 65.
// Snapshots are an analytic smooth family generated in memory (no file I/O in the timing).
#include <sys/resource.h>

#include <array>
#include <cmath>
#include <map>
#include <random>

#include <benchmark/benchmark.h>

#include "rom/pod.h"
#include "rom/rom_build.h"
#include "sheet_family.h"

using namespace isoquad;
using namespace isoquad::rom;
using namespace isoquad::bench;

namespace {

const Family& family(int n, int D) {
  static const Family f65 = makeFamily(65, 6, 144), f37 = makeFamily(37, 9, 144);
  return n == 65 ? f65 : f37;
}

void BM_Pod(benchmark::State& state) {
  const Family& f = family(65, 6);
  const PodMethod method = state.range(0) ? PodMethod::Svd : PodMethod::Gram;
  Truncation t;
  t.modes = 15;
  for (auto _ : state) {
    state.PauseTiming();
    Eigen::MatrixXd X = f.snapshots.matrix;
    state.ResumeTiming();
    Pod p = computePod(X, method, t);
    benchmark::DoNotOptimize(p.modes.data());
  }
  state.SetLabel(std::string(method == PodMethod::Gram ? "gram" : "bdcsvd") + " 3N=" +
                 std::to_string(f.snapshots.matrix.rows()) + " n=65");
}
BENCHMARK(BM_Pod)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

// Whole build: POD, 15 kriging fits (REML, 6 starts, L-BFGS), LOO and projection errors.
void BM_BuildRom(benchmark::State& state) {
  const int n = int(state.range(0)), D = n == 65 ? 6 : 9;
  const Family& f = family(n, D);
  std::vector<std::string> names;
  for (int d = 0; d < D; ++d) names.push_back("p" + std::to_string(d));
  RomOptions o;
  o.truncation.modes = 15;
  o.interpolation = state.range(1) ? InterpolationKind::Rbf : InterpolationKind::Kriging;
  o.threads = int(state.range(2));
  Progress quiet;
  double loo = 0;
  for (auto _ : state) {
    state.PauseTiming();
    Snapshots s = f.snapshots;  // buildRom consumes its snapshots
    state.ResumeTiming();
    Rom rom = buildRom(std::move(s), names, f.params, o, quiet);
    loo = rom.errors.loo_rms_length / rom.errors.bbox_diagonal;
    benchmark::DoNotOptimize(rom.modes.data());
  }
  state.counters["loo_rel"] = loo;
  state.SetLabel(std::to_string(n) + " snapshots x " + std::to_string(f.snapshots.matrix.rows() / 3) + " vertices, " +
                 std::to_string(D) + " params, 15 modes, " + (state.range(1) ? "rbf" : "kriging") + ", " +
                 std::to_string(state.range(2)) + " threads");
}
BENCHMARK(BM_BuildRom)
    ->Args({65, 0, 2})->Args({65, 0, 1})->Args({37, 0, 2})->Args({37, 0, 1})->Args({65, 1, 2})->Args({37, 1, 2})
    ->Unit(benchmark::kMillisecond)->Iterations(3);

// Large families (docs/rom.md, "Large families"): n snapshots x (g+1)^2 vertices, D parameters
// (10: enough non-linearity for 100+ numerically non-zero modes), K modes, kriging with shared or per-mode hyperparameters on 2 threads. One iteration: the
// 500 x 100 x 30k case takes minutes. Peak RSS of the whole process is reported (MB).
void BM_LargeFamily(benchmark::State& state) {
  const int n = int(state.range(0)), K = int(state.range(1)), g = int(state.range(2)), D = int(state.range(4));
  static std::map<std::array<int, 3>, Family> cache;
  auto it = cache.find({n, g, D});
  if (it == cache.end()) it = cache.emplace(std::array<int, 3>{n, g, D}, makeFamily(n, D, g)).first;
  const Family& f = it->second;
  std::vector<std::string> names;
  for (int d = 0; d < D; ++d) names.push_back("p" + std::to_string(d));
  RomOptions o;
  o.truncation.modes = K;
  o.sharing = state.range(3) ? HyperparameterSharing::Shared : HyperparameterSharing::PerMode;
  o.threads = 2;
  Progress quiet;
  double loo = 0;
  int modes = 0;
  for (auto _ : state) {
    state.PauseTiming();
    Snapshots s = f.snapshots;
    state.ResumeTiming();
    Rom rom = buildRom(std::move(s), names, f.params, o, quiet);
    loo = rom.errors.loo_rms_length / rom.errors.bbox_diagonal;
    modes = rom.modeCount();
    benchmark::DoNotOptimize(rom.modes.data());
  }
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  state.counters["loo_rel"] = loo;
  state.counters["modes"] = modes;
  state.counters["peak_rss_mb"] = double(ru.ru_maxrss) / 1024;
  state.SetLabel(std::to_string(n) + " x " + std::to_string((g + 1) * (g + 1)) + " vertices, " + std::to_string(D) +
                 " params, " +
                 (state.range(3) ? "shared" : "per-mode"));
}
BENCHMARK(BM_LargeFamily)
    ->Args({500, 100, 172, 1, 10})->Args({200, 30, 60, 1, 10})->Args({200, 30, 60, 0, 10})
    ->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
