#include "text.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "model.h"

namespace {

bool reserve(iq_text* t, size_t extra) {
  if (t->failed) return false;
  if (t->size + extra + 1 <= t->capacity) return true;
  size_t cap = t->capacity ? t->capacity : 4096;
  while (cap < t->size + extra + 1) cap *= 2;
  char* p = (char*)iq_alloc(t->allocator, cap);
  if (!p) {
    t->failed = 1;
    return false;
  }
  if (t->data) {
    memcpy(p, t->data, t->size);
    iq_free(t->allocator, t->data);
  }
  t->data = p;
  t->capacity = cap;
  return true;
}

}  // namespace

void iq_text_printf(iq_text* t, const char* format, ...) {
  char small[512];
  va_list args;
  va_start(args, format);
  int n = vsnprintf(small, sizeof small, format, args);
  va_end(args);
  if (n < 0 || !reserve(t, (size_t)n)) return;
  if ((size_t)n < sizeof small) {
    memcpy(t->data + t->size, small, (size_t)n + 1);
  } else {
    va_start(args, format);
    vsnprintf(t->data + t->size, (size_t)n + 1, format, args);
    va_end(args);
  }
  t->size += (size_t)n;
}

void iq_text_number(iq_text* t, double value, int digits) {
  char buf[64];
  int n = snprintf(buf, sizeof buf, "%.*g", digits, value);
  if (n <= 0 || (size_t)n >= sizeof buf || !reserve(t, (size_t)n)) return;
  for (int i = 0; i < n; ++i) {  // a locale's decimal separator becomes '.'
    char c = buf[i];
    if (!((c >= '0' && c <= '9') || c == '-' || c == '+' || c == 'e' || c == 'E')) buf[i] = '.';
  }
  memcpy(t->data + t->size, buf, (size_t)n + 1);
  t->size += (size_t)n;
}

void iq_text_json_string(iq_text* t, const char* s) {
  iq_text_printf(t, "\"");
  for (; *s; ++s) {
    unsigned char c = (unsigned char)*s;
    if (c == '"' || c == '\\')
      iq_text_printf(t, "\\%c", c);
    else if (c < 0x20)
      iq_text_printf(t, "\\u%04x", c);
    else
      iq_text_printf(t, "%c", c);
  }
  iq_text_printf(t, "\"");
}

void iq_text_free(iq_text* t) {
  iq_free(t->allocator, t->data);
  t->data = nullptr;
  t->size = t->capacity = 0;
}
