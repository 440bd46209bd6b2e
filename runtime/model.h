// The loaded model: raw pointers into the verified FlatBuffer, checked once at load so
// evaluation reads plain arrays without re-validating. Immutable after iq_open_*.
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "isoquad.h"

struct iq_interpolant {
  int kernel;                  // isoquad::fb::KernelKind value
  int trend;                   // isoquad::fb::TrendKind value
  size_t p;                    // trend terms
  const double* inv_length;    // D values: 1 / length_scales, precomputed at load
  const double* beta;          // p
  const double* alpha;         // n
  double sigma2, nugget;
  const double* r_inverse;     // n*n or NULL
  const double* r_inverse_h;   // n*p or NULL
  const double* g;             // p*p or NULL
  double loo_rms;
};

struct iq_model {
  iq_allocator allocator;
  // Storage: either an mmap'd file, an owned copy, or borrowed caller memory.
  const uint8_t* bytes;
  size_t size;
  void* owned;                 // allocator memory to free (copy), or NULL
  void* mapped;                // mmap base, or NULL
  size_t mapped_size;

  size_t D, N, K, n;
  const char* names[IQ_MAX_PARAMETERS];
  const char* units[IQ_MAX_PARAMETERS];
  double pmin[IQ_MAX_PARAMETERS], pmax[IQ_MAX_PARAMETERS], pdefault[IQ_MAX_PARAMETERS];
  double period[IQ_MAX_PARAMETERS];      // user units, 0 = not cyclic
  double period_norm[IQ_MAX_PARAMETERS]; // normalised units, 0 = not cyclic

  const uint32_t* quads; size_t quad_count;
  const uint32_t* triangles; size_t triangle_count;
  const float* mean;           // 3N
  const float* modes;          // K*3N or NULL when quantized
  const int16_t* qvalues;      // K*3N or NULL
  const float* qscale;         // K or NULL
  // Bounds measured at load for the cheap output check (iq_check_coefficients):
  // |positions[i]| <= mean_peak + mode_peak * sum_k |c_k|.
  double mean_peak;            // max_i |mean[i]|
  double mode_peak;            // max over k, i of |mode_k[i]| (quantized: 32768 * max scale)

  int kriging;                 // 1 kriging, 0 RBF
  int has_variance;
  const double* training;      // n*D
  iq_interpolant* interp;      // K entries (allocator memory, with inv_length storage)
  double truncation_rms;
  const char* length_unit;
};

// Allocator helpers (malloc/free when the model has no custom allocator).
void* iq_alloc(const iq_allocator* a, size_t size);
void iq_free(const iq_allocator* a, void* p);
void iq_allocator_init(iq_allocator* dst, const iq_allocator* src);
