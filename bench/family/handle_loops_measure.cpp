// Handle loops on real files, timed: `handle_loops_measure REFERENCE [INSTANCE...] [--obj OUT]`
// finds the reference's loops, replays them on each instance, prints kinds, lengths and
// seconds, and with --obj writes the reference's loops as OBJ polylines to look at.
// Exit status 1 with the file named when a step fails.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "decompose/handles/handle_loops.h"
#include "mesh/load_mesh.h"
#include "mesh/mesh_error.h"

namespace {

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bool load(const std::string& path, isoquad::TriMesh& out) {
  isoquad::LoadOptions o;
  o.self_intersections = false;
  try {
    auto m = isoquad::loadMesh(path, o);
    if (!m.mesh) {
      std::fprintf(stderr, "%s: no valid half-edge mesh\n", path.c_str());
      return false;
    }
    out = std::move(*m.mesh);
    return true;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", path.c_str(), e.what());
    return false;
  }
}

void print(const char* what, const std::string& path, const isoquad::HandleLoops& r, double s) {
  std::printf("%s %s: %zu loops in %.3f s\n", what, path.c_str(), r.loops.size(), s);
  for (size_t i = 0; i < r.loops.size(); ++i) {
    const auto& l = r.loops[i];
    std::printf("  loop %zu: %s, %zu edges, length %.4g, centroid (%.4g %.4g %.4g)\n", i,
                isoquad::loopKindName(l.kind), l.vertices.size(), l.length, l.centroid[0], l.centroid[1], l.centroid[2]);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> files;
  std::string obj;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--obj" && i + 1 < argc) obj = argv[++i];
    else files.push_back(a);
  }
  if (files.empty()) {
    std::fprintf(stderr, "usage: handle_loops_measure REFERENCE [INSTANCE...] [--obj OUT]\n");
    return 2;
  }
  isoquad::TriMesh ref;
  if (!load(files[0], ref)) return 1;
  std::printf("%s: %zu vertices, %zu triangles\n", files[0].c_str(), ref.n_vertices(), ref.n_faces());
  auto t0 = std::chrono::steady_clock::now();
  auto r = isoquad::handleLoops(ref);
  if (!r) {
    std::fprintf(stderr, "%s: %s\n", files[0].c_str(), r.error.c_str());
    return 1;
  }
  print("reference", files[0], r.value, seconds(t0));
  if (!obj.empty()) {
    std::ofstream f(obj);
    size_t base = 1;
    for (const auto& l : r.value.loops) {
      for (const auto& p : l.points) f << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
      f << 'l';
      for (size_t k = 0; k <= l.points.size(); ++k) f << ' ' << base + k % l.points.size();
      f << '\n';
      base += l.points.size();
    }
  }
  for (size_t i = 1; i < files.size(); ++i) {
    isoquad::TriMesh m;
    if (!load(files[i], m)) return 1;
    t0 = std::chrono::steady_clock::now();
    auto q = isoquad::replayHandleLoops(m, r.value.loops, files[i]);
    if (!q) {
      std::fprintf(stderr, "%s\n", q.error.c_str());
      return 1;
    }
    print("replay", files[i], q.value, seconds(t0));
  }
  return 0;
}
