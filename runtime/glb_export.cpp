// glTF 2.0 binary (GLB) export, written by hand: JSON chunk + BIN chunk. Two passes over the
// binary data (one for accessor min/max, one to stream it) keep memory at a few 3N buffers
// instead of holding the whole morph-target buffer.
//
// Morph targets (docs/gltf.md): the base is the design centre x0 (every parameter at its
// default), c0 = c(x0). Mode k has a pair of targets: "+" = (hi_k - c0_k) mode_k and "-" =
// (lo_k - c0_k) mode_k, [lo_k, hi_k] the coefficient's range over the box (coefficient_range.h),
// with weights w+ = (c_k - c0_k) / (hi_k - c0_k) when c_k > c0_k and w- = (c0_k - c_k) /
// (c0_k - lo_k) when c_k < c0_k: every weight over the box is in [0,1], all zero at the centre.
// NORMAL target = normal(base + target) - normal(base): exact at weight 0 or 1 of a single
// target, a linearisation in between (viewers blend normal deltas linearly, then normalise).
// Coordinates are converted to the export frame (gltf_frame.h) as each segment is produced;
// everything is computed in the model's frame first, so normals are the runtime's own.
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "coefficient_range.h"
#include "geometry.h"
#include "gltf_frame.h"
#include "interpolate.h"
#include "model.h"
#include "text.h"

namespace {

enum SegKind { kBasePos, kBaseNrm, kIndices, kTargetPos, kTargetNrm, kTimes, kWeights };

struct Segment {
  SegKind kind;
  size_t k;            // target index for kTarget*: mode k / 2, "+" when even
  size_t count;        // elements (VEC3 = 1 element)
  const char* type;    // "VEC3" / "SCALAR"
  int component;       // 5126 float, 5125 uint32
  size_t components;   // floats/uints per element
  int target;          // bufferView target (0 = none)
  bool minmax;
  float min[3], max[3];
  size_t offset;       // in the BIN chunk
};

struct Exporter {
  const iq_model* m;
  const iq_allocator* a;
  iq_frame frame;
  float *pos, *nrm;                // 3N each: the base, model frame
  float *out, *tpos, *tnrm;        // 3N each: scratch
  uint32_t* indices;               // 3T
  size_t tri_count;
  size_t K;                        // modes with targets (0 for a single geometry)
  double *c0, *lo, *hi, *coef;     // K each (coef K + 1)
  size_t frames;
  float *times, *weights;          // frames, frames*2K
  Segment* seg;                    // 3 + 2*2K + 2 entries
  size_t seg_count;
};

float mode_value(const iq_model* m, size_t k, size_t i) {
  size_t j = k * 3 * m->N + i;
  return m->modes ? m->modes[j] : (float)(m->qvalues[j] * (double)m->qscale[k]);
}

// Returns the coefficient of mode t / 2 at weight 1 of target t.
double target_end(const Exporter* e, size_t t) { return t % 2 ? e->lo[t / 2] : e->hi[t / 2]; }

// Returns a pointer to the segment's bytes in the export frame (valid until the next call).
const void* produce(Exporter* e, const Segment& s) {
  const size_t N = e->m->N, n3 = 3 * N;
  switch (s.kind) {
    case kBasePos:
    case kBaseNrm:
      memcpy(e->out, s.kind == kBasePos ? e->pos : e->nrm, n3 * sizeof(float));
      iq_frame_apply(&e->frame, e->out, N, s.kind == kBasePos);
      return e->out;
    case kIndices: return e->indices;
    case kTimes: return e->times;
    case kWeights: return e->weights;
    case kTargetPos:
    case kTargetNrm: {
      const size_t k = s.k / 2;
      const double dc = target_end(e, s.k) - e->c0[k];
      for (size_t i = 0; i < n3; ++i) e->tpos[i] = (float)(dc * mode_value(e->m, k, i));
      if (s.kind == kTargetPos) {
        iq_frame_apply(&e->frame, e->tpos, N, true);
        return e->tpos;
      }
      for (size_t i = 0; i < n3; ++i) e->tpos[i] += e->pos[i];
      iq_normals(e->m, e->tpos, e->tnrm);
      for (size_t i = 0; i < n3; ++i) e->tnrm[i] -= e->nrm[i];
      iq_frame_apply(&e->frame, e->tnrm, N, false);
      return e->tnrm;
    }
  }
  return nullptr;
}

void add_segment(Exporter* e, SegKind kind, size_t k, size_t count, const char* type,
                 int component, size_t components, int target, bool minmax) {
  Segment& s = e->seg[e->seg_count++];
  s.kind = kind;
  s.k = k;
  s.count = count;
  s.type = type;
  s.component = component;
  s.components = components;
  s.target = target;
  s.minmax = minmax;
}

void compute_minmax(Exporter* e, Segment& s) {
  const float* p = (const float*)produce(e, s);
  for (size_t c = 0; c < s.components; ++c) s.min[c] = s.max[c] = p[c];
  for (size_t i = 0; i < s.count; ++i)
    for (size_t c = 0; c < s.components; ++c) {
      float v = p[i * s.components + c];
      if (v < s.min[c]) s.min[c] = v;
      if (v > s.max[c]) s.max[c] = v;
    }
}

void json_floats(iq_text* t, const float* v, size_t n) {
  iq_text_printf(t, "[");
  for (size_t i = 0; i < n; ++i) {
    if (i) iq_text_printf(t, ",");
    iq_text_number(t, v[i], 9);  // 9 digits round-trip a float exactly (validator compares)
  }
  iq_text_printf(t, "]");
}

// Appends the mesh's parameter list: name, unit, range, the centre (base) and shown value.
void json_parameters(const iq_model* m, iq_text* t, const double* shown) {
  iq_text_printf(t, "\"parameters\":[");
  for (size_t d = 0; d < m->D; ++d) {
    iq_text_printf(t, "%s{\"name\":", d ? "," : "");
    iq_text_json_string(t, m->names[d]);
    iq_text_printf(t, ",\"unit\":");
    iq_text_json_string(t, m->units[d]);
    iq_text_printf(t, ",\"min\":");
    iq_text_number(t, m->pmin[d], 17);
    iq_text_printf(t, ",\"max\":");
    iq_text_number(t, m->pmax[d], 17);
    iq_text_printf(t, ",\"centre\":");
    iq_text_number(t, m->pdefault[d], 17);
    iq_text_printf(t, ",\"value\":");
    iq_text_number(t, shown[d], 17);
    iq_text_printf(t, "}");
  }
  iq_text_printf(t, "]");
}

// Appends the morph targets' names and coefficient ranges (mesh extras).
void json_targets(const Exporter* e, iq_text* t) {
  const size_t T = 2 * e->K;
  iq_text_printf(t, "\"targetNames\":[");
  for (size_t j = 0; j < T; ++j) iq_text_printf(t, "%s\"mode%zu%c\"", j ? "," : "", j / 2 + 1, j % 2 ? '-' : '+');
  iq_text_printf(t, "],\"targets\":[");
  for (size_t j = 0; j < T; ++j) {
    iq_text_printf(t, "%s{\"mode\":%zu,\"side\":\"%c\",\"coefficientAtWeight0\":", j ? "," : "", j / 2 + 1,
                   j % 2 ? '-' : '+');
    iq_text_number(t, e->c0[j / 2], 17);
    iq_text_printf(t, ",\"coefficientAtWeight1\":");
    iq_text_number(t, target_end(e, j), 17);
    iq_text_printf(t, "}");
  }
  iq_text_printf(t, "],");
}

void write_json(Exporter* e, iq_text* t, const double* shown, const float* default_weights,
                size_t bin_size, long animate) {
  const iq_model* m = e->m;
  const size_t T = 2 * e->K;
  iq_text_printf(t, "{\"asset\":{\"version\":\"2.0\",\"generator\":\"isoquad runtime %u\"},",
                 IQ_VERSION);
  iq_text_printf(t, "\"scene\":0,\"scenes\":[{\"nodes\":[0]}],");
  iq_text_printf(t, "\"nodes\":[{\"mesh\":0,\"name\":\"isoquad\",\"extras\":");
  iq_frame_json(&e->frame, m, t);
  // A neutral, non-metallic grey: metals look black without an environment map, and open
  // surfaces are seen from both sides.
  iq_text_printf(t, "}],\"materials\":[{\"name\":\"isoquad grey\",\"pbrMetallicRoughness\":"
                    "{\"baseColorFactor\":[0.8,0.8,0.82,1],\"metallicFactor\":0,\"roughnessFactor\":0.5},"
                    "\"doubleSided\":true}],");
  iq_text_printf(t, "\"meshes\":[{\"name\":\"isoquad\",\"primitives\":[{\"attributes\":"
                    "{\"POSITION\":0,\"NORMAL\":1},\"indices\":2,\"material\":0,\"mode\":4");
  if (T) {
    iq_text_printf(t, ",\"targets\":[");
    for (size_t j = 0; j < T; ++j)
      iq_text_printf(t, "%s{\"POSITION\":%zu,\"NORMAL\":%zu}", j ? "," : "", 3 + 2 * j, 4 + 2 * j);
    iq_text_printf(t, "]");
  }
  iq_text_printf(t, "}]");
  if (T) {
    iq_text_printf(t, ",\"weights\":");
    json_floats(t, default_weights, T);
  }
  iq_text_printf(t, ",\"extras\":{");
  if (T) json_targets(e, t);
  json_parameters(m, t, shown);
  iq_text_printf(t, ",\"lengthUnit\":");
  iq_text_json_string(t, m->length_unit);
  iq_text_printf(t, "}}],");
  iq_text_printf(t, "\"buffers\":[{\"byteLength\":%zu}],\"bufferViews\":[", bin_size);
  for (size_t i = 0; i < e->seg_count; ++i) {
    const Segment& s = e->seg[i];
    iq_text_printf(t, "%s{\"buffer\":0,\"byteOffset\":%zu,\"byteLength\":%zu", i ? "," : "",
                   s.offset, s.count * s.components * 4);
    if (s.target) iq_text_printf(t, ",\"target\":%d", s.target);
    iq_text_printf(t, "}");
  }
  iq_text_printf(t, "],\"accessors\":[");
  for (size_t i = 0; i < e->seg_count; ++i) {
    const Segment& s = e->seg[i];
    iq_text_printf(t, "%s{\"bufferView\":%zu,\"componentType\":%d,\"count\":%zu,\"type\":\"%s\"",
                   i ? "," : "", i, s.component, s.count, s.type);
    if (s.minmax) {
      iq_text_printf(t, ",\"min\":");
      json_floats(t, s.min, s.components);
      iq_text_printf(t, ",\"max\":");
      json_floats(t, s.max, s.components);
    }
    iq_text_printf(t, "}");
  }
  iq_text_printf(t, "]");
  if (animate >= 0) {
    iq_text_printf(t, ",\"animations\":[{\"name\":");
    iq_text_json_string(t, m->names[animate]);
    iq_text_printf(t, ",\"samplers\":[{\"input\":%zu,\"output\":%zu,\"interpolation\":\"LINEAR\"}],"
                      "\"channels\":[{\"sampler\":0,\"target\":{\"node\":0,\"path\":\"weights\"}}]}]",
                   e->seg_count - 2, e->seg_count - 1);
  }
  iq_text_printf(t, "}");
}

bool put_u32(iq_write_fn write, void* user, uint32_t v) {
  uint8_t b[4] = {(uint8_t)v, (uint8_t)(v >> 8), (uint8_t)(v >> 16), (uint8_t)(v >> 24)};
  return write(user, b, 4);
}

iq_status write_glb(Exporter* e, iq_text* json, size_t bin_size, iq_write_fn write, void* user) {
  static const char spaces[4] = {' ', ' ', ' ', ' '};
  const size_t json_padded = (json->size + 3) & ~(size_t)3;
  const size_t total = 12 + 8 + json_padded + 8 + bin_size;
  if (total > 0xFFFFFFFFu) return IQ_ERR_SIZE;
  bool ok = write(user, "glTF", 4) && put_u32(write, user, 2) && put_u32(write, user, (uint32_t)total) &&
            put_u32(write, user, (uint32_t)json_padded) && put_u32(write, user, 0x4E4F534Au) &&
            write(user, json->data, json->size) &&
            (json_padded == json->size || write(user, spaces, json_padded - json->size)) &&
            put_u32(write, user, (uint32_t)bin_size) && put_u32(write, user, 0x004E4942u);
  for (size_t i = 0; ok && i < e->seg_count; ++i) {
    const Segment& s = e->seg[i];
    ok = write(user, produce(e, s), s.count * s.components * 4);
  }
  return ok ? IQ_OK : IQ_ERR_IO;
}

void* take(Exporter* e, size_t bytes, bool* ok) {
  void* p = iq_alloc(e->a, bytes);
  if (!p) *ok = false;
  return p;
}

void release(Exporter* e) {
  void* ptrs[] = {e->seg, e->pos, e->nrm, e->out, e->tpos, e->tnrm, e->indices, e->c0, e->lo, e->hi, e->coef,
                  e->times, e->weights};
  for (void* p : ptrs) iq_free(e->a, p);
}

void triangulate(const iq_model* m, uint32_t* out) {
  for (size_t f = 0; f < m->quad_count; ++f) {
    const uint32_t* q = m->quads + 4 * f;
    uint32_t* t = out + 6 * f;
    t[0] = q[0]; t[1] = q[1]; t[2] = q[2];
    t[3] = q[0]; t[4] = q[2]; t[5] = q[3];
  }
  if (m->triangle_count)
    memcpy(out + 6 * m->quad_count, m->triangles, 3 * m->triangle_count * sizeof(uint32_t));
}

float clamp01(double w) { return (float)(w < 0 ? 0 : w > 1 ? 1 : w); }

// Writes the weights of mode k's pair of targets for coefficient c: the "+" target carries c
// above the centre's value, the "-" target below it. Clamped into [0,1] unless the point
// itself lies outside the box (extrapolation shows weights beyond 1 rather than hiding it).
void pair_weights(const Exporter* e, size_t k, double c, bool clamp, float* w) {
  const double up = c > e->c0[k] ? (c - e->c0[k]) / (e->hi[k] - e->c0[k]) : 0;
  const double down = c < e->c0[k] ? (e->c0[k] - c) / (e->c0[k] - e->lo[k]) : 0;
  w[0] = clamp ? clamp01(up) : (float)up;
  w[1] = clamp ? clamp01(down) : (float)down;
}

iq_status export_glb(const iq_model* m, const double* params, size_t param_count,
                     const iq_export_options* o, iq_write_fn write, void* user, bool morph) {
  if (!m || !params || !write) return IQ_ERR_NULL;
  double x[IQ_MAX_PARAMETERS];
  unsigned flags = 0;
  iq_status s = iq_normalise(m, params, param_count, iq_policy(o ? &o->range_policy : nullptr), x, &flags);
  if (s != IQ_OK) return s;
  {
    double c[IQ_MAX_MODES];  // the point itself must evaluate finitely (before any allocation)
    iq_predict(m, x, c);
    if ((s = iq_check_coefficients(m, c)) != IQ_OK) return s;
  }
  long animate = -1;
  if (morph && o && o->animate) {
    if (o->animate_parameter >= m->D) return IQ_ERR_ARGUMENT;
    if (m->K) animate = (long)o->animate_parameter;
  }
  Exporter e;
  memset(&e, 0, sizeof e);
  e.m = m;
  e.a = &m->allocator;
  if ((s = iq_frame_from_options(m, o, &e.frame)) != IQ_OK) return s;
  const size_t N = m->N, n3 = 3 * N;
  e.tri_count = 2 * m->quad_count + m->triangle_count;
  e.K = morph ? m->K : 0;
  const size_t T = 2 * e.K;
  bool ok = true;
  e.pos = (float*)take(&e, n3 * 4, &ok);
  e.nrm = (float*)take(&e, n3 * 4, &ok);
  e.out = (float*)take(&e, n3 * 4, &ok);
  e.indices = (uint32_t*)take(&e, 3 * e.tri_count * 4, &ok);
  e.coef = (double*)take(&e, (m->K + 1) * 8, &ok);
  e.seg = (Segment*)take(&e, (5 + 2 * T) * sizeof(Segment), &ok);
  if (e.K) {
    e.tpos = (float*)take(&e, n3 * 4, &ok);
    e.tnrm = (float*)take(&e, n3 * 4, &ok);
    e.c0 = (double*)take(&e, e.K * 8, &ok);
    e.lo = (double*)take(&e, e.K * 8, &ok);
    e.hi = (double*)take(&e, e.K * 8, &ok);
  }
  if (animate >= 0) {
    e.frames = o->keyframes >= 2 ? o->keyframes : 33;
    e.times = (float*)take(&e, e.frames * 4, &ok);
    e.weights = (float*)take(&e, e.frames * T * 4, &ok);
  }
  if (!ok) {
    release(&e);
    return IQ_ERR_NO_MEMORY;
  }
  triangulate(m, e.indices);
  // Base geometry: the point itself (single GLB) or the design centre (morph GLB).
  iq_predict(m, x, e.coef);
  float default_weights[2 * IQ_MAX_MODES];
  if (e.K) {
    double x0[IQ_MAX_PARAMETERS];
    for (size_t d = 0; d < m->D; ++d) x0[d] = (m->pdefault[d] - m->pmin[d]) / (m->pmax[d] - m->pmin[d]);
    iq_coefficient_range(m, x0, e.lo, e.hi, e.coef);
    iq_predict(m, x0, e.c0);
    iq_predict(m, x, e.coef);
    const bool inside = !(flags & IQ_EVAL_EXTRAPOLATED);
    for (size_t k = 0; k < e.K; ++k) pair_weights(&e, k, e.coef[k], inside, default_weights + 2 * k);
    memcpy(e.coef, e.c0, e.K * sizeof(double));
  }
  iq_accumulate(m, e.coef, e.pos);
  iq_normals(m, e.pos, e.nrm);
  if (animate >= 0) {
    const double duration = o->duration_seconds > 0 ? o->duration_seconds : 4.0;
    double xa[IQ_MAX_PARAMETERS];
    memcpy(xa, x, sizeof xa);
    for (size_t f = 0; f < e.frames; ++f) {
      const double u = (double)f / (double)(e.frames - 1);
      e.times[f] = (float)(duration * u);
      xa[animate] = u;
      iq_predict(m, xa, e.coef);
      for (size_t k = 0; k < e.K; ++k) pair_weights(&e, k, e.coef[k], true, e.weights + f * T + 2 * k);
    }
  }
  add_segment(&e, kBasePos, 0, N, "VEC3", 5126, 3, 34962, true);
  add_segment(&e, kBaseNrm, 0, N, "VEC3", 5126, 3, 34962, false);
  add_segment(&e, kIndices, 0, 3 * e.tri_count, "SCALAR", 5125, 1, 34963, false);
  for (size_t j = 0; j < T; ++j) {
    add_segment(&e, kTargetPos, j, N, "VEC3", 5126, 3, 34962, true);
    add_segment(&e, kTargetNrm, j, N, "VEC3", 5126, 3, 34962, false);
  }
  if (animate >= 0) {
    add_segment(&e, kTimes, 0, e.frames, "SCALAR", 5126, 1, 0, true);
    add_segment(&e, kWeights, 0, e.frames * T, "SCALAR", 5126, 1, 0, false);
  }
  size_t bin = 0;
  for (size_t i = 0; i < e.seg_count; ++i) {
    Segment& sg = e.seg[i];
    sg.offset = bin;
    bin += sg.count * sg.components * 4;  // every element is 4 bytes: offsets stay aligned
    if (sg.minmax) compute_minmax(&e, sg);
  }
  double shown[IQ_MAX_PARAMETERS];
  for (size_t d = 0; d < m->D; ++d) shown[d] = m->pmin[d] + x[d] * (m->pmax[d] - m->pmin[d]);
  iq_text json = {e.a, nullptr, 0, 0, 0};
  write_json(&e, &json, shown, default_weights, bin, animate);
  iq_status s2 = json.failed ? IQ_ERR_NO_MEMORY : write_glb(&e, &json, bin, write, user);
  iq_text_free(&json);
  release(&e);
  return s2;
}

}  // namespace

extern "C" {

IQ_API iq_status iq_write_glb(const iq_model* m, const double* params, size_t param_count,
                              const iq_export_options* options, iq_write_fn write, void* user) {
  return export_glb(m, params, param_count, options, write, user, false);
}

IQ_API iq_status iq_write_morph_glb(const iq_model* m, const double* params, size_t param_count,
                                    const iq_export_options* options, iq_write_fn write,
                                    void* user) {
  return export_glb(m, params, param_count, options, write, user, true);
}

}  // extern "C"
