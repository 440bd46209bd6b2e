// The *_file convenience exports: the stream exports into a file that appears complete or not at
// all. The export goes to a temporary name in the target's folder (".<name>.iqtmp-<host>-<pid>-<k><.ext>",
// created with O_EXCL), is synced to disk and renamed over `path`. This is the builder's
// util/atomic_file recipe redone in plain libc/POSIX: the runtime links neither the C++ library
// nor the builder, and has no signal handler, so no registration of the temporary either.
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "isoquad.h"

namespace {

int file_sink(void* user, const void* data, size_t size) {
  return fwrite(data, 1, size, (FILE*)user) == size;
}

typedef iq_status (*Export)(const iq_model*, const double*, size_t, const iq_export_options*,
                            iq_write_fn, void*);

// Creates a fresh temporary next to `path` into `temp` (size `cap`); returns its stream or null.
FILE* open_temporary(const char* path, char* temp, size_t cap) {
  const char* slash = strrchr(path, '/');
  const char* name = slash ? slash + 1 : path;
  const int dir_len = (int)(name - path);
  const char* dot = strrchr(name, '.');
  const char* ext = dot && dot != name ? dot : "";
  char host[64] = {0};
  if (gethostname(host, sizeof host - 1) != 0 || !host[0]) strcpy(host, "host");
  for (char* c = host; *c; ++c)
    if (*c == '/' || *c == '-') *c = '_';  // as the builder names them (util/atomic_file.h)
  for (int k = 0; k < 1000; ++k) {
    int n = snprintf(temp, cap, "%.*s.%s.iqtmp-%s-%ld-%d%s", dir_len, path, name, host, (long)getpid(), k, ext);
    if (n < 0 || (size_t)n >= cap) return nullptr;
    int fd = open(temp, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      FILE* f = fdopen(fd, "wb");
      if (!f) close(fd), unlink(temp);
      return f;
    }
    if (errno != EEXIST) return nullptr;
  }
  return nullptr;
}

iq_status to_file(Export f, const iq_model* m, const double* params, size_t count,
                  const iq_export_options* o, const char* path) {
  if (!m || !params || !path) return IQ_ERR_NULL;
  char temp[4096];
  FILE* out = open_temporary(path, temp, sizeof temp);
  if (!out) return IQ_ERR_IO;
  iq_status s = f(m, params, count, o, file_sink, out);
  if (s == IQ_OK && (fflush(out) != 0 || fsync(fileno(out)) != 0)) s = IQ_ERR_IO;
  if (fclose(out) != 0 && s == IQ_OK) s = IQ_ERR_IO;
  if (s == IQ_OK && rename(temp, path) != 0) s = IQ_ERR_IO;
  if (s != IQ_OK) unlink(temp);  // never leave a half-written file behind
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
