// The *_file convenience exports: the stream exports into a stdio file.
#include <stdio.h>

#include "isoquad.h"

namespace {

int file_sink(void* user, const void* data, size_t size) {
  return fwrite(data, 1, size, (FILE*)user) == size;
}

typedef iq_status (*Export)(const iq_model*, const double*, size_t, const iq_export_options*,
                            iq_write_fn, void*);

iq_status to_file(Export f, const iq_model* m, const double* params, size_t count,
                  const iq_export_options* o, const char* path) {
  if (!m || !params || !path) return IQ_ERR_NULL;
  FILE* out = fopen(path, "wb");
  if (!out) return IQ_ERR_IO;
  iq_status s = f(m, params, count, o, file_sink, out);
  if (fclose(out) != 0 && s == IQ_OK) s = IQ_ERR_IO;
  if (s != IQ_OK) remove(path);  // never leave a half-written file behind
  return s;
}

}  // namespace

extern "C" {

IQ_API iq_status iq_write_glb_file(const iq_model* m, const double* params, size_t count,
                                   const iq_export_options* o, const char* path) {
  return to_file(iq_write_glb, m, params, count, o, path);
}

IQ_API iq_status iq_write_morph_glb_file(const iq_model* m, const double* params, size_t count,
                                         const iq_export_options* o, const char* path) {
  return to_file(iq_write_morph_glb, m, params, count, o, path);
}

IQ_API iq_status iq_write_obj_file(const iq_model* m, const double* params, size_t count,
                                   const iq_export_options* o, const char* path) {
  return to_file(iq_write_obj, m, params, count, o, path);
}

}  // extern "C"
