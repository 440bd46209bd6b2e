// rom_same_model A.iqrom B.iqrom TMP_PREFIX: exit 0 when the two ROM files hold the same model
// byte for byte once the provenance (time stamp, command line, input paths and hashes) is
// set aside: each file is read, its provenance cleared, and written again; the two rewrites
// must be identical files. On a difference, names the first part that differs.
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include "rom/rom_file.h"

using namespace isoquad::rom;

namespace {

std::string bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

template <typename A>
bool same(const A& a, const A& b) {
  return a.size() == b.size() && (a.size() == 0 || a == b);
}

const char* firstDifference(const Rom& a, const Rom& b) {
  if (a.parameters.size() != b.parameters.size()) return "parameters";
  if (a.topology.quads != b.topology.quads || a.topology.triangles != b.topology.triangles) return "connectivity";
  if (a.topology.quad_patch != b.topology.quad_patch) return "connectivity.quad_patch";
  if (!same(a.mean, b.mean)) return "mean";
  if (!same(a.modes, b.modes)) return "modes";
  if (!same(a.singular_values, b.singular_values)) return "singular_values";
  if (!same(a.training.points, b.training.points)) return "training points";
  if (!same(a.coefficients, b.coefficients)) return "training coefficients";
  for (size_t k = 0; k < a.interpolants.size() && k < b.interpolants.size(); ++k) {
    if (!same(a.interpolants[k].length_scales, b.interpolants[k].length_scales)) return "an interpolant's length scales";
    if (!same(a.interpolants[k].alpha, b.interpolants[k].alpha)) return "an interpolant's alpha";
  }
  if (a.errors.loo_rms_length != b.errors.loo_rms_length) return "errors.loo_rms_length";
  return "another field";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: rom_same_model A.iqrom B.iqrom TMP_PREFIX\n");
    return 2;
  }
  try {
    Rom a = readRomFile(argv[1]), b = readRomFile(argv[2]);
    a.provenance = b.provenance = Provenance{};
    const std::string pa = std::string(argv[3]) + "_a.iqrom", pb = std::string(argv[3]) + "_b.iqrom";
    writeRomFile(a, pa);
    writeRomFile(b, pb);
    const std::string ba = bytes(pa), bb = bytes(pb);
    if (ba.empty() || ba != bb) {
      std::printf("%s and %s differ (provenance aside): %s\n", argv[1], argv[2], firstDifference(a, b));
      return 1;
    }
    std::printf("%s and %s: the same model (%zu bytes without provenance)\n", argv[1], argv[2], ba.size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rom_same_model: %s\n", e.what());
    return 1;
  }
  return 0;
}
