#pragma once
// The error builder/mesh throws for a mesh file it cannot use (an InputError: the message
// names the file and says what is wrong, so the CLI can print it as is and exit 1).
#include "util/input_error.h"

namespace isoquad {

class MeshError : public InputError {
 public:
  using InputError::InputError;
};

}  // namespace isoquad
