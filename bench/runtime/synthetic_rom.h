// A synthetic ROM of a given size for benchmarks: a grid of quads, random orthonormal-ish
// modes and a kriging model with random (valid) weights. Timing does not depend on values.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

// Returns the bytes of a ROM with N ~ vertices, K modes, n training points, D parameters.
std::vector<uint8_t> syntheticRom(size_t vertices, size_t K, size_t n, size_t D, bool quantized);
