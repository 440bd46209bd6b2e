// isoquad inspect: placeholder until its issue lands. Says so and fails; never pretends.
#include <cstdio>

#include "cli/commands.h"

namespace isoquad::cli {
int runInspect(int, char**) {
  std::fprintf(stderr, "isoquad inspect: not implemented yet in this build\n");
  return 2;
}
}  // namespace isoquad::cli
