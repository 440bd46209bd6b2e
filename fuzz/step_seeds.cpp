// Seed corpus for iq_fuzz_step: the STEP fixtures of tests/mesh (box, filleted box, cylinder,
// a two-solid assembly), written into the current directory.
#include <cstdio>

#include "cad_fixtures.h"

int main() {
  using namespace cad_fixtures;
  for (const std::string& p : {boxStep("box.step"), filletedBoxStep("fillet.step"), cylinderStep("cylinder.step"),
                               boxStep("box_inch.step", "INCH"), assemblyStep("assembly.step")})
    std::printf("%s\n", p.c_str());
  return 0;
}
