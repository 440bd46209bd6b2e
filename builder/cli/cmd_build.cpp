// isoquad build: placeholder until its issue lands. Says so and fails; never pretends.
#include <cstdio>

#include "cli/commands.h"

namespace isoquad::cli {
int runBuild(int, char**) {
  std::fprintf(stderr, "isoquad build: not implemented yet in this build\n");
  return 2;
}
}  // namespace isoquad::cli
