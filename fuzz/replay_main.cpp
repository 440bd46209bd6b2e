// Runs the fuzz target without libFuzzer (for the regular test suite under ASan/UBSan):
// every file given, plus `mutations` deterministic byte/bit mutations of each.
// Usage: fuzz_replay MUTATIONS FILE...
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <random>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: fuzz_replay MUTATIONS FILE...\n");
    return 2;
  }
  const long mutations = std::strtol(argv[1], nullptr, 10);
  std::mt19937 rng(42);
  size_t runs = 0;
  for (int f = 2; f < argc; ++f) {
    std::ifstream in(argv[f], std::ios::binary);
    std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.empty()) {
      std::fprintf(stderr, "fuzz_replay: cannot read %s\n", argv[f]);
      return 1;
    }
    LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
    ++runs;
    for (long i = 0; i < mutations; ++i) {
      auto b = bytes;
      switch (rng() % 4) {
        case 0: b[rng() % b.size()] ^= uint8_t(1u << (rng() % 8)); break;         // bit flip
        case 1: b[rng() % b.size()] = uint8_t(rng()); break;                       // random byte
        case 2: b.resize(rng() % b.size()); break;                                 // truncation
        case 3: {                                                                   // huge 32-bit value
          size_t at = (rng() % (b.size() / 4)) * 4;
          b[at] = b[at + 1] = b[at + 2] = 0xff;
          b[at + 3] = uint8_t(rng() % 2 ? 0x7f : 0xff);
          break;
        }
      }
      LLVMFuzzerTestOneInput(b.data(), b.size());
      ++runs;
    }
  }
  std::printf("fuzz_replay: %zu inputs, no crash\n", runs);
  return 0;
}
