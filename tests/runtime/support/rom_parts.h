// Test support: every field of a ROM file as plain vectors, serialised verbatim with the
// generated FlatBuffers builder. Tests corrupt fields here to build hostile files.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "isoquad_rom_generated.h"

namespace isoquad::test {

struct ParamDef {
  std::string name, unit;
  double min = 0, max = 1, default_value = 0, period = 0;
};

struct InterpolantParts {
  fb::KernelKind kernel = fb::KernelKind::SquaredExponential;
  fb::TrendKind trend = fb::TrendKind::Linear;
  std::vector<double> length_scales, beta, alpha;
  double sigma2 = 0, nugget = 0;
  std::vector<double> r_inverse, r_inverse_h, g;
  double loo_rms = 0;
};

struct RomParts {
  uint16_t format_major = 1, format_minor = 0;
  std::vector<ParamDef> params;
  uint32_t vertex_count = 0;
  std::vector<uint32_t> quads, triangles, quad_patch, sharp_edges;
  std::vector<uint8_t> vertex_flags;
  std::vector<float> mean;
  uint32_t mode_count = 0;
  std::vector<float> modes;      // K*3N mode-major
  bool quantize = false;         // write QuantizedModes instead of `modes`
  std::vector<double> singular_values;
  uint32_t snapshot_count = 0;
  fb::InterpolationKind kind = fb::InterpolationKind::Kriging;
  std::vector<double> training_points, training_coefficients;
  std::vector<InterpolantParts> interp;
  double loo_rms_length = 0, loo_max_length = 0, bbox_diagonal = 0, truncation_rms = 0,
         captured_energy = 1;
  std::vector<double> projection_rms;
  std::string family = "test", length_unit = "mm";
};

// Returns the ROM file bytes of `parts` (QuantizedModes computed here when parts.quantize),
// ending with the integrity trailer (iq_make_trailer).
std::vector<uint8_t> serializeRom(const RomParts& parts);

// Writes bytes to path; returns false on failure.
bool writeFile(const std::string& path, const std::vector<uint8_t>& bytes);

}  // namespace isoquad::test
