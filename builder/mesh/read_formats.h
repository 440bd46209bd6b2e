#pragma once
// Internal to builder/mesh: one reader per file family, each filling a soup as stored in the
// file (no merging) and throwing MeshError on bad input.
#include <string>

#include "mesh/cad/read_cad.h"
#include "mesh/polygon_soup.h"

namespace isoquad::detail {

// STL, ASCII or binary (detected from the size and the first bytes); sets `format`.
PolygonSoup readStl(const std::string& path, std::string& format);
// ASCII OFF (own parser; binary OFF is refused).
PolygonSoup readOff(const std::string& path);
// OBJ and PLY through OpenMesh's parsers, recording faces without building connectivity.
PolygonSoup readWithOpenMesh(const std::string& path, const std::string& ext);
// glTF / GLB through tinygltf: every triangle primitive of every mesh, node transforms applied.
PolygonSoup readGltf(const std::string& path, bool binary);

// STEP / IGES / BREP through mesh/cad: the welded triangulation with its B-Rep tags (soup.brep).
PolygonSoup readCadSoup(const std::string& path, const cad::CadOptions& options, cad::CadSummary& summary);

// Returns the size of the file in bytes; throws MeshError if it cannot be opened.
size_t fileSize(const std::string& path);

}  // namespace isoquad::detail
