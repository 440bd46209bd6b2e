// Time to mesh one instance with a family layout (replay: decompose, cut, maps, extraction),
// without file reading and without the quality report's distance. On a generated smooth
// pant always; on a real instance when ISOQUAD_BENCH_MESH and ISOQUAD_BENCH_LAYOUT are set
// (e.g. a T-shape STL and the layout.json 'isoquad build' wrote).
#include <cstdlib>

#include <benchmark/benchmark.h>

#include "family/build_instance.h"
#ifdef ISOQUAD_HAVE_TEST_SHAPES
#include "support/shapes.h"
#endif

namespace isoquad {
namespace {

void run(benchmark::State& state, TriMesh mesh, const FamilyLayout& f) {
  size_t quads = 0;
  for (auto _ : state) {
    TriMesh m = mesh;
    InstanceQuads q = meshInstance(m, f, "bench", false);
    quads = q.quads.quads.size();
    benchmark::DoNotOptimize(q.quads.positions.data());
  }
  state.counters["triangles"] = double(mesh.n_faces());
  state.counters["quads"] = double(quads);
}

#ifdef ISOQUAD_HAVE_TEST_SHAPES
void BM_MeshSmoothPant(benchmark::State& state) {
  TriMesh ref = test::makePants(int(state.range(0)));
  FamilyLayout f = layoutReference(ref, LayoutRequest{}, "pants");
  run(state, test::makePants(int(state.range(0))), f);
}
BENCHMARK(BM_MeshSmoothPant)->Arg(8)->Arg(16)->Unit(benchmark::kMillisecond);
#endif

void BM_MeshFile(benchmark::State& state) {
  const char* mesh = std::getenv("ISOQUAD_BENCH_MESH");
  const char* layout = std::getenv("ISOQUAD_BENCH_LAYOUT");
  if (!mesh || !layout) {
    state.SkipWithError("set ISOQUAD_BENCH_MESH and ISOQUAD_BENCH_LAYOUT");
    return;
  }
  run(state, readInstanceMesh(mesh), loadFamilyLayout(layout));
}
BENCHMARK(BM_MeshFile)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace isoquad

BENCHMARK_MAIN();
