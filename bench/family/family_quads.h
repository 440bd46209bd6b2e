#pragma once
// Shared by the family measuring tools (family_drift, affine_drift): the quad meshes that
// `isoquad build --quads-out DIR` writes, one DIR/<mesh stem>.obj per instance, and the
// family's reference instance recorded in DIR/layout.json.
#include <fstream>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "family/build_family.h"
#include "quads/quad_mesh_io.h"

namespace isoquad::bench {

// Returns the JSON document in `path`; throws std::runtime_error naming the file.
inline nlohmann::json readJsonFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": not valid JSON: " + e.what());
  }
}

// Returns the quad mesh of instance `mesh` (a params.csv mesh cell, any folder and extension).
inline QuadMesh readInstanceQuads(const std::string& quads_dir, const std::string& mesh) {
  return readQuadMesh(quads_dir + "/" + meshStem(mesh) + ".obj");
}

// Returns the stem of the reference instance in QUADS_DIR/layout.json, "" when the file or
// the field is missing.
inline std::string layoutReferenceStem(const std::string& quads_dir) {
  std::ifstream in(quads_dir + "/layout.json");
  if (!in) return "";
  nlohmann::json doc = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!doc.is_object() || !doc.contains("family") || !doc["family"].is_object() ||
      !doc["family"].contains("reference") || !doc["family"]["reference"].is_string())
    return "";
  return meshStem(doc["family"]["reference"].get<std::string>());
}

}  // namespace isoquad::bench
