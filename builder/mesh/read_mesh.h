#pragma once
// Mesh input: STL (ASCII/binary, own reader), OBJ/PLY/OFF (OpenMesh's parsers), glTF/GLB
// (tinygltf), and CAD files (STEP, IGES, BREP: triangulated by mesh/cad, with their B-Rep
// tags). Throws MeshError naming the file for unreadable, truncated or malformed files.
#include <optional>
#include <string>

#include "mesh/cad/read_cad.h"
#include "mesh/polygon_soup.h"

namespace isoquad {

struct ReadOptions {
  // Vertices closer than this are merged after reading (any format); 0: exact positions only
  // (STL and glTF always merge exact duplicates: those formats repeat shared corners).
  // (CAD input is welded exactly along its B-Rep edges and never merged.)
  double merge_tolerance = 0.0;
  cad::CadOptions cad;  // triangulation and unit of CAD input
};

struct ReadReport {
  std::string format;            // "stl-ascii", "stl-binary", "obj", "ply", "off", "gltf", "glb",
                                 // "step", "iges", "brep"
  size_t file_vertices = 0;      // vertices as stored in the file
  size_t merged_vertices = 0;    // removed by merging (exact + tolerance)
  size_t unreferenced_vertices = 0;  // dropped because no face uses them
  std::optional<cad::CadSummary> cad;  // CAD input: the B-Rep's counts, unit, triangulation
};

// Returns the file's polygons; merges vertices as ReadOptions says and fills `report`.
PolygonSoup readMesh(const std::string& path, const ReadOptions& options, ReadReport& report);

// Returns the lower-case extension of `path` without the dot ("" if none).
std::string fileExtension(const std::string& path);

}  // namespace isoquad
