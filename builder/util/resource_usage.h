#pragma once
// What this process has used so far, for the timings and memory a build reports.
#include <cstddef>

namespace isoquad {

// The process's peak resident set size in bytes (getrusage ru_maxrss); 0 when unavailable.
size_t peakResidentBytes();

}  // namespace isoquad
