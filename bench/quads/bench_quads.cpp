// Quad extraction and quality measures on the analytic torus layout (4 patches), from ~1k to
// ~100k quads, and the two-sided distance against a triangulated torus.
#include "analytic_layouts.h"
#include "layout/arc_counts.h"
#include "quads/extract_quads.h"
#include "quads/quad_topology.h"
#include "quads/quality.h"
#include "quads/surface_distance.h"
#include "support/shapes.h"

#include <benchmark/benchmark.h>

namespace isoquad {
namespace {

struct Fixture {
  test::AnalyticLayout a = test::torusLayout();
  std::vector<PatchMap> maps;
  explicit Fixture(size_t quads) {
    setCounts(a.layout, countsForFaceCount(a.layout, quads));
    maps.assign(a.maps.begin(), a.maps.end());
  }
};

void BM_ExtractQuads(benchmark::State& state) {
  Fixture f(static_cast<size_t>(state.range(0)));
  size_t n = 0;
  for (auto _ : state) {
    QuadMesh m = extractQuads(f.a.layout, f.maps);
    n = m.quads.size();
    benchmark::DoNotOptimize(m.positions.data());
  }
  state.counters["quads"] = double(n);
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(n));
}
BENCHMARK(BM_ExtractQuads)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

void BM_ElementQualityAndTopology(benchmark::State& state) {
  Fixture f(static_cast<size_t>(state.range(0)));
  QuadMesh m = extractQuads(f.a.layout, f.maps);
  for (auto _ : state) {
    ElementQuality q = elementQuality(m);
    QuadTopology t = analyzeQuadTopology(m);
    IrregularVertices irr = irregularVertices(m);
    benchmark::DoNotOptimize(q.sj_min + double(t.edges) + double(irr.interior.size()));
  }
  state.counters["quads"] = double(m.quads.size());
}
BENCHMARK(BM_ElementQualityAndTopology)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

void BM_TwoSidedDistance(benchmark::State& state) {
  Fixture f(static_cast<size_t>(state.range(0)));
  QuadMesh m = extractQuads(f.a.layout, f.maps);
  TriMesh torus = test::makeTorus(160, 64);  // 20480 triangles
  SurfaceDistance d;
  for (auto _ : state) {
    d = twoSidedDistance(m, torus);
    benchmark::DoNotOptimize(d);  // the whole struct: "+m,r" on a lone double can clobber it (GCC)
  }
  state.counters["quads"] = double(m.quads.size());
  state.counters["triangles"] = double(torus.n_faces());
  state.counters["max_rel"] = d.max;
  state.counters["mean_rel"] = d.mean;
}
BENCHMARK(BM_TwoSidedDistance)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace isoquad

BENCHMARK_MAIN();
