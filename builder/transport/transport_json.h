#pragma once
// What layout.json keeps for the transport: the reference mesh (points and faces) and the
// reference's layout curves, so that any later `isoquad mesh` rebuilds the transport's
// reference side from the layout file alone. Surface points are written by the vertices they
// lie between (not by edge or face indices), so they survive the mesh being rebuilt.
#include <nlohmann/json_fwd.hpp>

#include "decompose/decompose.h"
#include "mesh/tri_mesh.h"

namespace isoquad {

// Returns {"points": [x y z ...], "faces": [a b c ...]}.
nlohmann::json meshToJson(const TriMesh& mesh);
// Returns the mesh; error naming `where` and what is wrong.
Result<TriMesh> meshFromJson(const nlohmann::json& j, const std::string& where);
// Returns the curves' nodes, arcs and closed sharp curves (not the record or region names).
nlohmann::json curvesToJson(const TriMesh& mesh, const LayoutCurves& curves);
// Returns the curves on `mesh` (the record left empty); error naming `where`.
Result<LayoutCurves> curvesFromJson(const TriMesh& mesh, const nlohmann::json& j, const std::string& where);

}  // namespace isoquad
