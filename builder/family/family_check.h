#pragma once
// Loading a family: every instance is inspected (one at a time: only summaries are kept) and
// compared with the first readable instance (the reference) on topology and on the structure
// of the sharp-feature graph, its sharpness decided against the reference's (curves within
// the hysteresis band follow the reference, feature_decision.h). Each instance that differs is
// named with what differs.
// checkFamilyInputs is the cheap first pass a build runs before meshing: the table itself
// (parameters, names) and every mesh's polygon counts and topology, all problems at once.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "util/params_csv.h"
#include "mesh/inspect_mesh.h"
#include "util/progress.h"

namespace isoquad {

// What must agree across a family (topology and feature-graph structure).
struct FamilySignature {
  int components = 0;
  long euler = 0, genus = 0;
  size_t boundaries = 0, corners = 0, curves = 0, closed_curves = 0;
  std::map<int, size_t> corner_degrees;
  // CAD input: the B-Rep's structure (all zero for mesh files), and its edges chosen as features.
  size_t brep_faces = 0, brep_edges = 0, brep_vertices = 0, brep_feature_edges = 0;
};

struct InstanceReport {
  FamilyInstance instance;
  std::string error;                 // unreadable file (MeshError text); empty if read
  MeshSummary summary;
  std::vector<std::string> differences;  // vs the reference; empty if it matches
  // True when read, free of check errors and matching the reference.
  bool ok() const { return error.empty() && summary.ok() && summary.analysed && differences.empty(); }
};

struct FamilyReport {
  FamilyTable table;
  int reference = -1;  // index of the reference instance (first analysed one)
  std::vector<InstanceReport> instances;
  std::vector<std::string> table_problems;  // the table's own (checkFamilyInputs without files)
  // True when every instance is ok() and the table has no problem.
  bool consistent() const;
};

// Returns the signature of an analysed mesh summary.
FamilySignature signatureOf(const MeshSummary& s);
// Returns one line per field where `other` differs from `ref` ("genus 2, reference has 1").
std::vector<std::string> signatureDifferences(const FamilySignature& ref, const FamilySignature& other);
// Returns the family report; throws MeshError for a bad CSV (per-instance problems are in it).
FamilyReport checkFamily(const std::string& csv_path, const InspectOptions& options, Progress& progress);
// Returns the report as the JSON object documented in docs/inspect.md.
nlohmann::json toJson(const FamilyReport& r);

// The first pass over a family table, before any layout or meshing (`isoquad build`, `rom`).
struct InputCheckOptions {
  bool parameters = true;    // constant parameter columns, repeated parameter points
  bool output_stems = true;  // two meshes that would write the same <stem>.obj
  bool files = true;         // every mesh file exists and can be opened
  bool read_meshes = true;   // with files: read every mesh's polygons (readers' errors, counts, topology vs the first;
                             // CAD files: B-Rep face/edge/vertex counts and unit vs the first)
  ReadOptions read;          // how meshes are read (CAD triangulation and unit)
  int threads = 1;           // meshes read in parallel
};

// Returns every problem of the table, one line each, naming the row and what is wrong
// ("line 5 (b/part.stl): writes part.obj, as does line 3 (a/part.stl)"); empty when none.
// The same mesh file twice is always checked.
std::vector<std::string> checkFamilyInputs(const FamilyTable& t, const InputCheckOptions& options, Progress& progress);
// Throws InputError naming the table with every problem of checkFamilyInputs, if any.
void requireFamilyInputs(const FamilyTable& t, const InputCheckOptions& options, Progress& progress);
// Throws InputError naming `csv` with one line per problem, if any.
void throwInputProblems(const std::string& csv, const std::vector<std::string>& problems);

}  // namespace isoquad
