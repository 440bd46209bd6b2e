// Test support: a small reference ROM fit (POD by the method of snapshots + kriging or RBF
// with FIXED length scales, no hyperparameter search) written independently of the runtime,
// so runtime predictions are checked against a second implementation of the formulas.
#pragma once
#include <functional>

#include "rom_parts.h"

namespace isoquad::test {

struct FitOptions {
  fb::InterpolationKind kind = fb::InterpolationKind::Kriging;
  fb::KernelKind kernel = fb::KernelKind::SquaredExponential;
  fb::TrendKind trend = fb::TrendKind::Linear;
  double length_scale = 0.5;  // every dimension, normalised units
  double nugget = 0;
  size_t modes = 0;           // K; 0 = numerical rank of the centred snapshots
  bool variance = true;       // store r_inverse / r_inverse_h / g
};

// Snapshot positions (3N floats) at user parameter values.
using Shape = std::function<std::vector<double>(const std::vector<double>& params)>;

// Returns the parts of a ROM fitted to shape() at `points` (n points of D user values).
RomParts fitRom(const std::vector<ParamDef>& params, const std::vector<uint32_t>& quads,
                size_t vertex_count, const std::vector<std::vector<double>>& points,
                const Shape& shape, const FitOptions& options);

// Kernel value r(d) / phi(d) for squared scaled distance d2 (the schema's definitions).
double kernelValue(fb::KernelKind kind, double d2);

}  // namespace isoquad::test
