// Why so many checks: the FlatBuffers Verifier proves only that every offset stays inside
// the buffer. Evaluation indexes arrays by counts taken from other fields, so every length,
// index and number it relies on is checked here once, and eval trusts them afterwards.
#include "check_model.h"

#include <math.h>
#include <string.h>

#include "error.h"
#include "isoquad_rom_generated.h"

namespace fb = isoquad::fb;

namespace {

template <typename T>
size_t len(const flatbuffers::Vector<T>* v) {
  return v ? v->size() : 0;
}

bool all_finite(const flatbuffers::Vector<double>* v) {
  for (size_t i = 0, e = len(v); i < e; ++i)
    if (!isfinite(v->Get(i))) return false;
  return true;
}

// Returns whether every value is finite, and their largest magnitude in *peak.
bool all_finite(const flatbuffers::Vector<float>* v, double* peak) {
  const float* p = v ? v->data() : nullptr;
  float top = 0;
  for (size_t i = 0, e = len(v); i < e; ++i) {
    if (!isfinite(p[i])) return false;
    const float a = fabsf(p[i]);
    top = a > top ? a : top;
  }
  *peak = top;
  return true;
}

bool indices_below(const flatbuffers::Vector<uint32_t>* v, size_t bound) {
  for (size_t i = 0, e = len(v); i < e; ++i)
    if (v->Get(i) >= bound) return false;
  return true;
}

// Overflow-safe a*b (sizes here are at most a few GiB): returns false on overflow.
bool mul(size_t a, size_t b, size_t* out) {
  if (a && b > SIZE_MAX / a) return false;
  *out = a * b;
  return true;
}

iq_status check_parameters(const fb::Model* model, iq_model* m, iq_error* err) {
  const auto* params = model->parameters();
  m->D = params->size();
  if (m->D == 0) return iq_fail(err, IQ_ERR_INVALID, "parameters: the model has no parameter");
  if (m->D > IQ_MAX_PARAMETERS)
    return iq_fail(err, IQ_ERR_INVALID, "parameters: %zu parameters, at most %d supported",
                   m->D, IQ_MAX_PARAMETERS);
  for (size_t d = 0; d < m->D; ++d) {
    const fb::Parameter* p = params->Get(d);
    const char* name = p->name()->c_str();
    if (!*name) return iq_fail(err, IQ_ERR_INVALID, "parameters[%zu]: empty name", d);
    for (size_t e = 0; e < d; ++e)
      if (!strcmp(m->names[e], name))
        return iq_fail(err, IQ_ERR_INVALID, "parameters[%zu]: name '%s' used twice", d, name);
    if (!isfinite(p->min()) || !isfinite(p->max()) || !(p->max() > p->min()))
      return iq_fail(err, IQ_ERR_INVALID, "parameter '%s': range [%g, %g] is not finite with max > min",
                     name, p->min(), p->max());
    if (!isfinite(p->default_value()) || p->default_value() < p->min() ||
        p->default_value() > p->max())
      return iq_fail(err, IQ_ERR_INVALID, "parameter '%s': default %g outside [%g, %g]", name,
                     p->default_value(), p->min(), p->max());
    if (!isfinite(p->period()) || p->period() < 0)
      return iq_fail(err, IQ_ERR_INVALID, "parameter '%s': period %g must be finite and >= 0",
                     name, p->period());
    m->names[d] = name;
    m->units[d] = p->unit() ? p->unit()->c_str() : "";
    m->pmin[d] = p->min();
    m->pmax[d] = p->max();
    m->pdefault[d] = p->default_value();
    m->period[d] = p->period();
    m->period_norm[d] = p->period() / (p->max() - p->min());
  }
  return IQ_OK;
}

iq_status check_connectivity(const fb::Model* model, iq_model* m, iq_error* err) {
  const fb::Connectivity* c = model->connectivity();
  const size_t N = m->N;
  if (len(c->quads()) % 4)
    return iq_fail(err, IQ_ERR_INVALID, "connectivity.quads: %zu indices, not a multiple of 4",
                   len(c->quads()));
  if (len(c->triangles()) % 3)
    return iq_fail(err, IQ_ERR_INVALID,
                   "connectivity.triangles: %zu indices, not a multiple of 3", len(c->triangles()));
  if (!indices_below(c->quads(), N))
    return iq_fail(err, IQ_ERR_INVALID, "connectivity.quads: an index is >= vertex_count %zu", N);
  if (!indices_below(c->triangles(), N))
    return iq_fail(err, IQ_ERR_INVALID, "connectivity.triangles: an index is >= vertex_count %zu",
                   N);
  m->quad_count = len(c->quads()) / 4;
  m->triangle_count = len(c->triangles()) / 3;
  if (m->quad_count + m->triangle_count == 0)
    return iq_fail(err, IQ_ERR_INVALID, "connectivity: no quad and no triangle");
  if (len(c->quad_patch()) && len(c->quad_patch()) != m->quad_count)
    return iq_fail(err, IQ_ERR_INVALID, "connectivity.quad_patch: %zu values for %zu quads",
                   len(c->quad_patch()), m->quad_count);
  if (len(c->vertex_flags()) && len(c->vertex_flags()) != N)
    return iq_fail(err, IQ_ERR_INVALID, "connectivity.vertex_flags: %zu values for %zu vertices",
                   len(c->vertex_flags()), N);
  if (len(c->sharp_edges()) % 2 || !indices_below(c->sharp_edges(), N))
    return iq_fail(err, IQ_ERR_INVALID,
                   "connectivity.sharp_edges: odd length or an index >= vertex_count");
  m->quads = c->quads() ? c->quads()->data() : nullptr;
  m->triangles = c->triangles() ? c->triangles()->data() : nullptr;
  return IQ_OK;
}

iq_status check_modes(const fb::Model* model, iq_model* m, iq_error* err) {
  size_t n3 = 3 * m->N, kn3;
  if (!mul(m->K, n3, &kn3)) return iq_fail(err, IQ_ERR_INVALID, "mode_count: K*3N overflows");
  if (len(model->mean()) != n3)
    return iq_fail(err, IQ_ERR_INVALID, "mean: %zu values, expected 3*vertex_count = %zu",
                   len(model->mean()), n3);
  if (!all_finite(model->mean(), &m->mean_peak))
    return iq_fail(err, IQ_ERR_INVALID, "mean: non-finite value");
  m->mean = model->mean()->data();
  const fb::QuantizedModes* q = model->quantized_modes();
  if (len(model->modes()) && q)
    return iq_fail(err, IQ_ERR_INVALID, "modes and quantized_modes are both present");
  if (q) {
    if (len(q->values()) != kn3 || len(q->scale()) != m->K)
      return iq_fail(err, IQ_ERR_INVALID,
                     "quantized_modes: %zu values and %zu scales, expected %zu and %zu",
                     len(q->values()), len(q->scale()), kn3, m->K);
    m->mode_peak = 0;
    for (size_t k = 0; k < m->K; ++k) {
      const double s = q->scale()->Get(k);
      if (!isfinite(s) || !(s > 0))
        return iq_fail(err, IQ_ERR_INVALID, "quantized_modes.scale[%zu]: must be finite and > 0",
                       k);
      if (32768 * s > m->mode_peak) m->mode_peak = 32768 * s;
    }
    m->qvalues = q->values()->data();
    m->qscale = q->scale()->data();
  } else {
    if (len(model->modes()) != kn3)
      return iq_fail(err, IQ_ERR_INVALID, "modes: %zu values, expected K*3N = %zu*%zu = %zu",
                     len(model->modes()), m->K, n3, kn3);
    if (!all_finite(model->modes(), &m->mode_peak))
      return iq_fail(err, IQ_ERR_INVALID, "modes: non-finite value");
    m->modes = m->K ? model->modes()->data() : nullptr;
  }
  const auto* sv = model->singular_values();
  if (len(sv) < m->K || len(sv) > m->n || !all_finite(sv))
    return iq_fail(err, IQ_ERR_INVALID,
                   "singular_values: %zu finite values expected between K = %zu and n = %zu",
                   len(sv), m->K, m->n);
  for (size_t i = 0; i < len(sv); ++i)
    if (sv->Get(i) < 0 || (i && sv->Get(i) > sv->Get(i - 1) * (1 + 1e-12)))
      return iq_fail(err, IQ_ERR_INVALID, "singular_values: not >= 0 and non-increasing at %zu", i);
  return IQ_OK;
}

size_t trend_terms(fb::TrendKind t, size_t D) {
  return t == fb::TrendKind::None ? 0 : t == fb::TrendKind::Constant ? 1 : 1 + D;
}

iq_status check_interpolant(const fb::Interpolant* in, const fb::Interpolation* ip, size_t k, iq_model* m,
                            double* inv_len, iq_error* err) {
  const size_t D = m->D, n = m->n;
  iq_interpolant& out = m->interp[k];
  if (!in) return iq_fail(err, IQ_ERR_INVALID, "interpolation.modes[%zu]: missing", k);
  if (in->kernel() > fb::KernelKind::MAX || in->trend() > fb::TrendKind::MAX)
    return iq_fail(err, IQ_ERR_INVALID, "interpolation.modes[%zu]: unknown kernel or trend", k);
  if (m->kriging && in->kernel() != fb::KernelKind::SquaredExponential &&
      in->kernel() != fb::KernelKind::Matern52)
    return iq_fail(err, IQ_ERR_INVALID,
                   "interpolation.modes[%zu]: kriging needs a SquaredExponential or Matern52 kernel",
                   k);
  const size_t p = trend_terms(in->trend(), D);
  if (len(in->length_scales()) != D)
    return iq_fail(err, IQ_ERR_INVALID, "interpolation.modes[%zu].length_scales: %zu values, expected D = %zu",
                   k, len(in->length_scales()), D);
  for (size_t d = 0; d < D; ++d) {
    double l = in->length_scales()->Get(d);
    if (!isfinite(l) || !(l > 0) || !isfinite(1.0 / l))
      return iq_fail(err, IQ_ERR_INVALID,
                     "interpolation.modes[%zu].length_scales[%zu] = %g: must be finite and > 0",
                     k, d, l);
    inv_len[d] = 1.0 / l;
  }
  if (len(in->beta()) != p || !all_finite(in->beta()))
    return iq_fail(err, IQ_ERR_INVALID, "interpolation.modes[%zu].beta: %zu values, expected %zu finite",
                   k, len(in->beta()), p);
  if (len(in->alpha()) != n || !all_finite(in->alpha()))
    return iq_fail(err, IQ_ERR_INVALID, "interpolation.modes[%zu].alpha: %zu values, expected n = %zu finite",
                   k, len(in->alpha()), n);
  if (!isfinite(in->loo_rms()) || in->loo_rms() < 0)
    return iq_fail(err, IQ_ERR_INVALID, "interpolation.modes[%zu].loo_rms: must be finite and >= 0", k);
  out.kernel = (int)in->kernel();
  out.trend = (int)in->trend();
  out.p = p;
  out.inv_length = inv_len;
  out.beta = p ? in->beta()->data() : nullptr;
  out.alpha = in->alpha()->data();
  out.loo_rms = in->loo_rms();
  out.sigma2 = in->sigma2();
  out.nugget = in->nugget();
  out.r_inverse = out.r_inverse_h = out.g = nullptr;
  if (!m->kriging) return IQ_OK;
  if (!isfinite(in->sigma2()) || in->sigma2() < 0 || !isfinite(in->nugget()) || in->nugget() < 0)
    return iq_fail(err, IQ_ERR_INVALID,
                   "interpolation.modes[%zu]: sigma2 and nugget must be finite and >= 0", k);
  const size_t lr = len(in->r_inverse()), lh = len(in->r_inverse_h()), lg = len(in->g());
  if (lr + lh + lg == 0) {
    // The shared variance data of modes with shared hyperparameters (checked finite once by
    // check_interpolation), else none: evaluates, no uncertainty.
    const size_t sr = len(ip->shared_r_inverse()), sh = len(ip->shared_r_inverse_h()), sg = len(ip->shared_g());
    if (sr + sh + sg == 0) return IQ_OK;
    if (sr != n * n || sh != n * p || sg != p * p)
      return iq_fail(err, IQ_ERR_INVALID,
                     "interpolation.shared_r_inverse/_h/g have %zu/%zu/%zu values, mode %zu expects %zu/%zu/%zu",
                     sr, sh, sg, k, n * n, n * p, p * p);
    out.r_inverse = ip->shared_r_inverse()->data();
    out.r_inverse_h = sh ? ip->shared_r_inverse_h()->data() : nullptr;
    out.g = sg ? ip->shared_g()->data() : nullptr;
    return IQ_OK;
  }
  if (lr != n * n || lh != n * p || lg != p * p)
    return iq_fail(err, IQ_ERR_INVALID,
                   "interpolation.modes[%zu]: r_inverse/r_inverse_h/g have %zu/%zu/%zu values, "
                   "expected %zu/%zu/%zu", k, lr, lh, lg, n * n, n * p, p * p);
  if (!all_finite(in->r_inverse()) || !all_finite(in->r_inverse_h()) || !all_finite(in->g()))
    return iq_fail(err, IQ_ERR_INVALID, "interpolation.modes[%zu]: non-finite variance data", k);
  out.r_inverse = in->r_inverse()->data();
  out.r_inverse_h = lh ? in->r_inverse_h()->data() : nullptr;
  out.g = lg ? in->g()->data() : nullptr;
  return IQ_OK;
}

iq_status check_interpolation(const fb::Model* model, iq_model* m, iq_error* err) {
  const fb::Interpolation* in = model->interpolation();
  if (in->kind() > fb::InterpolationKind::MAX)
    return iq_fail(err, IQ_ERR_INVALID, "interpolation.kind: unknown value %d", (int)in->kind());
  m->kriging = in->kind() == fb::InterpolationKind::Kriging;
  size_t nD, nK;
  if (!mul(m->n, m->D, &nD) || !mul(m->n, m->K, &nK))
    return iq_fail(err, IQ_ERR_INVALID, "snapshot_count: n*D overflows");
  if (len(in->training_points()) != nD || !all_finite(in->training_points()))
    return iq_fail(err, IQ_ERR_INVALID,
                   "interpolation.training_points: %zu values, expected n*D = %zu finite",
                   len(in->training_points()), nD);
  if (len(in->training_coefficients()) && len(in->training_coefficients()) != nK)
    return iq_fail(err, IQ_ERR_INVALID,
                   "interpolation.training_coefficients: %zu values, expected n*K = %zu",
                   len(in->training_coefficients()), nK);
  if (!all_finite(in->training_coefficients()))
    return iq_fail(err, IQ_ERR_INVALID, "interpolation.training_coefficients: non-finite value");
  if (len(in->modes()) != m->K)
    return iq_fail(err, IQ_ERR_INVALID, "interpolation.modes: %zu interpolants for K = %zu modes",
                   len(in->modes()), m->K);
  if (!all_finite(in->shared_r_inverse()) || !all_finite(in->shared_r_inverse_h()) || !all_finite(in->shared_g()))
    return iq_fail(err, IQ_ERR_INVALID, "interpolation.shared_r_inverse/_h/g: non-finite value");
  m->training = in->training_points()->data();
  // One block: K interpolants followed by K*D inverse length scales.
  size_t bytes = m->K * (sizeof(iq_interpolant) + m->D * sizeof(double));
  m->interp = (iq_interpolant*)iq_alloc(&m->allocator, bytes);
  if (!m->interp) return iq_fail(err, IQ_ERR_NO_MEMORY, "out of memory for %zu interpolants", m->K);
  double* inv = (double*)(m->interp + m->K);
  int variance = m->kriging;
  for (size_t k = 0; k < m->K; ++k) {
    iq_status s = check_interpolant(in->modes()->Get(k), in, k, m, inv + k * m->D, err);
    if (s != IQ_OK) return s;
    if (!m->interp[k].r_inverse) variance = 0;
  }
  m->has_variance = variance;
  return IQ_OK;
}

iq_status check_errors(const fb::Model* model, iq_model* m, iq_error* err) {
  const fb::ErrorEstimates* e = model->errors();
  m->truncation_rms = 0;
  if (!e) return IQ_OK;
  const double v[] = {e->loo_rms_length(), e->loo_max_length(), e->bbox_diagonal(),
                      e->truncation_rms(), e->captured_energy()};
  for (double x : v)
    if (!isfinite(x) || x < 0)
      return iq_fail(err, IQ_ERR_INVALID, "errors: a value is negative or not finite");
  if (e->captured_energy() > 1 + 1e-9)
    return iq_fail(err, IQ_ERR_INVALID, "errors.captured_energy %g > 1", e->captured_energy());
  if (len(e->projection_rms()) && len(e->projection_rms()) != m->K + 1)
    return iq_fail(err, IQ_ERR_INVALID, "errors.projection_rms: %zu values, expected K+1 = %zu",
                   len(e->projection_rms()), m->K + 1);
  if (!all_finite(e->projection_rms()))
    return iq_fail(err, IQ_ERR_INVALID, "errors.projection_rms: non-finite value");
  m->truncation_rms = e->truncation_rms();
  return IQ_OK;
}

}  // namespace

iq_status iq_check_model(iq_model* m, iq_error* err) {
  const fb::Model* model = fb::GetModel(m->bytes);
  if (model->format_major() != IQ_FORMAT_MAJOR)
    return iq_fail(err, IQ_ERR_VERSION, "format_major %u, this runtime reads %d",
                   model->format_major(), IQ_FORMAT_MAJOR);
  if (!model->connectivity()) return iq_fail(err, IQ_ERR_INVALID, "connectivity: missing");
  if (!model->interpolation()) return iq_fail(err, IQ_ERR_INVALID, "interpolation: missing");
  m->N = model->vertex_count();
  m->K = model->mode_count();
  m->n = model->snapshot_count();
  if (m->N == 0) return iq_fail(err, IQ_ERR_INVALID, "vertex_count: 0");
  if (m->N > (size_t)INT32_MAX / 3)
    return iq_fail(err, IQ_ERR_INVALID, "vertex_count: %zu is too large", m->N);
  if (m->n == 0) return iq_fail(err, IQ_ERR_INVALID, "snapshot_count: 0");
  if (m->K > m->n)
    return iq_fail(err, IQ_ERR_INVALID, "mode_count K = %zu exceeds snapshot_count n = %zu", m->K,
                   m->n);
  if (m->K > IQ_MAX_MODES)
    return iq_fail(err, IQ_ERR_INVALID, "mode_count %zu exceeds the runtime limit %d", m->K,
                   IQ_MAX_MODES);
  m->length_unit = model->length_unit() ? model->length_unit()->c_str() : "";
  iq_status s;
  if ((s = check_parameters(model, m, err)) != IQ_OK) return s;
  if ((s = check_connectivity(model, m, err)) != IQ_OK) return s;
  if ((s = check_modes(model, m, err)) != IQ_OK) return s;
  if ((s = check_interpolation(model, m, err)) != IQ_OK) return s;
  return check_errors(model, m, err);
}
