#include "synthetic_rom.h"

#include <cmath>
#include <random>

#include "support/rom_parts.h"

using namespace isoquad::test;

std::vector<uint8_t> syntheticRom(size_t vertices, size_t K, size_t n, size_t D, bool quantized) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  const size_t cols = 150, rows = vertices / cols, N = cols * rows, n3 = 3 * N;
  RomParts p;
  for (size_t d = 0; d < D; ++d) p.params.push_back({"p" + std::to_string(d), "mm", 0, 10, 5, 0});
  p.vertex_count = (uint32_t)N;
  for (size_t r = 0; r + 1 < rows; ++r)
    for (size_t c = 0; c + 1 < cols; ++c) {
      uint32_t a = (uint32_t)(r * cols + c);
      p.quads.insert(p.quads.end(), {a, a + 1, a + 1 + (uint32_t)cols, a + (uint32_t)cols});
    }
  for (size_t r = 0; r < rows; ++r)
    for (size_t c = 0; c < cols; ++c) p.mean.insert(p.mean.end(), {(float)c, (float)r, 0.0f});
  p.mode_count = (uint32_t)K;
  p.modes.resize(K * n3);
  for (size_t k = 0; k < K; ++k) {
    double s = 0;
    for (size_t i = 0; i < n3; ++i) s += std::pow(p.modes[k * n3 + i] = (float)(u(rng) - 0.5), 2);
    for (size_t i = 0; i < n3; ++i) p.modes[k * n3 + i] /= (float)std::sqrt(s);
  }
  p.quantize = quantized;
  for (size_t i = 0; i < n; ++i) p.singular_values.push_back((double)(n - i));
  p.snapshot_count = (uint32_t)n;
  for (size_t i = 0; i < n * D; ++i) p.training_points.push_back(u(rng));
  const size_t P = 1 + D;
  for (size_t k = 0; k < K; ++k) {
    InterpolantParts in;
    in.kernel = isoquad::fb::KernelKind::Matern52;
    in.trend = isoquad::fb::TrendKind::Linear;
    for (size_t d = 0; d < D; ++d) in.length_scales.push_back(0.3 + 0.1 * (double)d + 0.01 * (double)k);
    for (size_t j = 0; j < P; ++j) in.beta.push_back(u(rng));
    for (size_t i = 0; i < n; ++i) in.alpha.push_back(u(rng) - 0.5);
    in.sigma2 = 1;
    in.r_inverse.resize(n * n);
    for (size_t i = 0; i < n; ++i) in.r_inverse[i * n + i] = 1;
    for (size_t i = 0; i < n * P; ++i) in.r_inverse_h.push_back(0.01 * u(rng));
    for (size_t a = 0; a < P; ++a)
      for (size_t b = 0; b < P; ++b) in.g.push_back(a == b ? 1.0 : 0.0);
    p.interp.push_back(in);
  }
  p.projection_rms.assign(K + 1, 0.0);
  return serializeRom(p);
}
