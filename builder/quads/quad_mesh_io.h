#pragma once
// Quad mesh files: OBJ and PLY (ascii, binary little/big endian). Quads stay quads and the
// vertex order of the file is kept: in an isotopological family vertex i is meaningful.
#include <string>

#include "quads/quad_mesh.h"

namespace isoquad {

// Returns the mesh stored in `path` (.obj or .ply, by extension); throws std::runtime_error
// naming the file, and the line or element, when the file is missing or malformed.
QuadMesh readQuadMesh(const std::string& path);

// Writes `mesh` to `path` (.obj, or ascii .ply) with round-trip exact coordinates (an OBJ
// also keeps quad_patch, as groups "g patch_<id>" that readQuadMesh reads back); throws
// std::runtime_error when the file cannot be written.
void writeQuadMesh(const std::string& path, const QuadMesh& mesh);

}  // namespace isoquad
