// A growable text buffer on the model's allocator, for the glTF JSON chunk and OBJ lines.
// Numbers are written locale-independently (a host may have called setlocale).
#pragma once
#include <stddef.h>

#include "isoquad.h"

struct iq_text {
  const iq_allocator* allocator;
  char* data;
  size_t size, capacity;
  int failed;  // an allocation failed; every later append is a no-op
};

// Appends printf-formatted text (no numbers with decimals: use iq_text_number).
void iq_text_printf(iq_text* t, const char* format, ...) __attribute__((format(printf, 2, 3)));
// Appends a number with `digits` significant digits, '.' as decimal point.
void iq_text_number(iq_text* t, double value, int digits);
// Appends a JSON string literal (quoted, escaped).
void iq_text_json_string(iq_text* t, const char* s);
// Releases the buffer.
void iq_text_free(iq_text* t);
