// Opening a ROM: get the bytes into 16-byte-aligned memory (mmap, a copy, or the caller's),
// check the integrity trailer (checksum.cpp), run the FlatBuffers Verifier on the bytes before
// it, then the semantic checks. Nothing is evaluated before all three.
#include <fcntl.h>
#include <stdio.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check_model.h"
#include "checksum.h"
#include "error.h"
#include "isoquad_rom_generated.h"
#include "model.h"

#if !defined(__BYTE_ORDER__) || __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "the runtime reads ROM arrays in place and needs a little-endian host"
#endif

namespace {

iq_model* new_model(const iq_open_options* options) {
  iq_allocator a;
  iq_allocator_init(&a, options ? options->allocator : nullptr);
  iq_model* m = (iq_model*)iq_alloc(&a, sizeof(iq_model));
  if (!m) return nullptr;
  memset(m, 0, sizeof *m);
  m->allocator = a;
  return m;
}

iq_status verify_and_check(iq_model* m, bool skip_checksum, iq_error* err) {
  if (m->size < 8 + IQ_TRAILER_SIZE || m->size >= FLATBUFFERS_MAX_BUFFER_SIZE)
    return iq_fail(err, IQ_ERR_FORMAT, "%zu bytes: not a ROM (too small or >= 2 GiB)", m->size);
  // The identifier first: "not an isoquad ROM" says more than a checksum failure would.
  if (!isoquad::fb::ModelBufferHasIdentifier(m->bytes))
    return iq_fail(err, IQ_ERR_FORMAT, "file identifier is not \"%s\": not an isoquad ROM",
                   isoquad::fb::ModelIdentifier());
  if (skip_checksum) {
    // The trailer still delimits the FlatBuffer, so it must be there.
    if (!iq_has_trailer(m->bytes, m->size)) return iq_fail_no_trailer(err);
  } else if (iq_status s = iq_check_trailer(m->bytes, m->size, err); s != IQ_OK) {
    return s;
  }
  m->size -= IQ_TRAILER_SIZE;
  // Depth: the schema nests 4 tables deep; the table limit bounds verification time.
  flatbuffers::Verifier verifier(m->bytes, m->size, 16, 10000000);
  if (!isoquad::fb::VerifyModelBuffer(verifier))
    return iq_fail(err, IQ_ERR_FORMAT,
                   "FlatBuffers verification failed: truncated or corrupt ROM (%zu bytes)",
                   m->size);
  return iq_check_model(m, err);
}

iq_status finish(iq_model* m, const iq_open_options* options, iq_model** out, iq_error* err) {
  iq_status s = verify_and_check(m, options && options->skip_checksum, err);
  if (s != IQ_OK) {
    iq_close(m);
    return s;
  }
  *out = m;
  if (err) {
    err->status = IQ_OK;
    err->message[0] = 0;
  }
  return IQ_OK;
}

}  // namespace

extern "C" {

IQ_API iq_status iq_open_memory(const void* data, size_t size, const iq_open_options* options,
                                iq_model** out, iq_error* err) {
  if (!out) return iq_fail(err, IQ_ERR_NULL, "iq_open_memory: `out` is NULL");
  *out = nullptr;
  if (!data) return iq_fail(err, IQ_ERR_NULL, "iq_open_memory: `data` is NULL");
  iq_model* m = new_model(options);
  if (!m) return iq_fail(err, IQ_ERR_NO_MEMORY, "iq_open_memory: out of memory");
  if (options && options->borrow_memory) {
    if ((uintptr_t)data % 16) {
      iq_close(m);
      return iq_fail(err, IQ_ERR_ARGUMENT, "iq_open_memory: borrowed memory must be 16-byte aligned");
    }
    m->bytes = (const uint8_t*)data;
  } else {
    m->owned = iq_alloc(&m->allocator, size);
    if (!m->owned || (uintptr_t)m->owned % 16) {
      iq_close(m);
      return iq_fail(err, m->owned ? IQ_ERR_ARGUMENT : IQ_ERR_NO_MEMORY,
                     "iq_open_memory: cannot get %zu bytes of 16-byte-aligned memory", size);
    }
    memcpy(m->owned, data, size);
    m->bytes = (const uint8_t*)m->owned;
  }
  m->size = size;
  return finish(m, options, out, err);
}

IQ_API iq_status iq_open_file(const char* path, const iq_open_options* options, iq_model** out,
                              iq_error* err) {
  if (!out) return iq_fail(err, IQ_ERR_NULL, "iq_open_file: `out` is NULL");
  *out = nullptr;
  if (!path) return iq_fail(err, IQ_ERR_NULL, "iq_open_file: `path` is NULL");
  int fd = open(path, O_RDONLY | O_CLOEXEC);
  if (fd < 0) return iq_fail(err, IQ_ERR_IO, "%s: cannot open", path);
  struct stat st;
  if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    close(fd);
    return iq_fail(err, IQ_ERR_IO, "%s: not a regular file", path);
  }
  if (st.st_size < 8 || (unsigned long long)st.st_size >= FLATBUFFERS_MAX_BUFFER_SIZE) {
    close(fd);
    return iq_fail(err, IQ_ERR_FORMAT, "%s: %lld bytes: not a ROM (too small or >= 2 GiB)", path,
                   (long long)st.st_size);
  }
  iq_model* m = new_model(options);
  if (!m) {
    close(fd);
    return iq_fail(err, IQ_ERR_NO_MEMORY, "%s: out of memory", path);
  }
  void* p = mmap(nullptr, (size_t)st.st_size, PROT_READ, MAP_PRIVATE, fd, 0);
  close(fd);
  if (p == MAP_FAILED) {
    iq_close(m);
    return iq_fail(err, IQ_ERR_IO, "%s: cannot map the file", path);
  }
  m->mapped = p;
  m->mapped_size = (size_t)st.st_size;
  m->bytes = (const uint8_t*)p;
  m->size = (size_t)st.st_size;
  iq_status s = finish(m, options, out, err);
  if (s != IQ_OK && err) {
    // Prefix the file name so the user knows which file is at fault.
    char msg[sizeof err->message];
    memcpy(msg, err->message, sizeof msg);
    if (snprintf(err->message, sizeof err->message, "%s: %s", path, msg) < 0) err->message[0] = 0;
  }
  return s;
}

IQ_API void iq_close(iq_model* model) {
  if (!model) return;
  iq_allocator a = model->allocator;
  if (model->mapped) munmap(model->mapped, model->mapped_size);
  iq_free(&a, model->owned);
  iq_free(&a, model->interp);
  iq_free(&a, model);
}

}  // extern "C"
