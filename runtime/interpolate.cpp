#include "interpolate.h"

#include <math.h>
#include <string.h>

#include "isoquad_rom_generated.h"

namespace fb = isoquad::fb;

namespace {

const double kPi = 3.14159265358979323846;

double kernel(int kind, double d2) {
  switch ((fb::KernelKind)kind) {
    case fb::KernelKind::SquaredExponential: return exp(-0.5 * d2);
    case fb::KernelKind::Matern52: {
      double d = sqrt(d2), s5 = sqrt(5.0) * d;
      return (1 + s5 + 5.0 / 3.0 * d2) * exp(-s5);
    }
    case fb::KernelKind::ThinPlateSpline: return d2 > 0 ? 0.5 * d2 * log(d2) : 0.0;
    case fb::KernelKind::Multiquadric: return sqrt(1 + d2);
    case fb::KernelKind::Gaussian: return exp(-d2);
  }
  return 0;
}

// Squared scaled distance between normalised points (periodic where the parameter is cyclic).
double distance2(const iq_model* m, const double* inv_len, const double* a, const double* b) {
  double s = 0;
  for (size_t d = 0; d < m->D; ++d) {
    double delta = a[d] - b[d], t;
    if (m->period_norm[d] > 0) {
      double p = m->period_norm[d];
      t = sin(kPi * delta / p) * p / kPi * inv_len[d];
    } else {
      t = delta * inv_len[d];
    }
    s += t * t;
  }
  return s;
}

// h(x) into h (p values).
void trend(const iq_interpolant& in, size_t D, const double* x, double* h) {
  if (in.p == 0) return;
  h[0] = 1;
  if (in.p > 1)
    for (size_t d = 0; d < D; ++d) h[1 + d] = x[d];
}

// Correlations r_i = r(d(x, X_i)) of one mode.
void correlations(const iq_model* m, const iq_interpolant& in, const double* x, double* r) {
  for (size_t i = 0; i < m->n; ++i)
    r[i] = kernel(in.kernel, distance2(m, in.inv_length, x, m->training + i * m->D));
}

// Whether two modes share kernel and length scales, so their correlations are identical.
bool same_kernel(const iq_model* m, const iq_interpolant& a, const iq_interpolant& b) {
  if (a.kernel != b.kernel) return false;
  for (size_t d = 0; d < m->D; ++d)
    if (a.inv_length[d] != b.inv_length[d]) return false;
  return true;
}

}  // namespace

static_assert(sizeof(iq_range_policy) == sizeof(int), "enum stored as int");

int iq_policy(const iq_range_policy* field) {
  if (!field) return IQ_RANGE_CLAMP;
  int v;
  memcpy(&v, field, sizeof v);
  return v;
}

double iq_wrap(const iq_model* m, size_t d, double v) {
  if (m->period[d] > 0) {  // cyclic: wrap into [min, min + period)
    v = m->pmin[d] + fmod(v - m->pmin[d], m->period[d]);
    if (v < m->pmin[d]) v += m->period[d];
  }
  return v;
}

iq_status iq_normalise(const iq_model* m, const double* params, size_t count, int policy,
                       double* x, unsigned* flags) {
  if (!params) return IQ_ERR_NULL;
  if (count != m->D) return IQ_ERR_SIZE;
  if (policy != IQ_RANGE_CLAMP && policy != IQ_RANGE_EXTRAPOLATE && policy != IQ_RANGE_ERROR)
    return IQ_ERR_ARGUMENT;
  unsigned f = 0;
  for (size_t d = 0; d < m->D; ++d) {
    double v = params[d];
    if (!isfinite(v)) return IQ_ERR_PARAM_NAN;
    v = iq_wrap(m, d, v);
    if (v < m->pmin[d] || v > m->pmax[d]) {
      if (policy == IQ_RANGE_ERROR) return IQ_ERR_OUT_OF_RANGE;
      if (policy == IQ_RANGE_CLAMP) {
        v = v < m->pmin[d] ? m->pmin[d] : m->pmax[d];
        f |= IQ_EVAL_CLAMPED;
      } else {
        f |= IQ_EVAL_EXTRAPOLATED;
      }
    }
    x[d] = (v - m->pmin[d]) / (m->pmax[d] - m->pmin[d]);
  }
  if (flags) *flags = f;
  return IQ_OK;
}

void iq_predict(const iq_model* m, const double* x, double* c) {
  double h[IQ_MAX_PARAMETERS + 1];
  // Correlations are recomputed only when a mode's kernel differs from the previous one's
  // (builders often share length scales across modes); kept in a small stack window.
  enum { kWindow = 512 };
  double r[kWindow];
  const iq_interpolant* cached = nullptr;
  for (size_t k = 0; k < m->K; ++k) {
    const iq_interpolant& in = m->interp[k];
    double s = 0;
    trend(in, m->D, x, h);
    for (size_t j = 0; j < in.p; ++j) s += h[j] * in.beta[j];
    if (m->n <= kWindow) {
      if (!cached || !same_kernel(m, *cached, in)) {
        correlations(m, in, x, r);
        cached = &in;
      }
      for (size_t i = 0; i < m->n; ++i) s += in.alpha[i] * r[i];
    } else {
      for (size_t i = 0; i < m->n; ++i)
        s += in.alpha[i] * kernel(in.kernel, distance2(m, in.inv_length, x, m->training + i * m->D));
    }
    c[k] = s;
  }
}

void iq_mode_variances(const iq_model* m, const double* x, double* r, double* s2) {
  double h[IQ_MAX_PARAMETERS + 1], u[IQ_MAX_PARAMETERS + 1];
  const size_t n = m->n;
  for (size_t k = 0; k < m->K; ++k) {
    const iq_interpolant& in = m->interp[k];
    correlations(m, in, x, r);
    double rr = 0;  // r^T Rinv r
    for (size_t i = 0; i < n; ++i) {
      const double* row = in.r_inverse + i * n;
      double t = 0;
      for (size_t j = 0; j < n; ++j) t += row[j] * r[j];
      rr += r[i] * t;
    }
    trend(in, m->D, x, h);
    for (size_t a = 0; a < in.p; ++a) {  // u = (Rinv H)^T r - h
      double t = 0;
      for (size_t i = 0; i < n; ++i) t += in.r_inverse_h[i * in.p + a] * r[i];
      u[a] = t - h[a];
    }
    double ugu = 0;
    for (size_t a = 0; a < in.p; ++a)
      for (size_t b = 0; b < in.p; ++b) ugu += u[a] * in.g[a * in.p + b] * u[b];
    double v = in.sigma2 * (1 + in.nugget - rr + ugu);
    s2[k] = v > 0 ? v : 0;  // rounding can make a variance at a training point slightly negative
  }
}

double iq_variance_sum(const iq_model* m, const double* x, double* r) {
  double s2[IQ_MAX_MODES];
  iq_mode_variances(m, x, r, s2);
  double total = 0;
  for (size_t k = 0; k < m->K; ++k) total += s2[k];
  return total;
}
