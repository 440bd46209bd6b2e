#pragma once
// What the report shows, gathered from a build's outputs: the quads folder (manifest.json,
// params.csv, the quad OBJs, layout.json, build_report.json) and, when given, the ROM file
// and a held-out table to validate it on. Element quality is measured again from the OBJs
// (the per-quad values feed the histograms); distances and times come from build_report.json.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "layout/quad_layout.h"
#include "quads/quad_mesh.h"
#include "quads/quality.h"
#include "rom/rom.h"
#include "rom/validation.h"

namespace isoquad::report {

struct InstanceRow {
  std::string obj;                 // the quad file, as params.csv of the folder names it
  std::string source;              // the input mesh as the build's table wrote it ("" unknown)
  std::vector<double> params;
  ElementQuality quality;
  size_t vertices = 0, irregular = 0;
  double distance_max = NAN, distance_mean = NAN;  // relative to the input's bbox diagonal
  double seconds = NAN;            // meshing time
  double loo_rms = NAN, loo_max = NAN;             // leave-one-out vertex error, length units
};

struct ReportData {
  std::string folder, family;      // the quads folder; the family's name (source table's folder)
  std::vector<std::string> parameter_names;
  std::vector<InstanceRow> rows;
  std::vector<std::string> failed; // instances the build could not mesh, with why
  nlohmann::json build;            // build_report.json, or null for a folder without it
  QuadLayout layout;
  size_t reference = 0, worst = 0; // rows: the design centre; the lowest minimum scaled Jacobian
  QuadMesh reference_mesh, worst_mesh;
  std::vector<double> sj, angle_dev;  // every quad of every instance; every quad corner
  std::vector<double> reference_sj, worst_sj;  // per quad of the reference, of the worst instance
  std::optional<rom::Rom> rom;
  std::string rom_path;
  std::optional<rom::ValidationResult> validation;
  std::string validation_path;
};

struct ReportInputs {
  std::string quads_dir;        // a build's --quads-out folder
  std::string rom;              // optional ROM file of that folder's params.csv
  std::string validate;         // optional params.csv of held-out quad meshes
  // Per-instance leave-one-out errors when the caller has them (isoquad build keeps them in
  // memory); else they are left unknown.
  std::vector<double> loo_rms, loo_max;
};

// Returns the report's data; throws InputError naming the folder or file and what is wrong:
// no such folder, not a build's quads folder (no manifest.json), a table or quad file that
// cannot be read, a layout.json that is not a layout, a ROM that is not this family's.
ReportData gatherReportData(const ReportInputs& inputs);

}  // namespace isoquad::report
