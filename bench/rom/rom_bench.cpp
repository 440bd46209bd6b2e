// ROM build time: 65 snapshots x 21,025 vertices with 6 parameters and 15 modes (the paper's
// casting part), 37 snapshots x 9 parameters; POD by the Gram method vs BDCSVD at 3N x 65.
// Snapshots are an analytic smooth family generated in memory (no file I/O in the timing).
#include <cmath>
#include <random>

#include <benchmark/benchmark.h>

#include "rom/pod.h"
#include "rom/rom_build.h"

using namespace isoquad;
using namespace isoquad::rom;

namespace {

// A smooth D-parameter sheet on a (g+1) x (g+1) grid: waves whose phase and frequency the
// parameters move, so each parameter changes the shape non-linearly.
Eigen::VectorXd sheet(const Eigen::VectorXd& p, int g) {
  const Eigen::Index D = p.size();
  Eigen::VectorXd x(3 * (g + 1) * (g + 1));
  Eigen::Index k = 0;
  for (int j = 0; j <= g; ++j)
    for (int i = 0; i <= g; ++i) {
      const double u = double(i) / g, v = double(j) / g;
      double z = 0;
      for (Eigen::Index d = 0; d < D; ++d)
        z += 0.1 / double(d + 1) * std::sin(M_PI * double(d + 1) * u + 2 * p(d)) *
             std::cos(M_PI * v * (1 + p((d + 1) % D)));
      x(k++) = u * (1 + 0.2 * p(0));
      x(k++) = v * (1 + 0.1 * p(1) * p(1));
      x(k++) = z;
    }
  return x;
}

struct Family {
  Eigen::MatrixXd params;
  Snapshots snapshots;
};

Family makeFamily(int n, int D, int g) {
  Family f;
  std::mt19937 rng(7);
  f.params.resize(n, D);
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < D; ++d) f.params(i, d) = double(rng()) / 4294967296.0;
  f.snapshots.matrix.resize(3 * (g + 1) * (g + 1), n);
  for (int i = 0; i < n; ++i) f.snapshots.matrix.col(i) = sheet(f.params.row(i).transpose(), g);
  for (int j = 0; j < g; ++j)
    for (int i = 0; i < g; ++i) {
      auto id = [&](int a, int b) { return uint32_t(b * (g + 1) + a); };
      f.snapshots.topology.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  f.snapshots.topology.positions.resize(size_t((g + 1) * (g + 1)));
  return f;
}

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

}  // namespace

BENCHMARK_MAIN();
