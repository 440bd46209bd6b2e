// Test support: analytic quad-meshed families with known geometry, and ROMs fitted to them.
#pragma once
#include "rom_fit.h"

namespace isoquad::test {

// An open cylinder side: `around` x `rows` vertices (index row*around + j), closed ring,
// quads counter-clockwise seen from outside.
struct Tube {
  size_t around = 16, rows = 5;
  size_t vertexCount() const { return around * rows; }
  std::vector<uint32_t> quads() const;
};

// Cylinder of radius r and height h (params {radius, height}): positions linear in the
// parameters, so a 2-mode POD + linear trend reproduces it exactly anywhere in the box.
std::vector<double> cylinder(const Tube& t, double radius, double height);
// Cylinder whose rows turn by twist*z/height radians (params {radius, twist}): nonlinear.
std::vector<double> twisted(const Tube& t, double radius, double twist);

// The parameters of the families above.
std::vector<ParamDef> cylinderParams();  // radius [1,2] mm (default 1.5), height [1,3] (2)
std::vector<ParamDef> twistParams();     // radius [1,2], twist [0,1.5] rad (0.5)

// Full grid of `per_dim` values per parameter over the box (user units).
std::vector<std::vector<double>> gridPoints(const std::vector<ParamDef>& params, size_t per_dim);

// ROMs of those families on a grid; fit options as given.
RomParts cylinderRom(const FitOptions& o = {}, const Tube& t = {});
RomParts twistRom(const FitOptions& o = {}, const Tube& t = {}, size_t per_dim = 4);

}  // namespace isoquad::test
