// What verifying a ROM costs on open: a large model (150,000 vertices, 100 float32 modes, 120
// training points, ~192 MB) opened in place (borrowed memory, so no copy is timed) with the CRC-32C of the whole
// file, with skip_checksum, and from a file (mmap, page cache warm); and the CRC alone, whose
// bytes/s is the check's speed. Results: formats/README.md, "Integrity check: measured cost".
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "isoquad.h"
#include "synthetic_rom.h"

namespace {

struct BigRom {
  std::vector<uint8_t> bytes = syntheticRom(150000, 100, 120, 6, false);
  // 16-byte aligned copy for borrow_memory (vector storage is only 8/16-aligned by chance).
  std::vector<uint8_t> storage = std::vector<uint8_t>(bytes.size() + 16);
  uint8_t* aligned = storage.data() + (16 - (uintptr_t)storage.data() % 16) % 16;
  std::string path = "/tmp/isoquad_open_cost.iqrom";
  BigRom() {
    std::copy(bytes.begin(), bytes.end(), aligned);
    if (FILE* f = std::fopen(path.c_str(), "wb")) {
      std::fwrite(bytes.data(), 1, bytes.size(), f);
      std::fclose(f);
    }
  }
  ~BigRom() { std::remove(path.c_str()); }
};

BigRom& big() {
  static BigRom r;
  return r;
}

void openMemory(benchmark::State& state, int skip) {
  BigRom& r = big();
  iq_open_options o = {};
  o.borrow_memory = 1;
  o.skip_checksum = skip;
  for (auto _ : state) {
    iq_model* m = nullptr;
    if (iq_open_memory(r.aligned, r.bytes.size(), &o, &m, nullptr) != IQ_OK) {
      state.SkipWithError("model did not open");
      return;
    }
    iq_close(m);
  }
  state.SetBytesProcessed((int64_t)(state.iterations() * r.bytes.size()));
  state.counters["file_MB"] = (double)r.bytes.size() / 1e6;
}

void openFile(benchmark::State& state, int skip) {
  BigRom& r = big();
  iq_open_options o = {};
  o.skip_checksum = skip;
  for (auto _ : state) {
    iq_model* m = nullptr;
    if (iq_open_file(r.path.c_str(), &o, &m, nullptr) != IQ_OK) {
      state.SkipWithError("model did not open");
      return;
    }
    iq_close(m);
  }
  state.SetBytesProcessed((int64_t)(state.iterations() * r.bytes.size()));
}

void BM_OpenMemoryVerified(benchmark::State& s) { openMemory(s, 0); }
void BM_OpenMemorySkipChecksum(benchmark::State& s) { openMemory(s, 1); }
void BM_OpenFileVerified(benchmark::State& s) { openFile(s, 0); }
void BM_OpenFileSkipChecksum(benchmark::State& s) { openFile(s, 1); }

void BM_Crc32cAlone(benchmark::State& state) {
  BigRom& r = big();
  for (auto _ : state) benchmark::DoNotOptimize(iq_crc32c(0, r.aligned, r.bytes.size()));
  state.SetBytesProcessed((int64_t)(state.iterations() * r.bytes.size()));
}

}  // namespace

BENCHMARK(BM_OpenMemoryVerified)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OpenMemorySkipChecksum)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OpenFileVerified)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OpenFileSkipChecksum)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Crc32cAlone)->Unit(benchmark::kMillisecond);
