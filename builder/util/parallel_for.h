#pragma once
// Independent jobs 0..count-1 on a few threads, for the builder's embarrassingly parallel
// loops (mode fits, multi-starts, leave-one-out rebuilds).
#include <functional>

namespace isoquad {

// Runs job(i) for i in [0, count) on min(threads, count) threads (the caller's among them),
// each taking the next index; returns when all are done and rethrows the first exception a
// job threw (the other jobs still run). `threads` <= 0 means the hardware threads.
void parallelFor(int count, int threads, const std::function<void(int)>& job);

}  // namespace isoquad
