#pragma once
// Everything `isoquad inspect` reports about one file, computed in one pass; the mesh itself
// is not kept (families are processed instance by instance).
#include <string>

#include <nlohmann/json.hpp>

#include "mesh/curvature.h"
#include "mesh/feature_decision.h"
#include "mesh/load_mesh.h"
#include "mesh/sharp_features.h"
#include "mesh/topology.h"

namespace isoquad {

struct InspectOptions {
  LoadOptions load;
  FeatureOptions features;
  bool curvature = true;
  std::string repaired_out;  // with load.repair: write the repaired mesh here (format by extension)
};

struct MeshSummary {
  std::string path;
  ReadReport read;
  size_t triangulated_polygons = 0;
  CheckReport checks;
  RepairLog repairs;
  bool analysed = false;       // topology/features/curvature computed (a mesh could be built)
  Topology topology;
  FeatureGraph features;       // curves keep their lengths, not their vertex lists
  size_t brep_feature_edges = 0;  // CAD input: B-Rep edges chosen as features
  // This mesh's candidate curves and decisions: the reference of a family (feature_decision.h).
  std::shared_ptr<const FeatureReference> feature_reference;
  CurvatureSummary curvature;
  double seconds = 0;
  // True when no check found an error.
  bool ok() const { return checks.ok(); }
};

// Returns the summary of `path`; throws MeshError if the file is unreadable, or the repaired
// mesh cannot be written.
MeshSummary inspectMesh(const std::string& path, const InspectOptions& options);

// Returns the summary as the JSON object documented in docs/inspect.md.
nlohmann::json toJson(const MeshSummary& s);

}  // namespace isoquad
