// The per-mode interpolation models (kriging / RBF) of formats/README.md.
#pragma once
#include "model.h"

// Returns the range policy stored at `field` (IQ_RANGE_CLAMP for NULL) as a plain int: a C
// caller may store any int in the enum, which C++ must not load as the enum type.
int iq_policy(const iq_range_policy* field);

// Returns finite value v of parameter d wrapped into [min, min + period) when d is cyclic.
double iq_wrap(const iq_model* m, size_t d, double v);

// Returns IQ_OK after mapping user parameter values to normalised x (D values) under the
// range policy; sets IQ_EVAL_* bits in *flags.
iq_status iq_normalise(const iq_model* m, const double* params, size_t count,
                       int policy, double* x, unsigned* flags);

// Returns the K coefficients c_k(x) into c (stack-sized work only).
void iq_predict(const iq_model* m, const double* x, double* c);

// Writes s2_k(x), the kriging variance of each mode's coefficient (K values, >= 0) into s2;
// needs m->has_variance. `r` is scratch of n doubles.
void iq_mode_variances(const iq_model* m, const double* x, double* r, double* s2);

// Returns sum_k s2_k(x) (kriging variance summed over modes); needs m->has_variance.
// `r` is scratch of n doubles.
double iq_variance_sum(const iq_model* m, const double* x, double* r);
