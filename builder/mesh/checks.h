#pragma once
// Input checks. Each finding has a stable code, a count and one example location, so the CLI
// can say "file: 3 non-manifold edges, e.g. edge (v12, v40) shared by faces 7, 9, 31".
#include <string>
#include <vector>

#include "mesh/polygon_soup.h"
#include "mesh/tri_mesh.h"

namespace isoquad {

struct CheckIssue {
  std::string code;     // "non_finite", "zero_area", "duplicate_faces", "duplicate_vertices",
                        // "non_manifold_edges", "non_manifold_vertices", "inconsistent_orientation",
                        // "non_orientable", "components", "self_intersections", "non_triangle",
                        // "component_chosen" (a warning: --component kept one of several)
  bool error = true;    // false: reported, but the mesh is still usable
  size_t count = 0;
  std::string example;  // one location, e.g. "face 12 (v3, v4, v5)"
  std::string what;     // one line for people: "3 non-manifold edges"
};

struct CheckReport {
  std::vector<CheckIssue> issues;
  bool orientable = true;
  // True when no issue is an error.
  bool ok() const;
  // True when a half-edge mesh can be built (no non-finite points, no non-manifold or
  // inconsistently oriented faces, no index-degenerate faces).
  bool buildable() const;
  // Returns the issue with `code`, or nullptr.
  const CheckIssue* find(const std::string& code) const;
};

// Returns the findings on a triangle soup (run triangulatePolygons first): non-finite
// coordinates, index-degenerate and zero-area faces, duplicate faces and vertices, non-manifold
// edges and vertices, inconsistent orientation and non-orientability.
CheckReport checkSoup(const PolygonSoup& soup, bool report_duplicate_vertices);

// Adds the findings that need a built mesh: more than one connected component and
// (if `self_intersections`) self-intersections (CGAL PMP).
void checkMesh(const TriMesh& mesh, CheckReport& report, bool self_intersections = true);

// Returns pairs of faces that intersect other than along shared vertices/edges (CGAL PMP
// self_intersections); stops after `limit` pairs (the count is then a lower bound).
std::vector<std::pair<int, int>> selfIntersections(const TriMesh& mesh, size_t limit);

}  // namespace isoquad
