// Writes the ROM fixtures the CLI, host-example, validator and fuzz tests read:
//   cylinder.iqrom (exact 2-mode family), twist.iqrom (kriging, nonlinear), twist_q16.iqrom
//   (16-bit quantized modes), twist_rbf.iqrom (thin-plate RBF), and two the runtime must refuse:
//   twist_corrupt.iqrom (one byte changed) and twist_old.iqrom (no integrity trailer, as
//   written before 1.1).
// Usage: make_test_roms OUTDIR
#include <cstdio>
#include <string>

#include "isoquad.h"
#include "support/families.h"

using namespace isoquad::test;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_test_roms OUTDIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  RomParts twist = twistRom();
  RomParts q16 = twist;
  q16.quantize = true;
  FitOptions rbf;
  rbf.kind = isoquad::fb::InterpolationKind::Rbf;
  rbf.kernel = isoquad::fb::KernelKind::ThinPlateSpline;
  std::vector<uint8_t> corrupt = serializeRom(twist), old = corrupt;
  corrupt[corrupt.size() / 2] ^= 0x04;
  old.resize(old.size() - IQ_TRAILER_SIZE);
  bool ok = writeFile(dir + "/cylinder.iqrom", serializeRom(cylinderRom())) &&
            writeFile(dir + "/twist_corrupt.iqrom", corrupt) && writeFile(dir + "/twist_old.iqrom", old) &&
            writeFile(dir + "/twist.iqrom", serializeRom(twist)) &&
            writeFile(dir + "/twist_q16.iqrom", serializeRom(q16)) &&
            writeFile(dir + "/twist_rbf.iqrom", serializeRom(twistRom(rbf)));
  if (!ok) std::fprintf(stderr, "make_test_roms: cannot write into %s\n", dir.c_str());
  return ok ? 0 : 1;
}
