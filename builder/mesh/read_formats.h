#pragma once
// Internal to builder/mesh: one reader per file family, each filling a soup as stored in the
// file (no merging) and throwing MeshError on bad input.
#include <string>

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

// Returns the size of the file in bytes; throws MeshError if it cannot be opened.
size_t fileSize(const std::string& path);

}  // namespace isoquad::detail
