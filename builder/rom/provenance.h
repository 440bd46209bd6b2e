#pragma once
// Provenance of a ROM: who built it, when, from what (sha256 of every input file).
#include <string>
#include <vector>

#include "rom/rom.h"

namespace isoquad::rom {

// Returns the current UTC time in ISO 8601 (2026-12-12T22:41:06Z).
std::string utcNow();

// Returns the provenance record: this builder's version, now, `command_line`, `family`, and
// the sha256 of each file of `inputs` (throws std::runtime_error if one is unreadable).
Provenance makeProvenance(const std::string& command_line, const std::string& family,
                          const std::vector<std::string>& inputs);

}  // namespace isoquad::rom
