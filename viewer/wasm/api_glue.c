/* Scalar entry points for the viewer page on top of isoquad.h: opening from bytes with the
 * error message kept, and the fields of iq_parameter_info / iq_uncertainty one at a time, so
 * JavaScript never depends on C struct layouts. */
#include <stddef.h>

#include "isoquad.h"

static iq_error last_error;

/* Opens a ROM from `size` bytes (copied); NULL on failure, iqw_error() says why. */
iq_model* iqw_open(const void* bytes, size_t size) {
  iq_model* m = NULL;
  if (iq_open_memory(bytes, size, NULL, &m, &last_error) != IQ_OK) return NULL;
  return m;
}

/* The message of the last failed iqw_open. */
const char* iqw_error(void) { return last_error.message; }

static iq_parameter_info info(const iq_model* m, size_t d) {
  iq_parameter_info p = {"", "", 0, 0, 0, 0};
  iq_get_parameter(m, d, &p);
  return p;
}

const char* iqw_parameter_name(const iq_model* m, size_t d) { return info(m, d).name; }
const char* iqw_parameter_unit(const iq_model* m, size_t d) { return info(m, d).unit; }
double iqw_parameter_min(const iq_model* m, size_t d) { return info(m, d).min; }
double iqw_parameter_max(const iq_model* m, size_t d) { return info(m, d).max; }
double iqw_parameter_default(const iq_model* m, size_t d) { return info(m, d).default_value; }
double iqw_parameter_period(const iq_model* m, size_t d) { return info(m, d).period; }

/* iq_eval_uncertainty's total_rms at `params`, or -1 when the model has no variance data. */
double iqw_uncertainty_rms(const iq_model* m, const double* params, size_t count) {
  iq_uncertainty u;
  return iq_eval_uncertainty(m, params, count, NULL, &u, NULL) == IQ_OK ? u.total_rms : -1;
}
