#pragma once
// The ROM file (FlatBuffers, formats/isoquad_rom.fbs): writing what the builder computed, and
// reading it back (for checks and validation against the in-memory model).
#include <string>

#include "rom/rom.h"

namespace isoquad::rom {

struct RomFileOptions {
  // Store the modes as int16 with one scale per mode (QuantizedModes) instead of float:
  // half the mode bytes; per-coordinate error <= sum_k |c_k| * max|mode_k| / 65534.
  bool quantize_modes = false;
};

// Writes `rom` to `path` (mean and modes as float, or modes quantized; everything else as
// stored in memory) followed by the CRC-32C integrity trailer; throws std::runtime_error when
// the file cannot be written.
void writeRomFile(const Rom& rom, const std::string& path, const RomFileOptions& options = {});

// Returns the ROM stored in `path`; throws std::runtime_error naming the file when it is
// missing, fails its integrity trailer or the FlatBuffers verifier, or is not an isoquad ROM.
Rom readRomFile(const std::string& path);

}  // namespace isoquad::rom
