#pragma once
// Helpers shared by the decompose layout tests.
#include <string>

#include "family/build_instance.h"

namespace isoquad::test {

// Returns a layout request with the given target edge length.
inline LayoutRequest coarse(double edge) {
  LayoutRequest r;
  r.edge_length = edge;
  return r;
}

// Returns the LayoutError meshing `m` with `f` throws ("" when it does not throw).
inline std::string replayError(TriMesh& m, const FamilyLayout& f, const std::string& name) {
  try {
    meshInstance(m, f, name, false);
  } catch (const LayoutError& e) {
    return e.what();
  }
  return "";
}

}  // namespace isoquad::test
