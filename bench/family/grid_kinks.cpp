// grid_kinks QUADS_DIR | QUADS.obj...: grid-line kinks (builder/quads/grid_kink.h) of every quad
// mesh `isoquad build --quads-out` wrote, one line per instance and the range over the family.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "quads/grid_kink.h"
#include "quads/quad_mesh_io.h"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  if (argc < 2) return std::fprintf(stderr, "usage: grid_kinks QUADS_DIR | QUADS.obj...\n"), 2;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    if (fs::is_directory(argv[i])) {
      for (const auto& e : fs::directory_iterator(argv[i]))
        if (e.path().extension() == ".obj") files.push_back(e.path().string());
    } else {
      files.push_back(argv[i]);
    }
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) return std::fprintf(stderr, "grid_kinks: no .obj file in %s\n", argv[1]), 1;
  struct Range {
    double lo = 1e300, hi = -1e300;
    void add(double x) { lo = std::min(lo, x), hi = std::max(hi, x); }
  } p50, p99, mx;
  std::string worst;
  std::printf("instance  measured_vertices  skipped(crease, near_irregular, open_fan)  p50  p99  max  (deg)  max_at_vertex\n");
  for (const std::string& f : files) {
    try {
      isoquad::GridKinks k = isoquad::gridKinks(isoquad::readQuadMesh(f));
      std::printf("%s  %zu  (%zu, %zu, %zu)  %.2f  %.2f  %.2f  v%u\n", fs::path(f).stem().c_str(), k.vertices.size(),
                  k.skipped_crease, k.skipped_irregular, k.skipped_open_fan, k.p50, k.p99, k.max, k.max_vertex);
      if (k.max > mx.hi) worst = fs::path(f).stem().string();
      p50.add(k.p50), p99.add(k.p99), mx.add(k.max);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "grid_kinks: %s\n", e.what());
      return 1;
    }
  }
  std::printf("family (%zu instances): p50 %.2f-%.2f  p99 %.2f-%.2f  max %.2f-%.2f deg (worst %s)\n", files.size(),
              p50.lo, p50.hi, p99.lo, p99.hi, mx.lo, mx.hi, worst.c_str());
  return 0;
}
