// Range of each mode coefficient over the parameter box, for morph-target weights in [0,1].
#pragma once
#include "model.h"

// Writes lo[k] < c_k(x0) < hi[k] such that c_k(x) lies in [lo[k], hi[k]] at every sampled x
// of the box (training points, corners when D <= 12, 4096 Halton points) and at x0 (normalised
// point in the box), widened by 5% of the range each side, so both sides of c_k(x0) have a
// width of at least 5% of the range. A sampled bound, not a proof: callers clamp weights into
// [0,1]. `scratch_k` holds K doubles.
void iq_coefficient_range(const iq_model* m, const double* x0, double* lo, double* hi, double* scratch_k);
