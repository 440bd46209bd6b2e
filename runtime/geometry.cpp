#include "geometry.h"

#include <math.h>
#include <string.h>

namespace {

// A block of the output small enough to stay in L1 while every mode streams through it once;
// four modes are folded per pass so the block is loaded/stored K/4 times, not K times.
const size_t kBlock = 2048;

// The two hot loops get an AVX2+FMA clone picked at load time by the dynamic loader (ifunc);
// other x86-64 CPUs run the SSE2 baseline. Results differ only by FMA rounding.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__linux__)
#define IQ_CLONES __attribute__((target_clones("avx2,fma", "default")))
#else
#define IQ_CLONES
#endif

IQ_CLONES void accumulate_float(const float* __restrict modes, size_t n3, size_t K, const double* c,
                      float* __restrict out, size_t b, size_t e) {
  const size_t len = e - b;
  size_t k = 0;
  for (; k + 4 <= K; k += 4) {
    const float c0 = (float)c[k], c1 = (float)c[k + 1], c2 = (float)c[k + 2], c3 = (float)c[k + 3];
    const float* m0 = modes + k * n3 + b;
    const float* m1 = m0 + n3;
    const float* m2 = m1 + n3;
    const float* m3 = m2 + n3;
    for (size_t i = 0; i < len; ++i) out[i] += c0 * m0[i] + c1 * m1[i] + c2 * m2[i] + c3 * m3[i];
  }
  for (; k < K; ++k) {
    const float ck = (float)c[k];
    const float* mk = modes + k * n3 + b;
    for (size_t i = 0; i < len; ++i) out[i] += ck * mk[i];
  }
}

IQ_CLONES void accumulate_quantized(const int16_t* __restrict q, const float* scale, size_t n3, size_t K,
                          const double* c, float* __restrict out, size_t b, size_t e) {
  const size_t len = e - b;
  size_t k = 0;
  for (; k + 2 <= K; k += 2) {
    const float c0 = (float)(c[k] * scale[k]), c1 = (float)(c[k + 1] * scale[k + 1]);
    const int16_t* q0 = q + k * n3 + b;
    const int16_t* q1 = q0 + n3;
    for (size_t i = 0; i < len; ++i) out[i] += c0 * (float)q0[i] + c1 * (float)q1[i];
  }
  for (; k < K; ++k) {
    const float ck = (float)(c[k] * scale[k]);
    const int16_t* qk = q + k * n3 + b;
    for (size_t i = 0; i < len; ++i) out[i] += ck * (float)qk[i];
  }
}

inline void add_normal(float* nrm, uint32_t v, const float* n) {
  nrm[3 * v] += n[0];
  nrm[3 * v + 1] += n[1];
  nrm[3 * v + 2] += n[2];
}

// Cross product of a and b into out.
inline void cross(const float* a, const float* b, float* out) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

}  // namespace

iq_status iq_check_coefficients(const iq_model* m, const double* c) {
  // Half of FLT_MAX leaves room for the rounding of the float sums in iq_accumulate.
  const double kLimit = 1.7e38;
  double sum = 0;
  for (size_t k = 0; k < m->K; ++k) {
    if (!isfinite(c[k])) return IQ_ERR_NONFINITE;
    sum += fabs(c[k]);
  }
  return m->mean_peak + m->mode_peak * sum <= kLimit ? IQ_OK : IQ_ERR_NONFINITE;
}

void iq_accumulate(const iq_model* m, const double* c, float* out) {
  const size_t n3 = 3 * m->N;
  for (size_t b = 0; b < n3; b += kBlock) {
    const size_t e = b + kBlock < n3 ? b + kBlock : n3;
    float* o = out + b;
    memcpy(o, m->mean + b, (e - b) * sizeof(float));
    if (m->modes)
      accumulate_float(m->modes, n3, m->K, c, o, b, e);
    else if (m->qvalues)
      accumulate_quantized(m->qvalues, m->qscale, n3, m->K, c, o, b, e);
  }
}

void iq_vertex_spread(const iq_model* m, const double* s2, float* out) {
  const size_t N = m->N, n3 = 3 * N;
  memset(out, 0, N * sizeof(float));
  for (size_t k = 0; k < m->K; ++k) {
    // Quantized modes: value = q * scale, so |value|^2 * s2 = q^2 * (scale^2 s2).
    const float w = (float)(m->modes ? s2[k] : s2[k] * (double)m->qscale[k] * (double)m->qscale[k]);
    if (m->modes) {
      const float* v = m->modes + k * n3;
      for (size_t i = 0; i < N; ++i)
        out[i] += w * (v[3 * i] * v[3 * i] + v[3 * i + 1] * v[3 * i + 1] + v[3 * i + 2] * v[3 * i + 2]);
    } else {
      const int16_t* q = m->qvalues + k * n3;
      for (size_t i = 0; i < N; ++i) {
        const float a = q[3 * i], b = q[3 * i + 1], c = q[3 * i + 2];
        out[i] += w * (a * a + b * b + c * c);
      }
    }
  }
  for (size_t i = 0; i < N; ++i) out[i] = sqrtf(out[i]);
}

void iq_normals(const iq_model* m, const float* pos, float* nrm) {
  memset(nrm, 0, 3 * m->N * sizeof(float));
  for (size_t f = 0; f < m->quad_count; ++f) {
    const uint32_t* q = m->quads + 4 * f;
    const float *p0 = pos + 3 * q[0], *p1 = pos + 3 * q[1], *p2 = pos + 3 * q[2], *p3 = pos + 3 * q[3];
    // Cross product of the diagonals: twice the (vector) area of the quad, planar or not.
    float d0[3] = {p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
    float d1[3] = {p3[0] - p1[0], p3[1] - p1[1], p3[2] - p1[2]};
    float n[3];
    cross(d0, d1, n);
    for (int j = 0; j < 4; ++j) add_normal(nrm, q[j], n);
  }
  for (size_t f = 0; f < m->triangle_count; ++f) {
    const uint32_t* t = m->triangles + 3 * f;
    const float *p0 = pos + 3 * t[0], *p1 = pos + 3 * t[1], *p2 = pos + 3 * t[2];
    float e0[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
    float e1[3] = {p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
    float n[3];
    cross(e0, e1, n);
    for (int j = 0; j < 3; ++j) add_normal(nrm, t[j], n);
  }
  for (size_t v = 0; v < m->N; ++v) {
    float* n = nrm + 3 * v;
    double l = sqrt((double)n[0] * n[0] + (double)n[1] * n[1] + (double)n[2] * n[2]);
    if (l > 0 && isfinite(l)) {
      n[0] = (float)(n[0] / l);
      n[1] = (float)(n[1] / l);
      n[2] = (float)(n[2] / l);
    } else {
      n[0] = 0;
      n[1] = 0;
      n[2] = 1;
    }
  }
}
