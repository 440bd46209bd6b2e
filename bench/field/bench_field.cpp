// Cross-field time on ~20k-triangle meshes (builder/field/README.md): a torus (no feature, two
// generator holonomies, curvature alignment), a box with its 12 edges as features (6 regions),
// the box without features and 8 prescribed corner cones, a torus with 2 +-1/4 cones.
#include <benchmark/benchmark.h>

#include "field/cross_field.h"
#include "mesh/sharp_features.h"
#include "support/shapes.h"

namespace {

using namespace isoquad;

void run(benchmark::State& state, const TriMesh& mesh, const CrossFieldInput& in) {
  for (auto _ : state) {
    auto f = computeCrossField(mesh, in);
    if (!f) state.SkipWithError(f.error.c_str());
    benchmark::DoNotOptimize(f.value.direction.data());
  }
  state.counters["triangles"] = double(mesh.n_faces());
}

void BM_Torus20k(benchmark::State& state) {
  static const TriMesh m = test::makeTorus(100, 100);
  run(state, m, {});
}
void BM_Torus20kTwoCones(benchmark::State& state) {
  static const TriMesh m = test::makeTorus(100, 100);
  run(state, m, {{}, {{0, 1}, {5050, -1}}, {}});
}
void BM_BoxFeatures20k(benchmark::State& state) {
  static TriMesh m = [] {
    TriMesh c = test::makeCube(41);
    detectSharpFeatures(c);
    return c;
  }();
  run(state, m, {sharpFeatureEdges(m), {}, {}});
}
void BM_BoxCones20k(benchmark::State& state) {
  static const TriMesh m = test::makeCube(41);
  std::vector<PrescribedSingularity> corners;
  for (int v : test::cubeCorners(m)) corners.push_back({v, 1});
  run(state, m, {{}, corners, {}});
}

BENCHMARK(BM_Torus20k)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Torus20kTwoCones)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BoxFeatures20k)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BoxCones20k)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
