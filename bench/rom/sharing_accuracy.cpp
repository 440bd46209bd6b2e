// Accuracy and time of shared vs per-mode kriging hyperparameters (docs/rom.md, "Large
// families"): the sheet family of sheet_family.h at a few sizes; for each, the ROM's
// leave-one-out vertex RMS and its RMS at 200 held-out instances, relative to the bounding-box
// diagonal. Usage: bench_rom_sharing [threads=2]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "rom/rom_build.h"
#include "sheet_family.h"

using namespace isoquad;
using namespace isoquad::rom;

namespace {

struct Case {
  int n, D, g, K;
};

struct Variant {
  const char* name;
  HyperparameterSharing sharing;
  SharedCriterion criterion;
  int fit_modes;
  int refine_modes;
};

}  // namespace

int main(int argc, char** argv) {
  const int threads = argc > 1 ? std::atoi(argv[1]) : 2;
  const Case cases[] = {{65, 6, 40, 15}, {150, 10, 40, 30}, {200, 10, 30, 30}};
  const Variant variants[] = {
      {"per-mode", HyperparameterSharing::PerMode, SharedCriterion::LeaveOneOut, 0, 0},
      {"shared, LOO of all modes, 10 leading refitted (default)", HyperparameterSharing::Shared,
       SharedCriterion::LeaveOneOut, 0, 10},
      {"shared, LOO of all modes, none refitted", HyperparameterSharing::Shared, SharedCriterion::LeaveOneOut, 0, 0},
      {"shared, LOO of the first 3 modes, none refitted", HyperparameterSharing::Shared, SharedCriterion::LeaveOneOut, 3, 0},
      {"shared, joint likelihood, none refitted", HyperparameterSharing::Shared, SharedCriterion::Likelihood, 0, 0}};
  std::printf("| n x vertices, D, K | hyperparameters | seconds | LOO RMS %% diag | held-out RMS %% diag |\n");
  std::printf("|---|---|---|---|---|\n");
  for (const Case& c : cases) {
    const bench::Family train = bench::makeFamily(c.n, c.D, c.g, 7), test = bench::makeFamily(200, c.D, c.g, 99);
    std::vector<std::string> names;
    for (int d = 0; d < c.D; ++d) names.push_back("p" + std::to_string(d));
    for (const Variant& v : variants) {
      RomOptions o;
      o.truncation.modes = c.K;
      o.sharing = v.sharing;
      o.shared_fit_modes = v.fit_modes;
      o.shared_criterion = v.criterion;
      o.shared_refine_modes = v.refine_modes;
      o.threads = threads;
      Progress quiet;
      Snapshots s = train.snapshots;
      const auto t0 = std::chrono::steady_clock::now();
      const Rom rom = buildRom(std::move(s), names, train.params, o, quiet);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      // The test parameters can leave the training box slightly: predictPositions extrapolates.
      double sum2 = 0;
      for (Eigen::Index i = 0; i < test.params.rows(); ++i)
        sum2 += (predictPositions(rom, test.params.row(i).transpose()) - test.snapshots.matrix.col(i)).squaredNorm();
      const double held = std::sqrt(sum2 / double(test.params.rows() * rom.vertexCount()));
      const double diag = rom.errors.bbox_diagonal;
      std::printf("| %d x %zu, %d, %d | %s | %.1f | %.4f | %.4f |\n", c.n, rom.vertexCount(), c.D, rom.modeCount(),
                  v.name, seconds, 100 * rom.errors.loo_rms_length / diag, 100 * held / diag);
      std::fflush(stdout);
    }
  }
  return 0;
}
