// Size and accuracy cost of 16-bit quantized modes, measured on a realistic family (the
// twisted cylinder at 30,000 vertices): reported as benchmark counters, not timings.
#include <benchmark/benchmark.h>

#include <cmath>

#include "isoquad.h"
#include "support/families.h"
#include "support/open_rom.h"

using namespace isoquad::test;

namespace {

void BM_QuantizationCost(benchmark::State& state) {
  Tube t;
  t.around = 200;
  t.rows = 150;
  RomParts parts = twistRom({}, t, 5);
  auto bytes_f = serializeRom(parts);
  parts.quantize = true;
  auto bytes_q = serializeRom(parts);
  auto f = openBytes(bytes_f), q = openBytes(bytes_q);
  double max_q = 0, sum_q = 0, max_f = 0, sum_f = 0;
  size_t count = 0;
  for (auto _ : state) {
    max_q = sum_q = max_f = sum_f = 0;
    count = 0;
    for (double r : {1.1, 1.45, 1.9})
      for (double tw : {0.1, 0.65, 1.4}) {
        auto a = evalAt(f.get(), {r, tw}), b = evalAt(q.get(), {r, tw});
        auto exact = twisted(t, r, tw);
        for (size_t v = 0; v < a.size(); v += 3) {
          double dq = 0, df = 0;
          for (int c = 0; c < 3; ++c) {
            dq += std::pow((double)a[v + c] - b[v + c], 2);
            df += std::pow((double)a[v + c] - exact[v + c], 2);
          }
          max_q = std::max(max_q, std::sqrt(dq));
          max_f = std::max(max_f, std::sqrt(df));
          sum_q += dq;
          sum_f += df;
          ++count;
        }
      }
  }
  state.counters["vertices"] = (double)iq_vertex_count(f.get());
  state.counters["modes"] = (double)iq_mode_count(f.get());
  state.counters["bytes_float32"] = (double)bytes_f.size();
  state.counters["bytes_q16"] = (double)bytes_q.size();
  state.counters["bbox_diag"] = parts.bbox_diagonal;
  state.counters["q16_vs_f32_max"] = max_q;
  state.counters["q16_vs_f32_rms"] = std::sqrt(sum_q / (double)count);
  state.counters["f32_vs_exact_rms"] = std::sqrt(sum_f / (double)count);
  state.counters["f32_vs_exact_max"] = max_f;
}

}  // namespace

BENCHMARK(BM_QuantizationCost)->Iterations(1)->Unit(benchmark::kMillisecond);
