// Family meshing: the reference layout, then a pool of threads replaying it.
#include "family/build_family.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <thread>

#include "quads/family_checks.h"
#include "quads/quad_mesh_io.h"

namespace isoquad {

bool FamilyBuild::ok() const {
  for (auto& i : instances)
    if (!i.error.empty()) return false;
  return !connectivity;
}

std::string meshStem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

size_t designCentre(const FamilyTable& t) {
  const size_t d = t.parameter_names.size();
  std::vector<double> lo(d, std::numeric_limits<double>::max()), hi(d, -std::numeric_limits<double>::max());
  for (auto& in : t.instances)
    for (size_t k = 0; k < d; ++k) lo[k] = std::min(lo[k], in.params[k]), hi[k] = std::max(hi[k], in.params[k]);
  size_t best = 0;
  double best_d = std::numeric_limits<double>::max();
  for (size_t i = 0; i < t.instances.size(); ++i) {
    double s = 0;
    for (size_t k = 0; k < d; ++k) {
      if (!(hi[k] > lo[k])) continue;
      double x = (t.instances[i].params[k] - lo[k]) / (hi[k] - lo[k]) - 0.5;
      s += x * x;
    }
    if (s < best_d - 1e-12) best_d = s, best = i;  // first row wins ties
  }
  return best;
}

std::string quadsPath(const std::string& dir, const FamilyInstance& in) {
  return (std::filesystem::path(dir) / (meshStem(in.mesh) + ".obj")).string();
}

void writeQuadsTable(const FamilyTable& table, const std::vector<std::string>& objs, const std::string& dir) {
  const std::string path = (std::filesystem::path(dir) / "params.csv").string();
  std::ofstream out(path);
  out << "mesh";
  for (const auto& name : table.parameter_names) out << ',' << name;
  out << '\n';
  char number[32];
  for (size_t i = 0; i < table.instances.size(); ++i) {
    if (objs[i].empty()) continue;
    out << std::filesystem::path(objs[i]).filename().string();
    for (double v : table.instances[i].params) {
      std::snprintf(number, sizeof number, "%.17g", v);
      out << ',' << number;
    }
    out << '\n';
  }
  if (!out) throw std::runtime_error(path + ": cannot write");
}

FamilyBuild buildFamilyQuads(const std::string& params_csv, const BuildOptions& options, Progress& progress) {
  FamilyBuild b;
  b.table = readParamsCsv(params_csv);
  b.reference = designCentre(b.table);
  std::filesystem::create_directories(options.quads_out);
  const FamilyInstance& ref = b.table.instances[b.reference];
  progress.report("layout", 0, 0, ref.mesh_cell + " (design centre)");
  {
    TriMesh mesh = readInstanceMesh(ref.mesh);
    b.layout = layoutReference(mesh, options.layout, ref.mesh_cell, &b.regions);
  }
  saveFamilyLayout(b.layout, (std::filesystem::path(options.quads_out) / "layout.json").string());
  progress.done("layout", std::to_string(b.layout.layout.patches.size()) + " patches");

  const size_t n = b.table.instances.size();
  b.instances.resize(n);
  std::atomic<size_t> next{0}, finished{0};
  auto work = [&]() {
    for (size_t i; (i = next++) < n;) {
      const FamilyInstance& in = b.table.instances[i];
      InstanceOutcome& o = b.instances[i];
      o.mesh = in.mesh_cell;
      try {
        TriMesh mesh = readInstanceMesh(in.mesh);
        o.quads = meshInstance(mesh, b.layout, in.mesh_cell, options.distance);
        o.obj = quadsPath(options.quads_out, in);
        writeQuadMesh(o.obj, o.quads.quads);
      } catch (const std::exception& e) {
        o.error = e.what();
        o.obj.clear();
      }
      progress.report("mesh", ++finished, n, in.mesh_cell);
    }
  };
  int threads = options.threads > 0 ? options.threads : int(std::max(1u, std::thread::hardware_concurrency()));
  threads = int(std::min<size_t>(size_t(threads), n));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  progress.done("mesh", std::to_string(n) + " instances");
  std::vector<std::string> objs;
  for (const auto& o : b.instances) objs.push_back(o.error.empty() ? o.obj : "");
  writeQuadsTable(b.table, objs, options.quads_out);

  std::vector<const QuadMesh*> meshes;
  std::vector<std::string> names;
  for (auto& o : b.instances)
    if (o.error.empty()) meshes.push_back(&o.quads.quads), names.push_back(o.mesh);
  if (meshes.size() > 1) b.connectivity = firstConnectivityDifference(meshes, names);
  return b;
}

}  // namespace isoquad
