// isoquad eval: placeholder until its issue lands. Says so and fails; never pretends.
#include <cstdio>

#include "cli/commands.h"

namespace isoquad::cli {
int runEval(int, char**) {
  std::fprintf(stderr, "isoquad eval: not implemented yet in this build\n");
  return 2;
}
}  // namespace isoquad::cli
