#include "coefficient_range.h"

#include <math.h>

#include "interpolate.h"

namespace {

const unsigned kPrimes[IQ_MAX_PARAMETERS] = {
    2,   3,   5,   7,   11,  13,  17,  19,  23,  29,  31,  37,  41,  43,  47,  53,
    59,  61,  67,  71,  73,  79,  83,  89,  97,  101, 103, 107, 109, 113, 127, 131,
    137, 139, 149, 151, 157, 163, 167, 173, 179, 181, 191, 193, 197, 199, 211, 223,
    227, 229, 233, 239, 241, 251, 257, 263, 269, 271, 277, 281, 283, 293, 307, 311};

double radical_inverse(unsigned i, unsigned base) {
  double f = 1, r = 0;
  while (i) {
    f /= base;
    r += f * (i % base);
    i /= base;
  }
  return r;
}

void include(const iq_model* m, const double* x, double* lo, double* hi, double* c) {
  iq_predict(m, x, c);
  for (size_t k = 0; k < m->K; ++k) {
    if (c[k] < lo[k]) lo[k] = c[k];
    if (c[k] > hi[k]) hi[k] = c[k];
  }
}

}  // namespace

void iq_coefficient_range(const iq_model* m, const double* x0, double* lo, double* hi, double* c) {
  double x[IQ_MAX_PARAMETERS];
  for (size_t k = 0; k < m->K; ++k) {
    lo[k] = INFINITY;
    hi[k] = -INFINITY;
  }
  include(m, x0, lo, hi, c);
  for (size_t i = 0; i < m->n; ++i) {
    // Cyclic training points may lie outside [0,1]; the box is what matters.
    for (size_t d = 0; d < m->D; ++d) {
      double v = m->training[i * m->D + d];
      x[d] = v < 0 ? 0 : v > 1 ? 1 : v;
    }
    include(m, x, lo, hi, c);
  }
  if (m->D <= 12) {
    for (unsigned corner = 0; corner < (1u << m->D); ++corner) {
      for (size_t d = 0; d < m->D; ++d) x[d] = (corner >> d) & 1u;
      include(m, x, lo, hi, c);
    }
  }
  for (unsigned i = 1; i <= 4096; ++i) {
    for (size_t d = 0; d < m->D; ++d) x[d] = radical_inverse(i, kPrimes[d]);
    include(m, x, lo, hi, c);
  }
  for (size_t k = 0; k < m->K; ++k) {
    double w = hi[k] - lo[k];
    // A coefficient constant over the box still gets two targets of non-zero width (they
    // then move nothing visible): a relative floor on the magnitude, absolute at zero.
    double floor = 1e-9 * (fabs(lo[k]) + fabs(hi[k])) + 1e-30;
    if (w < floor) w = floor;
    lo[k] -= 0.05 * w;
    hi[k] += 0.05 * w;
  }
}
