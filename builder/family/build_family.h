#pragma once
// A whole family to quads: the table and every mesh checked first (family_check.h), the layout
// chosen once on the design centre (the params.csv row nearest the centre of the parameter
// box), then every instance meshed in parallel threads replaying it, each written as
// <mesh stem>.obj next to the family's layout.json, params.csv and manifest.json; the folder
// is replaced as a unit (quads_folder.h).
#include <optional>
#include <string>
#include <vector>

#include "family/build_instance.h"
#include "util/params_csv.h"
#include "util/progress.h"

namespace isoquad {

struct BuildOptions {
  LayoutRequest layout;
  int threads = 0;         // 0: hardware threads
  std::string quads_out;   // folder for the OBJs and layout.json (created)
  bool distance = true;    // two-sided distance per instance
  ReadOptions read;        // how the meshes are read (CAD triangulation and unit)
};

struct InstanceOutcome {
  std::string mesh;        // as written in params.csv
  std::string obj;         // written quad mesh ("" on failure)
  std::string error;       // why this instance failed ("" if it did not)
  InstanceQuads quads;     // valid when error is empty
};

// How long a stage of the build took (wall clock), for the build report.
struct StageTime {
  std::string stage;  // "inputs", "layout", "mesh", ...
  double seconds = 0;
};

struct FamilyBuild {
  FamilyTable table;
  size_t reference = 0;               // row index of the design centre
  FamilyLayout layout;
  std::vector<std::string> regions;   // the reference's feature regions
  std::vector<InstanceOutcome> instances;
  std::optional<std::string> connectivity;  // first connectivity difference, if any
  std::string unit;                   // CAD input: the length unit of the coordinates ("" for meshes)
  std::vector<StageTime> stages;      // in order
  int threads = 1;                    // instances meshed in parallel
  // Returns true when every instance was meshed and the connectivity is identical.
  bool ok() const;
};

// Returns the index of the row nearest the centre of the parameter box (ranges normalised).
size_t designCentre(const FamilyTable& table);
// Returns the family meshed; throws InputError listing every problem of the first pass,
// MeshError / LayoutError when the reference itself fails, Interrupted (util/interrupt.h) when
// SIGINT/SIGTERM stopped it (the quads folder is then as before). Per-instance failures are
// recorded in the outcome and in manifest.json, named. The folder also gets build_report.json
// (family/build_report.h): every instance's quality report, the stage times and peak memory.
FamilyBuild buildFamilyQuads(const std::string& params_csv, const BuildOptions& options, Progress& progress);
// Returns DIR/<mesh stem>.obj: where `isoquad build` and `isoquad plan` put an instance's quads.
std::string quadsPath(const std::string& dir, const FamilyInstance& instance);
// Writes DIR/params.csv, the table `isoquad rom` reads: the file name of objs[i] (rows with
// an empty entry skipped) and row i's parameter values, round-trip exact (%.17g).
void writeQuadsTable(const FamilyTable& table, const std::vector<std::string>& objs, const std::string& dir);
// Returns the file stem of a path ("a/b/part_003.stl" -> "part_003").
std::string meshStem(const std::string& path);

}  // namespace isoquad
