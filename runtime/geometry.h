// Geometry from coefficients: the memory-bound loop of the runtime, and vertex normals.
#pragma once
#include "model.h"

// Writes mean + sum_k c_k mode_k into out (3N floats). Allocates nothing.
void iq_accumulate(const iq_model* m, const double* c, float* out);

// Writes area-weighted unit vertex normals of `pos` into `nrm` (3N floats each).
void iq_normals(const iq_model* m, const float* pos, float* nrm);

// Returns IQ_OK when every c_k is finite and mean + sum_k c_k mode_k is sure to be finite in
// float (a bound from the peaks measured at load: O(K), no pass over the geometry), else
// IQ_ERR_NONFINITE. Normals of finite positions are always finite (iq_normals falls back).
iq_status iq_check_coefficients(const iq_model* m, const double* c);
