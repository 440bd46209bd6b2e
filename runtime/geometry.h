// Geometry from coefficients: the memory-bound loop of the runtime, and vertex normals.
#pragma once
#include "model.h"

// Writes mean + sum_k c_k mode_k into out (3N floats). Allocates nothing.
void iq_accumulate(const iq_model* m, const double* c, float* out);

// Writes area-weighted unit vertex normals of `pos` into `nrm` (3N floats each).
void iq_normals(const iq_model* m, const float* pos, float* nrm);
