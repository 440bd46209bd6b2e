// Runtime evaluation speed against the memory-bandwidth floor (the time to stream the bytes
// eval must read and write). "Hot": the model stays in cache between iterations (a game
// evaluating every frame); "Cold": a 256 MiB buffer is streamed between iterations to evict it.
#include <benchmark/benchmark.h>

#include <cstring>
#include <vector>

#include "isoquad.h"
#include "synthetic_rom.h"

namespace {

const size_t kVertices = 30000, kModes = 15, kPoints = 65, kParams = 6;

struct Fixture {
  std::vector<uint8_t> bytes;
  iq_model* model = nullptr;
  explicit Fixture(bool quantized) : bytes(syntheticRom(kVertices, kModes, kPoints, kParams, quantized)) {
    iq_open_memory(bytes.data(), bytes.size(), nullptr, &model, nullptr);
  }
  ~Fixture() { iq_close(model); }
};

Fixture& model(bool quantized) {
  static Fixture f(false), q(true);
  return quantized ? q : f;
}

// Bytes eval touches: mean + K modes read, 3N positions written.
size_t evalBytes(bool quantized) {
  const size_t n3 = 3 * kVertices;
  return n3 * 4 + kModes * n3 * (quantized ? 2 : 4) + n3 * 4;
}

void evictCaches() {
  static std::vector<char> big(256u << 20, 1);
  long s = 0;
  for (size_t i = 0; i < big.size(); i += 64) s += big[i]++;
  benchmark::DoNotOptimize(s);
}

double paramsAt(size_t i, size_t d) { return 10.0 * (double)((i * 7 + d * 3) % 11) / 10.0; }

void runEval(benchmark::State& state, bool quantized, bool normals, bool cold) {
  Fixture& f = model(quantized);
  if (!f.model) {
    state.SkipWithError("model did not open");
    return;
  }
  std::vector<float> pos(3 * kVertices), nrm(3 * kVertices);
  double p[kParams];
  size_t i = 0;
  for (auto _ : state) {
    if (cold) {
      state.PauseTiming();
      evictCaches();
      state.ResumeTiming();
    }
    for (size_t d = 0; d < kParams; ++d) p[d] = paramsAt(i, d);
    ++i;
    iq_eval(f.model, p, kParams, nullptr, pos.data(), pos.size(), normals ? nrm.data() : nullptr,
            normals ? nrm.size() : 0, nullptr);
    benchmark::DoNotOptimize(pos.data());
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed((int64_t)(state.iterations() * evalBytes(quantized)));
  state.counters["bytes_per_eval"] = (double)evalBytes(quantized);
}

// The floor: read the same number of bytes (mean + modes) and write 3N floats.
void runStream(benchmark::State& state, bool quantized, bool cold) {
  const size_t n3 = 3 * kVertices;
  const size_t read_floats = (n3 * 4 + kModes * n3 * (quantized ? 2 : 4)) / 4;
  static std::vector<float> src;
  src.assign(read_floats, 1.0f);
  std::vector<float> out(n3);
  for (auto _ : state) {
    if (cold) {
      state.PauseTiming();
      evictCaches();
      state.ResumeTiming();
    }
    float acc[16] = {0};
    const float* s = src.data();
    for (size_t j = 0; j + 16 <= read_floats; j += 16)
      for (int l = 0; l < 16; ++l) acc[l] += s[j + (size_t)l];
    float total = 0;
    for (float a : acc) total += a;
    std::fill(out.begin(), out.end(), total);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed((int64_t)(state.iterations() * evalBytes(quantized)));
}

void BM_EvalHot(benchmark::State& s) { runEval(s, false, false, false); }
void BM_StreamFloorHot(benchmark::State& s) { runStream(s, false, false); }
void BM_EvalCold(benchmark::State& s) { runEval(s, false, false, true); }
void BM_StreamFloorCold(benchmark::State& s) { runStream(s, false, true); }
void BM_EvalWithNormalsHot(benchmark::State& s) { runEval(s, false, true, false); }
void BM_EvalQuantizedHot(benchmark::State& s) { runEval(s, true, false, false); }
void BM_StreamFloorQuantizedHot(benchmark::State& s) { runStream(s, true, false); }
void BM_EvalQuantizedCold(benchmark::State& s) { runEval(s, true, false, true); }

void BM_Coefficients(benchmark::State& state) {
  Fixture& f = model(false);
  double p[kParams], c[kModes];
  size_t i = 0;
  for (auto _ : state) {
    for (size_t d = 0; d < kParams; ++d) p[d] = paramsAt(i, d);
    ++i;
    iq_eval_coefficients(f.model, p, kParams, nullptr, c, kModes, nullptr);
    benchmark::DoNotOptimize(c);
  }
}

void BM_Uncertainty(benchmark::State& state) {
  Fixture& f = model(false);
  double p[kParams];
  iq_uncertainty u;
  size_t i = 0;
  for (auto _ : state) {
    for (size_t d = 0; d < kParams; ++d) p[d] = paramsAt(i, d);
    ++i;
    iq_eval_uncertainty(f.model, p, kParams, nullptr, &u, nullptr);
    benchmark::DoNotOptimize(u);
  }
}

// Batch throughput: 256 parameter points per iteration, each thread its own output buffer.
void BM_EvalBatch256(benchmark::State& state) {
  Fixture& f = model(false);
  std::vector<float> pos(3 * kVertices);
  double p[kParams];
  for (auto _ : state) {
    for (size_t i = 0; i < 256; ++i) {
      for (size_t d = 0; d < kParams; ++d) p[d] = paramsAt(i, d);
      iq_eval(f.model, p, kParams, nullptr, pos.data(), pos.size(), nullptr, 0, nullptr);
      benchmark::DoNotOptimize(pos.data());
    }
  }
  state.SetItemsProcessed((int64_t)state.iterations() * 256);
}

}  // namespace

BENCHMARK(BM_EvalHot)->Repetitions(10)->ReportAggregatesOnly(true);
BENCHMARK(BM_StreamFloorHot)->Repetitions(10)->ReportAggregatesOnly(true);
BENCHMARK(BM_EvalCold)->Repetitions(5)->ReportAggregatesOnly(true)->Iterations(50);
BENCHMARK(BM_StreamFloorCold)->Repetitions(5)->ReportAggregatesOnly(true)->Iterations(50);
BENCHMARK(BM_EvalWithNormalsHot)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_EvalQuantizedHot)->Repetitions(10)->ReportAggregatesOnly(true);
BENCHMARK(BM_StreamFloorQuantizedHot)->Repetitions(10)->ReportAggregatesOnly(true);
BENCHMARK(BM_EvalQuantizedCold)->Repetitions(5)->ReportAggregatesOnly(true)->Iterations(50);
BENCHMARK(BM_Coefficients)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_Uncertainty)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_EvalBatch256)->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK_MAIN();
