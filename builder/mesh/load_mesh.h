#pragma once
// One input mesh, read, checked, optionally repaired and built: what `isoquad inspect` and
// family loading need per file. Unreadable files throw MeshError; defects are CheckIssues.
#include <optional>
#include <string>

#include "mesh/checks.h"
#include "mesh/components.h"
#include "mesh/read_mesh.h"
#include "mesh/tri_mesh.h"

namespace isoquad {

struct LoadOptions {
  ReadOptions read;
  bool repair = false;               // merge duplicate vertices, drop repeated/degenerate faces, orient
  bool strict = false;               // refuse non-triangle faces instead of triangulating them
  bool self_intersections = true;    // the CGAL check (the costliest one)
  ComponentChoice component;         // keep one component of several (else they are refused)
};

struct RepairLog {
  size_t merged_vertices = 0, degenerate_faces = 0, duplicate_faces = 0, flipped_faces = 0;
  // Returns one line per change made ("merged 12 duplicate vertices"); empty if none.
  std::vector<std::string> lines() const;
};

struct LoadedMesh {
  std::string path;
  ReadReport read;
  size_t triangulated_polygons = 0;  // polygons with > 3 corners split into triangles
  CheckReport checks;
  RepairLog repairs;
  std::optional<TriMesh> mesh;       // absent when the defects leave no valid half-edge mesh
};

// Returns `path` read, checked and (if asked) repaired; throws MeshError if unreadable.
LoadedMesh loadMesh(const std::string& path, const LoadOptions& options);

}  // namespace isoquad
