// Seamless parameterization time on ~20k-triangle meshes (builder/param/global): the cut
// through the cones and the constrained solve, each timed apart from the cross field (timed by
// bench_field). A torus (two handle loops, no cone), a box with its 8 corner cones, the box
// with its 12 edges as features and iso-lines. Integer translations from the shapes' known maps.
#include <benchmark/benchmark.h>

#include "field/cross_field.h"
#include "mesh/sharp_features.h"
#include "param/global/chart_translations.h"
#include "param/global/seamless_param.h"
#include "support/reference_charts.h"
#include "support/shapes.h"

namespace {

using namespace isoquad;

struct Case {
  TriMesh mesh;
  CrossField field;
  CutGraph cut;
  SeamlessInput input;
};

Case prepare(TriMesh m, const CrossFieldInput& fin, const std::vector<UV>& charts, double scale, bool iso) {
  Case c;
  c.mesh = std::move(m);
  c.field = computeCrossField(c.mesh, fin).value;
  c.cut = cutThroughCones(c.mesh, c.field).value;
  c.input.scale = scale;
  c.input.translation = integerTranslations(translationsFromCharts(c.mesh, c.cut, charts).value).value;
  if (iso) c.input.iso_edge = fin.feature_edge;
  return c;
}

const Case& torus() {
  static const Case c = [] {
    TriMesh m = test::makeTorus(100, 100);
    return prepare(m, {}, test::torusCharts(m, 40, 14), 40 / (2 * M_PI), false);
  }();
  return c;
}
const Case& boxCones() {
  static const Case c = [] {
    TriMesh m = test::makeCube(41);
    std::vector<PrescribedSingularity> cones;
    for (int v : test::cubeCorners(m)) cones.push_back({v, 1});
    return prepare(m, {{}, cones, {}}, test::boxCharts(m, 20), 20, false);
  }();
  return c;
}
const Case& boxFeatures() {
  static const Case c = [] {
    TriMesh m = test::makeCube(41);
    detectSharpFeatures(m);
    return prepare(m, {sharpFeatureEdges(m), {}, {}}, test::boxCharts(m, 20), 20, true);
  }();
  return c;
}

void cut(benchmark::State& state, const Case& c) {
  for (auto _ : state) {
    auto g = cutThroughCones(c.mesh, c.field);
    if (!g) state.SkipWithError(g.error.c_str());
    benchmark::DoNotOptimize(g.value.wedge_vertex.data());
  }
  state.counters["triangles"] = double(c.mesh.n_faces());
}
void solve(benchmark::State& state, const Case& c) {
  for (auto _ : state) {
    auto p = solveSeamless(c.mesh, c.cut, c.input);
    if (!p) state.SkipWithError(p.error.c_str());
    benchmark::DoNotOptimize(p.value.uv.data());
    state.counters["unknowns"] = double(p.value.report.unknowns);
    state.counters["folds"] = double(p.value.report.folds);
  }
  state.counters["triangles"] = double(c.mesh.n_faces());
}

void BM_CutTorus20k(benchmark::State& s) { cut(s, torus()); }
void BM_SolveTorus20k(benchmark::State& s) { solve(s, torus()); }
void BM_CutBoxCones20k(benchmark::State& s) { cut(s, boxCones()); }
void BM_SolveBoxCones20k(benchmark::State& s) { solve(s, boxCones()); }
void BM_CutBoxFeatures20k(benchmark::State& s) { cut(s, boxFeatures()); }
void BM_SolveBoxFeatures20k(benchmark::State& s) { solve(s, boxFeatures()); }

BENCHMARK(BM_CutTorus20k)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SolveTorus20k)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CutBoxCones20k)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SolveBoxCones20k)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CutBoxFeatures20k)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SolveBoxFeatures20k)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
