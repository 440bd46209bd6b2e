// Default allocator (malloc/free) and the wrappers every runtime allocation goes through.
#include <stdlib.h>

#include "model.h"

namespace {
void* default_alloc(void*, size_t size) { return malloc(size); }
void default_free(void*, void* p) { free(p); }
}  // namespace

void iq_allocator_init(iq_allocator* dst, const iq_allocator* src) {
  if (src && src->alloc && src->free) {
    *dst = *src;
  } else {
    dst->alloc = default_alloc;
    dst->free = default_free;
    dst->user = nullptr;
  }
}

void* iq_alloc(const iq_allocator* a, size_t size) { return a->alloc(a->user, size ? size : 1); }

void iq_free(const iq_allocator* a, void* p) {
  if (p) a->free(a->user, p);
}
