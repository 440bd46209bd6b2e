#include "report/report_data.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "family/build_family.h"
#include "family/build_report.h"
#include "family/quads_folder.h"
#include "layout/layout_json.h"
#include "quads/quad_mesh_io.h"
#include "rom/param_table.h"
#include "rom/rom_file.h"
#include "util/input_error.h"
#include "util/params_csv.h"

namespace isoquad::report {
namespace fs = std::filesystem;
namespace {

std::array<Vec3, 4> quadCorners(const QuadMesh& m, const std::array<uint32_t, 4>& q) {
  std::array<Vec3, 4> c;
  for (int k = 0; k < 4; ++k) c[k] = Vec3(m.positions[q[k]][0], m.positions[q[k]][1], m.positions[q[k]][2]);
  return c;
}

nlohmann::json readBuildReport(const fs::path& path) {
  if (!fs::exists(path)) return nullptr;  // a folder of `isoquad plan` jobs, or of an older build
  std::ifstream in(path);
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("format", "") != "isoquad-build-report")
    throw InputError(path.string(), "not an isoquad build report (expected JSON with \"format\": \"isoquad-build-report\")");
  return j;
}

double number(const nlohmann::json& j, const char* key) {
  auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : NAN;
}

}  // namespace

ReportData gatherReportData(const ReportInputs& in) {
  ReportData d;
  d.folder = in.quads_dir;
  const fs::path dir(in.quads_dir);
  if (!fs::exists(dir)) throw InputError(in.quads_dir, "no such folder");
  if (!fs::is_directory(dir)) throw InputError(in.quads_dir, "not a folder (give the --quads-out folder of a build)");
  const auto manifest = readQuadsManifest(in.quads_dir);
  if (!manifest)
    throw InputError(in.quads_dir, "not a quads folder of an isoquad build (no manifest.json; give the --quads-out folder)");
  const FamilyTable table = readParamsCsv((dir / manifest->table).string());
  if (auto problems = checkQuadsTable(table, *manifest, true); !problems.empty()) {
    std::string all;
    for (const auto& p : problems) all += "\n  " + p;
    throw InputError(table.csv_path, "does not match the folder's manifest.json:" + all);
  }
  for (const auto& f : manifest->failed) d.failed.push_back(f.mesh + ": " + f.error);
  d.parameter_names = table.parameter_names;
  d.family = fs::path(manifest->source).parent_path().filename().string();
  d.build = readBuildReport(dir / kBuildReportFile);
  d.layout = loadLayoutJson((dir / "layout.json").string());

  // The build's figures per instance, keyed by the quad file they wrote.
  std::map<std::string, const nlohmann::json*> built;
  if (!d.build.is_null() && d.build.contains("instances") && d.build["instances"].is_array())
    for (const auto& j : d.build["instances"])
      if (j.is_object() && j.contains("mesh") && !j.contains("error"))
        built[meshStem(j["mesh"].get<std::string>()) + ".obj"] = &j;
  std::string reference_obj;
  if (!d.build.is_null() && d.build.contains("reference") && d.build["reference"].is_string())
    reference_obj = meshStem(d.build["reference"].get<std::string>()) + ".obj";
  d.reference = designCentre(table);  // what the build chose, unless its report says otherwise
  for (size_t i = 0; i < table.instances.size(); ++i)
    if (fs::path(table.instances[i].mesh_cell).filename().string() == reference_obj) d.reference = i;

  const std::vector<uint32_t> corners = layoutBoundaryCorners(d.layout);
  double worst_sj = INFINITY;
  for (size_t i = 0; i < table.instances.size(); ++i) {
    const FamilyInstance& fi = table.instances[i];
    InstanceRow r;
    r.obj = fi.mesh_cell;
    r.params = fi.params;
    QuadMesh mesh = readQuadMesh(fi.mesh);
    if (i > 0 && (mesh.positions.size() != d.rows[0].vertices || mesh.quads.size() != d.rows[0].quality.quads))
      throw InputError(fi.mesh, std::to_string(mesh.positions.size()) + " vertices and " + std::to_string(mesh.quads.size()) +
                                    " quads, " + d.rows[0].obj + " has " + std::to_string(d.rows[0].vertices) + " and " +
                                    std::to_string(d.rows[0].quality.quads) + ": not one isotopological family");
    r.vertices = mesh.positions.size();
    r.quality = elementQuality(mesh);
    const IrregularVertices irr = irregularVertices(mesh, corners);
    r.irregular = irr.interior.size() + irr.boundary.size();
    std::vector<double> sj;
    sj.reserve(mesh.quads.size());
    for (const auto& q : mesh.quads) {
      const auto c = quadCorners(mesh, q);
      sj.push_back(quadScaledJacobian(c));
      for (double a : quadCornerAngles(c)) d.angle_dev.push_back(std::abs(a - 90));
    }
    d.sj.insert(d.sj.end(), sj.begin(), sj.end());
    if (auto it = built.find(fs::path(fi.mesh_cell).filename().string()); it != built.end()) {
      const nlohmann::json& j = *it->second;
      r.source = j.value("mesh", "");
      r.distance_max = number(j, "distance_max_rel");
      r.distance_mean = number(j, "distance_mean_rel");
      r.seconds = number(j, "seconds");
    }
    if (r.quality.sj_min < worst_sj) worst_sj = r.quality.sj_min, d.worst = i, d.worst_mesh = mesh, d.worst_sj = sj;
    if (i == d.reference) d.reference_mesh = std::move(mesh), d.reference_sj = std::move(sj);
    d.rows.push_back(std::move(r));
  }
  if (in.loo_rms.size() == d.rows.size() && in.loo_max.size() == d.rows.size())
    for (size_t i = 0; i < d.rows.size(); ++i) d.rows[i].loo_rms = in.loo_rms[i], d.rows[i].loo_max = in.loo_max[i];

  if (!in.rom.empty()) {
    d.rom_path = in.rom;
    rom::Rom model = rom::readRomFile(in.rom);
    const QuadMesh& ref = d.reference_mesh;
    if (model.vertexCount() != ref.positions.size() || model.topology.quads.size() != ref.quads.size())
      throw InputError(in.rom, "has " + std::to_string(model.vertexCount()) + " vertices and " +
                                   std::to_string(model.topology.quads.size()) + " quads, the meshes of " + in.quads_dir +
                                   " have " + std::to_string(ref.positions.size()) + " and " +
                                   std::to_string(ref.quads.size()) + ": not the ROM of this build");
    if (!in.validate.empty()) {
      d.validation_path = in.validate;
      Progress quiet;
      d.validation = rom::validateRom(model, rom::readParamTable(in.validate), quiet);
    }
    d.rom = std::move(model);
  } else if (!in.validate.empty()) {
    throw InputError(in.validate, "a validation table needs the ROM (--rom FILE)");
  }
  return d;
}

}  // namespace isoquad::report
