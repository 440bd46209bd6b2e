// isoquad layout: placeholder until its issue lands. Says so and fails; never pretends.
#include <cstdio>

#include "cli/commands.h"

namespace isoquad::cli {
int runLayout(int, char**) {
  std::fprintf(stderr, "isoquad layout: not implemented yet in this build\n");
  return 2;
}
}  // namespace isoquad::cli
