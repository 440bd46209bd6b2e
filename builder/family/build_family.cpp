// Family meshing: the reference layout, then a pool of threads replaying it.
#include "family/build_family.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <thread>

#include "family/build_report.h"
#include "family/family_check.h"
#include "family/quads_folder.h"
#include "mesh/brep_tags.h"
#include "quads/family_checks.h"
#include "quads/quad_mesh_io.h"
#include "util/atomic_file.h"
#include "util/interrupt.h"
#include "util/parameter_header.h"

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

// Failed instances are not rows of the table; manifest.json names them and `isoquad rom`
// refuses the table.
void writeQuadsTable(const FamilyTable& table, const std::vector<std::string>& objs, const std::string& dir) {
  const std::string path = (std::filesystem::path(dir) / "params.csv").string();
  AtomicFile file(path);
  std::ofstream out(file.temp());
  out << "mesh";
  for (size_t k = 0; k < table.parameter_names.size(); ++k)
    out << ',' << parameterHeader(table.parameter_names[k], k < table.parameter_units.size() ? table.parameter_units[k] : "");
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
  out.close();
  if (!out) throw std::runtime_error(path + ": cannot write");
  file.commit();
}

static std::string leftNote(const std::string& dir, bool existed) {
  return dir + (existed ? " is left as it was (the earlier build's folder)" : " was not created") +
         ", the unfinished new folder was removed";
}

FamilyBuild buildFamilyQuads(const std::string& params_csv, const BuildOptions& options, Progress& progress) {
  FamilyBuild b;
  auto clock = std::chrono::steady_clock::now();
  auto stageDone = [&](const char* stage) {
    const auto now = std::chrono::steady_clock::now();
    b.stages.push_back({stage, std::chrono::duration<double>(now - clock).count()});
    clock = now;
  };
  b.table = readParamsCsv(params_csv);
  int threads = options.threads > 0 ? options.threads : int(std::max(1u, std::thread::hardware_concurrency()));
  threads = int(std::min<size_t>(size_t(threads), b.table.instances.size()));
  b.threads = threads;
  InputCheckOptions checks;
  checks.threads = threads;
  checks.read = options.read;
  requireFamilyInputs(b.table, checks, progress);  // every table and file problem, before any meshing
  if (interruptRequested())
    throw Interrupted("interrupted (" + signalName(interruptSignal()) + ") during the input checks; nothing written");
  stageDone("inputs");
  b.reference = designCentre(b.table);
  const bool existed = std::filesystem::exists(options.quads_out);
  QuadsFolderWriter folder(options.quads_out);
  auto stopped = [&](const std::string& when) {
    return Interrupted("interrupted (" + signalName(interruptSignal()) + ") " + when + "; " +
                       leftNote(options.quads_out, existed));
  };
  const std::filesystem::path stage(folder.staging());
  const FamilyInstance& ref = b.table.instances[b.reference];
  progress.report("layout", 0, 0, ref.mesh_cell + " (design centre)");
  {
    TriMesh mesh = readInstanceMesh(ref.mesh, options.layout.component, options.read);
    if (const BrepTags* brep = brepTags(mesh)) b.unit = brep->summary.unit;
    b.layout = layoutReference(mesh, options.layout, ref.mesh_cell, &b.regions);
  }
  try {
    saveFamilyLayout(b.layout, (stage / "layout.json").string());
  } catch (const Interrupted&) {
    throw stopped("after the layout");
  }
  progress.done("layout", std::to_string(b.layout.layout.patches.size()) + " patches");
  stageDone("layout");
  if (interruptRequested()) throw stopped("after the layout");

  const size_t n = b.table.instances.size();
  b.instances.resize(n);
  std::atomic<size_t> next{0}, finished{0};
  auto work = [&]() {
    for (size_t i; !interruptRequested() && (i = next++) < n;) {
      const FamilyInstance& in = b.table.instances[i];
      InstanceOutcome& o = b.instances[i];
      o.mesh = in.mesh_cell;
      try {
        TriMesh mesh = readInstanceMesh(in.mesh, b.layout.component, options.read);
        o.quads = meshInstance(mesh, b.layout, in.mesh_cell, options.distance);
        o.obj = quadsPath(stage.string(), in);
        writeQuadMesh(o.obj, o.quads.quads);
      } catch (const Interrupted&) {
        o.error = "interrupted";
      } catch (const std::exception& e) {
        o.error = e.what();
        o.obj.clear();
      }
      progress.report("mesh", ++finished, n, in.mesh_cell);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (interruptRequested())
    throw stopped("while meshing, " + std::to_string(finished.load()) + " of " + std::to_string(n) + " instances done");
  progress.done("mesh", std::to_string(n) + " instances");
  stageDone("mesh");

  std::vector<const QuadMesh*> meshes;
  std::vector<std::string> names;
  for (auto& o : b.instances)
    if (o.error.empty()) meshes.push_back(&o.quads.quads), names.push_back(o.mesh);
  if (meshes.size() > 1) b.connectivity = firstConnectivityDifference(meshes, names);

  QuadsManifest manifest;
  manifest.source = params_csv;
  manifest.connectivity = b.connectivity;
  for (size_t i = 0; i < n; ++i)
    if (!b.instances[i].error.empty())
      manifest.failed.push_back({b.table.instances[i].row, b.table.instances[i].mesh_cell, b.instances[i].error});
  try {
    std::vector<std::string> objs;
    for (const auto& o : b.instances) objs.push_back(o.error.empty() ? o.obj : "");
    writeQuadsTable(b.table, objs, stage.string());
    const std::string report = buildReportJson(b, params_csv).dump(1);
    writeFileAtomically((stage / kBuildReportFile).string(), report.data(), report.size());
    folder.commit(std::move(manifest));
  } catch (const Interrupted&) {
    throw stopped("while writing the folder's table and manifest");
  }
  for (auto& o : b.instances)
    if (!o.obj.empty()) o.obj = (std::filesystem::path(folder.dir()) / std::filesystem::path(o.obj).filename()).string();
  return b;
}

}  // namespace isoquad
