// Range of each mode coefficient over the parameter box, for morph-target weights in [0,1].
#pragma once
#include "model.h"

// Writes lo[k] and width[k] > 0 so that (c_k(x) - lo[k]) / width[k] is in [0,1] at every
// sampled x of the box (training points, corners when D <= 12, 4096 Halton points), with a
// 5% margin each side. A sampled bound, not a proof: callers clamp weights into [0,1].
void iq_coefficient_range(const iq_model* m, double* lo, double* width, double* scratch_k);
