#include "error.h"

#include <stdarg.h>
#include <stdio.h>

iq_status iq_fail(iq_error* err, iq_status status, const char* format, ...) {
  if (err) {
    err->status = status;
    va_list args;
    va_start(args, format);
    vsnprintf(err->message, sizeof err->message, format, args);
    va_end(args);
  }
  return status;
}
