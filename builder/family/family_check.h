#pragma once
// Loading a family: every instance is inspected (one at a time: only summaries are kept) and
// compared with the first readable instance (the reference) on topology and on the structure
// of the sharp-feature graph. Each instance that differs is named with what differs.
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
  // True when every instance is ok().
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

}  // namespace isoquad
