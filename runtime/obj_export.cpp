// Wavefront OBJ export: vertices in model order (so vertex i of every instance is the same
// analogous point), quads kept as 4-index faces, leftover triangles as 3-index faces.
#include <string.h>

#include "geometry.h"
#include "interpolate.h"
#include "model.h"
#include "text.h"

namespace {

// Flushes the text buffer into the sink once it holds more than `threshold` bytes.
bool flush(iq_text* t, iq_write_fn write, void* user, size_t threshold) {
  if (t->failed) return false;
  if (t->size < threshold) return true;
  bool ok = write(user, t->data, t->size);
  t->size = 0;
  return ok;
}

}  // namespace

extern "C" IQ_API iq_status iq_write_obj(const iq_model* m, const double* params,
                                         size_t param_count, const iq_export_options* o,
                                         iq_write_fn write, void* user) {
  if (!m || !params || !write) return IQ_ERR_NULL;
  double x[IQ_MAX_PARAMETERS];
  double c[IQ_MAX_MODES];
  iq_status s = iq_normalise(m, params, param_count, iq_policy(o ? &o->range_policy : nullptr), x, nullptr);
  if (s != IQ_OK) return s;
  iq_predict(m, x, c);
  if ((s = iq_check_coefficients(m, c)) != IQ_OK) return s;
  float* pos = (float*)iq_alloc(&m->allocator, 3 * m->N * sizeof(float));
  if (!pos) return IQ_ERR_NO_MEMORY;
  iq_accumulate(m, c, pos);
  iq_text t = {&m->allocator, nullptr, 0, 0, 0};
  bool ok = true;
  iq_text_printf(&t, "# isoquad ROM evaluated at");
  for (size_t d = 0; d < m->D; ++d) {
    iq_text_printf(&t, " %s=", m->names[d]);
    iq_text_number(&t, m->pmin[d] + x[d] * (m->pmax[d] - m->pmin[d]), 17);
  }
  iq_text_printf(&t, "\n# %zu vertices, %zu quads, %zu triangles\n", m->N, m->quad_count,
                 m->triangle_count);
  for (size_t v = 0; ok && v < m->N; ++v) {
    iq_text_printf(&t, "v ");
    iq_text_number(&t, pos[3 * v], 9);
    iq_text_printf(&t, " ");
    iq_text_number(&t, pos[3 * v + 1], 9);
    iq_text_printf(&t, " ");
    iq_text_number(&t, pos[3 * v + 2], 9);
    iq_text_printf(&t, "\n");
    ok = flush(&t, write, user, 1 << 16);
  }
  for (size_t f = 0; ok && f < m->quad_count; ++f) {
    const uint32_t* q = m->quads + 4 * f;
    iq_text_printf(&t, "f %u %u %u %u\n", q[0] + 1, q[1] + 1, q[2] + 1, q[3] + 1);
    ok = flush(&t, write, user, 1 << 16);
  }
  for (size_t f = 0; ok && f < m->triangle_count; ++f) {
    const uint32_t* q = m->triangles + 3 * f;
    iq_text_printf(&t, "f %u %u %u\n", q[0] + 1, q[1] + 1, q[2] + 1);
    ok = flush(&t, write, user, 1 << 16);
  }
  if (ok) ok = flush(&t, write, user, 0);
  s = t.failed ? IQ_ERR_NO_MEMORY : ok ? IQ_OK : IQ_ERR_IO;
  iq_text_free(&t);
  iq_free(&m->allocator, pos);
  return s;
}
