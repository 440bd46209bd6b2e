#pragma once
// Result<T> moved to util/result.h (every stage uses it); this header keeps old includes working.
#include "util/result.h"
