// Filling an iq_error: the status plus a printf-style message naming what is wrong.
#pragma once
#include "isoquad.h"

// Returns `status` after writing the formatted message into *err (when err is not NULL).
iq_status iq_fail(iq_error* err, iq_status status, const char* format, ...)
    __attribute__((format(printf, 3, 4)));
