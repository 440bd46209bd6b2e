// Timings of the surface machinery on ~5k-triangle meshes (bench/surface): run `bench_surface` by hand.
#include <benchmark/benchmark.h>

#include "fixtures.h"
#include "support/shapes.h"
#include "surface/cut.h"
#include "surface/harmonic.h"
#include "surface/iso_curves.h"
#include "surface/point_location.h"
#include "surface/square_map.h"
#include "surface/trace.h"

using namespace isoquad;

namespace {
// 64k x 40k quads split in two: 5120 k^2 triangles (k = 1: ~5k, k = 2: ~20k).
const TriMesh& cylinder(int k = 1) {
  static TriMesh m1 = test::makeCylinder(64, 40), m2 = test::makeCylinder(128, 80);
  return k == 1 ? m1 : m2;
}
}  // namespace

static void BM_HarmonicFunction(benchmark::State& st) {
  const TriMesh& m = cylinder(int(st.range(0)));
  auto z0 = test::vertices_at_height(m, 0.0), z1 = test::vertices_at_height(m, 2.0);
  for (auto _ : st) benchmark::DoNotOptimize(harmonic_function(m, z0, z1));
  st.counters["faces"] = double(m.n_faces());
}
BENCHMARK(BM_HarmonicFunction)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

static void BM_IsoCurve(benchmark::State& st) {
  const TriMesh& m = cylinder();
  auto f = test::cylinder_height_function(m);
  for (auto _ : st) benchmark::DoNotOptimize(iso_curves(m, f, 0.37));
}
BENCHMARK(BM_IsoCurve)->Unit(benchmark::kMillisecond);

static void BM_TraceGradient(benchmark::State& st) {
  const TriMesh& m = cylinder();
  auto f = test::cylinder_height_function(m);
  int seed = test::vertices_at_height(m, 0.0).front();
  for (auto _ : st) benchmark::DoNotOptimize(trace_gradient(m, f, SurfacePoint::at_vertex(OpenMesh::VertexHandle(seed))));
}
BENCHMARK(BM_TraceGradient)->Unit(benchmark::kMillisecond);

static void BM_CutAlongIsoLoop(benchmark::State& st) {
  const TriMesh& m = cylinder(int(st.range(0)));
  auto loop = iso_curves(m, test::cylinder_height_function(m), 0.37).value;
  for (auto _ : st) benchmark::DoNotOptimize(cut_along(m, loop));
}
BENCHMARK(BM_CutAlongIsoLoop)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

static void BM_AnnulusMap(benchmark::State& st) {
  const TriMesh& m = cylinder(int(st.range(0)));
  int seed = test::vertices_at_height(m, 0.0).front();
  for (auto _ : st) benchmark::DoNotOptimize(map_annulus(m, seed));
}
BENCHMARK(BM_AnnulusMap)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

static void BM_SquareMapAndInverseSegment(benchmark::State& st) {
  TriMesh disk = test::makeDisk(64, 40);  // 64 * (2 * 39 + 1) = 5056 triangles
  auto loop = boundary_loops(disk).at(0);
  std::reverse(loop.begin(), loop.end());
  size_t n = loop.size();
  std::array<int, 4> corners{loop[0], loop[n / 4], loop[n / 2], loop[3 * n / 4]};
  for (auto _ : st) {
    auto map = map_to_square(disk, corners);
    UvLocator loc(disk, map.value.uv);
    benchmark::DoNotOptimize(loc.inverse_segment(Eigen::Vector2d(0.05, 0.1), Eigen::Vector2d(0.95, 0.8)));
  }
  st.counters["faces"] = double(disk.n_faces());
}
BENCHMARK(BM_SquareMapAndInverseSegment)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
