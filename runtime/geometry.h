// Geometry from coefficients: the memory-bound loop of the runtime, and vertex normals.
#pragma once
#include "model.h"

// Writes mean + sum_k c_k mode_k into out (3N floats). Allocates nothing.
void iq_accumulate(const iq_model* m, const double* c, float* out);

// Writes sqrt(sum_k s2[k] |mode_k at vertex i|^2) for each vertex i into out (N floats): the
// standard deviation of a vertex's position when the coefficients have variances s2 and are
// uncorrelated. Allocates nothing.
void iq_vertex_spread(const iq_model* m, const double* s2, float* out);

// Writes area-weighted unit vertex normals of `pos` into `nrm` (3N floats each).
void iq_normals(const iq_model* m, const float* pos, float* nrm);

// Returns IQ_OK when every c_k is finite and mean + sum_k c_k mode_k is sure to be finite in
// float (a bound from the peaks measured at load: O(K), no pass over the geometry), else
// IQ_ERR_NONFINITE. Normals of finite positions are always finite (iq_normals falls back).
iq_status iq_check_coefficients(const iq_model* m, const double* c);
