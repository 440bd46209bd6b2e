// The C API's accessors and evaluation entry points: argument checks, then the loops in
// interpolate.cpp / geometry.cpp. Nothing here allocates except the uncertainty functions for n > 512.
#include <math.h>
#include <string.h>

#include "geometry.h"
#include "gltf_frame.h"
#include "interpolate.h"
#include "model.h"

namespace {
enum { kMaxModesOnStack = IQ_MAX_MODES, kScratchOnStack = 512 };

// The n doubles of scratch a variance evaluation needs: `stack` (kScratchOnStack values) when
// they fit, else from the model's allocator (NULL when it fails).
double* variance_scratch(const iq_model* m, double* stack) {
  return m->n > kScratchOnStack ? (double*)iq_alloc(&m->allocator, m->n * sizeof(double)) : stack;
}
}  // namespace

extern "C" {

IQ_API size_t iq_parameter_count(const iq_model* m) { return m ? m->D : 0; }
IQ_API size_t iq_vertex_count(const iq_model* m) { return m ? m->N : 0; }
IQ_API size_t iq_quad_count(const iq_model* m) { return m ? m->quad_count : 0; }
IQ_API size_t iq_triangle_count(const iq_model* m) { return m ? m->triangle_count : 0; }
IQ_API size_t iq_mode_count(const iq_model* m) { return m ? m->K : 0; }
IQ_API size_t iq_snapshot_count(const iq_model* m) { return m ? m->n : 0; }
IQ_API int iq_has_variance(const iq_model* m) { return m ? m->has_variance : 0; }
IQ_API int iq_is_quantized(const iq_model* m) { return m && m->qvalues ? 1 : 0; }
IQ_API const char* iq_length_unit(const iq_model* m) { return m ? m->length_unit : ""; }
IQ_API double iq_metres_per_length_unit(const iq_model* m) { return m ? iq_metres_per_unit(m->length_unit) : 0; }

IQ_API const void* iq_model_bytes(const iq_model* m, size_t* size) {
  if (size) *size = m ? m->size : 0;
  return m ? m->bytes : nullptr;
}

IQ_API iq_status iq_get_parameter(const iq_model* m, size_t index, iq_parameter_info* info) {
  if (!m || !info) return IQ_ERR_NULL;
  if (index >= m->D) return IQ_ERR_ARGUMENT;
  info->name = m->names[index];
  info->unit = m->units[index];
  info->min = m->pmin[index];
  info->max = m->pmax[index];
  info->default_value = m->pdefault[index];
  info->period = m->period[index];
  return IQ_OK;
}

IQ_API long iq_find_parameter(const iq_model* m, const char* name) {
  if (!m || !name) return -1;
  for (size_t d = 0; d < m->D; ++d)
    if (!strcmp(m->names[d], name)) return (long)d;
  return -1;
}

IQ_API iq_status iq_default_parameters(const iq_model* m, double* params, size_t count) {
  if (!m || !params) return IQ_ERR_NULL;
  if (count < m->D) return IQ_ERR_SIZE;
  memcpy(params, m->pdefault, m->D * sizeof(double));
  return IQ_OK;
}

IQ_API iq_status iq_get_quads(const iq_model* m, uint32_t* indices, size_t count) {
  if (!m || !indices) return IQ_ERR_NULL;
  if (count < 4 * m->quad_count) return IQ_ERR_SIZE;
  if (m->quad_count) memcpy(indices, m->quads, 4 * m->quad_count * sizeof(uint32_t));
  return IQ_OK;
}

IQ_API iq_status iq_get_triangles(const iq_model* m, uint32_t* indices, size_t count) {
  if (!m || !indices) return IQ_ERR_NULL;
  if (count < 3 * m->triangle_count) return IQ_ERR_SIZE;
  if (m->triangle_count) memcpy(indices, m->triangles, 3 * m->triangle_count * sizeof(uint32_t));
  return IQ_OK;
}

IQ_API iq_status iq_eval_coefficients(const iq_model* m, const double* params, size_t param_count,
                                      const iq_eval_options* options, double* coefficients,
                                      size_t coefficient_count, unsigned* flags) {
  if (flags) *flags = 0;
  if (!m || !params || !coefficients) return IQ_ERR_NULL;
  if (coefficient_count < m->K) return IQ_ERR_SIZE;
  double x[IQ_MAX_PARAMETERS];
  iq_status s = iq_normalise(m, params, param_count, iq_policy(options ? &options->range_policy : nullptr), x, flags);
  if (s != IQ_OK) return s;
  iq_predict(m, x, coefficients);
  return iq_check_coefficients(m, coefficients);
}

IQ_API iq_status iq_eval_from_coefficients(const iq_model* m, const double* coefficients,
                                           size_t coefficient_count, float* positions,
                                           size_t position_count, float* normals,
                                           size_t normal_count) {
  if (!m || !coefficients || !positions) return IQ_ERR_NULL;
  if (coefficient_count != m->K || position_count < 3 * m->N) return IQ_ERR_SIZE;
  if (normals && normal_count < 3 * m->N) return IQ_ERR_SIZE;
  for (size_t k = 0; k < m->K; ++k)
    if (!isfinite(coefficients[k])) return IQ_ERR_PARAM_NAN;
  if (iq_check_coefficients(m, coefficients) != IQ_OK) return IQ_ERR_NONFINITE;
  iq_accumulate(m, coefficients, positions);
  if (normals) iq_normals(m, positions, normals);
  return IQ_OK;
}

IQ_API iq_status iq_eval(const iq_model* m, const double* params, size_t param_count,
                         const iq_eval_options* options, float* positions, size_t position_count,
                         float* normals, size_t normal_count, unsigned* flags) {
  if (flags) *flags = 0;
  if (!m || !params || !positions) return IQ_ERR_NULL;
  if (position_count < 3 * m->N || (normals && normal_count < 3 * m->N)) return IQ_ERR_SIZE;
  double c[kMaxModesOnStack];
  double x[IQ_MAX_PARAMETERS];
  iq_status s = iq_normalise(m, params, param_count, iq_policy(options ? &options->range_policy : nullptr), x, flags);
  if (s != IQ_OK) return s;
  iq_predict(m, x, c);
  if ((s = iq_check_coefficients(m, c)) != IQ_OK) return s;
  iq_accumulate(m, c, positions);
  if (normals) iq_normals(m, positions, normals);
  return IQ_OK;
}

IQ_API iq_status iq_compute_normals(const iq_model* m, const float* positions,
                                    size_t position_count, float* normals, size_t normal_count) {
  if (!m || !positions || !normals) return IQ_ERR_NULL;
  if (position_count < 3 * m->N || normal_count < 3 * m->N) return IQ_ERR_SIZE;
  iq_normals(m, positions, normals);
  return IQ_OK;
}

IQ_API iq_status iq_eval_uncertainty(const iq_model* m, const double* params, size_t param_count,
                                     const iq_eval_options* options, iq_uncertainty* out,
                                     unsigned* flags) {
  if (flags) *flags = 0;
  if (!m || !params || !out) return IQ_ERR_NULL;
  double x[IQ_MAX_PARAMETERS];
  iq_status s = iq_normalise(m, params, param_count, iq_policy(options ? &options->range_policy : nullptr), x, flags);
  if (s != IQ_OK) return s;
  if (!m->has_variance) return IQ_ERR_NO_VARIANCE;
  double stack[kScratchOnStack];
  double* r = variance_scratch(m, stack);
  if (!r) return IQ_ERR_NO_MEMORY;
  double sum = iq_variance_sum(m, x, r);
  if (r != stack) iq_free(&m->allocator, r);
  if (!isfinite(sum)) return IQ_ERR_NONFINITE;
  out->kriging_rms = sqrt(sum / (double)m->N);
  out->truncation_rms = m->truncation_rms;
  out->total_rms = sqrt(out->kriging_rms * out->kriging_rms + m->truncation_rms * m->truncation_rms);
  return IQ_OK;
}

IQ_API iq_status iq_eval_vertex_uncertainty(const iq_model* m, const double* params, size_t param_count,
                                            const iq_eval_options* options, float* stddev, size_t count,
                                            unsigned* flags) {
  if (flags) *flags = 0;
  if (!m || !params || !stddev) return IQ_ERR_NULL;
  if (count < m->N) return IQ_ERR_SIZE;
  double x[IQ_MAX_PARAMETERS];
  iq_status s = iq_normalise(m, params, param_count, iq_policy(options ? &options->range_policy : nullptr), x, flags);
  if (s != IQ_OK) return s;
  if (!m->has_variance) return IQ_ERR_NO_VARIANCE;
  double stack[kScratchOnStack], s2[kMaxModesOnStack];
  double* r = variance_scratch(m, stack);
  if (!r) return IQ_ERR_NO_MEMORY;
  iq_mode_variances(m, x, r, s2);
  if (r != stack) iq_free(&m->allocator, r);
  // Modes are unit vectors, so a vertex's variance is at most the sum: keep it a finite float.
  double total = 0;
  for (size_t k = 0; k < m->K; ++k) total += s2[k];
  if (!(total <= 1e38)) return IQ_ERR_NONFINITE;
  iq_vertex_spread(m, s2, stddev);
  return IQ_OK;
}

}  // extern "C"
