// Semantic checks of a verified ROM buffer, filling the evaluation view of the model.
#pragma once
#include "model.h"

// Returns IQ_OK after checking every invariant of formats/README.md and filling `m`'s
// counts and array pointers from m->bytes; otherwise an error naming the field at fault.
iq_status iq_check_model(iq_model* m, iq_error* err);
