// iq_explain_eval: the message behind an eval status, naming the parameter at fault. Kept
// apart from the eval path so that iq_eval stays a status-only, allocation-free loop; this
// repeats the cheap parameter checks and, only when the result is not finite, a few predicts.
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "error.h"
#include "geometry.h"
#include "interpolate.h"
#include "model.h"

namespace {

// The shortest %g spelling of v that reads back as v: a value just past max must not print
// as max itself ("2 is outside [1, 2]").
struct Number {
  char text[32];
  explicit Number(double v) {
    for (int digits = 6; digits <= 17; ++digits) {
      snprintf(text, sizeof text, "%.*g", digits, v);
      if (strtod(text, nullptr) == v) return;
    }
  }
};

bool outside(const iq_model* m, size_t d, double v) {
  v = iq_wrap(m, d, v);
  return v < m->pmin[d] || v > m->pmax[d];
}

// " UNIT" to follow a value of parameter d; "" when it has none.
struct Unit {
  char text[40];  // a longer unit is cut: the message has 256 characters in all
  Unit(const iq_model* m, size_t d) {
    snprintf(text, sizeof text, "%s%s", *m->units[d] ? " " : "", m->units[d]);
  }
};

// Appends "NAME = VALUE UNIT (range [MIN, MAX] UNIT)" to the message at `at`; returns the new end.
size_t describe(const iq_model* m, size_t d, double v, char* msg, size_t at, size_t cap) {
  if (at >= cap) return at;
  const Unit u(m, d);
  int w = snprintf(msg + at, cap - at, "%s'%s' = %s%s (range [%s, %s]%s)", at ? ", " : "", m->names[d],
                   Number(v).text, u.text, Number(m->pmin[d]).text, Number(m->pmax[d]).text, u.text);
  return w < 0 ? at : at + (size_t)w;
}

}  // namespace

extern "C" IQ_API iq_status iq_explain_eval(const iq_model* m, const double* params,
                                            size_t count, const iq_eval_options* options,
                                            iq_error* err) {
  if (!m || !params) return iq_fail(err, IQ_ERR_NULL, "iq_explain_eval: `model` or `params` is NULL");
  if (count != m->D)
    return iq_fail(err, IQ_ERR_SIZE, "%zu parameter values given, the model has %zu", count, m->D);
  const int policy = iq_policy(options ? &options->range_policy : nullptr);
  if (policy != IQ_RANGE_CLAMP && policy != IQ_RANGE_EXTRAPOLATE && policy != IQ_RANGE_ERROR)
    return iq_fail(err, IQ_ERR_ARGUMENT, "range policy %d is not clamp (0), extrapolate (1) or error (2)",
                   policy);
  for (size_t d = 0; d < m->D; ++d) {
    if (!isfinite(params[d]))
      return iq_fail(err, IQ_ERR_PARAM_NAN, "parameter '%s' is %g: not a finite number", m->names[d],
                     params[d]);
    if (policy == IQ_RANGE_ERROR && outside(m, d, params[d])) {
      const Unit u(m, d);
      return iq_fail(err, IQ_ERR_OUT_OF_RANGE,
                     "parameter '%s' = %s%s is outside its range [%s, %s]%s (range policy: error)",
                     m->names[d], Number(params[d]).text, u.text, Number(m->pmin[d]).text,
                     Number(m->pmax[d]).text, u.text);
    }
  }
  double x[IQ_MAX_PARAMETERS], c[IQ_MAX_MODES];
  iq_status s = iq_normalise(m, params, count, policy, x, nullptr);
  if (s != IQ_OK) return iq_fail(err, s, "%s", iq_status_message(s));
  iq_predict(m, x, c);
  if (iq_check_coefficients(m, c) == IQ_OK) {
    // What the range policy did, for a warning.
    if (!err) return IQ_OK;
    char names[sizeof err->message];
    size_t at = 0;
    for (size_t d = 0; d < m->D; ++d)
      if (outside(m, d, params[d])) at = describe(m, d, params[d], names, at, sizeof names);
    if (!at) return iq_fail(err, IQ_OK, "%s", "");
    return iq_fail(err, IQ_OK, "%s %s", policy == IQ_RANGE_CLAMP ? "clamped into the range:" : "extrapolated:",
                   names);
  }
  // Which parameters cause it: each one extrapolated outside its range, alone at its value with
  // the others clamped into the box. If none does alone, they do together: name them all.
  char names[sizeof err->message];
  size_t at = 0, named = 0;
  int pass = 0;
  for (; pass < 2 && !named; ++pass) {
    for (size_t d = 0; d < m->D; ++d) {
      if (policy != IQ_RANGE_EXTRAPOLATE || !outside(m, d, params[d])) continue;
      if (pass == 0) {
        double y[IQ_MAX_PARAMETERS];
        for (size_t e = 0; e < m->D; ++e) y[e] = x[e] < 0 ? 0 : x[e] > 1 ? 1 : x[e];
        y[d] = x[d];
        iq_predict(m, y, c);
        if (iq_check_coefficients(m, c) == IQ_OK) continue;
      }
      at = describe(m, d, params[d], names, at, sizeof names);
      ++named;
    }
  }
  if (!named)
    return iq_fail(err, IQ_ERR_NONFINITE,
                   "the result is not finite although every parameter is inside its range: the "
                   "model's coefficients overflow (a corrupt or degenerate ROM)");
  return iq_fail(err, IQ_ERR_NONFINITE,
                 "the result is not finite (a mode coefficient is NaN, infinite or overflows "
                 "float): %s %s too far outside the training box to extrapolate",
                 names, named == 1 ? "is" : pass == 2 ? "are together" : "are each");
}
