#pragma once
// Internal to builder/mesh/cad, plain C++ (no OpenCASCADE, no CGAL in this header): isotropic
// remeshing of a welded CAD triangulation, graded face by face, its B-Rep edges resampled along
// the exact curves and its B-Rep vertices kept.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "mesh/cad/read_cad.h"

namespace isoquad::cad::detail {

// Returns the point of B-Rep face (or edge) `id` nearest to `p`, on the exact surface (curve).
using Projector = std::function<std::array<double, 3>(int id, const std::array<double, 3>& p)>;

// Remeshes the triangles of every B-Rep face f with size[f] > 0 towards edges of length size[f]
// (CGAL's isotropic remeshing: split, collapse, valence flips, tangential relaxation), the
// largest sizes first, so that a B-Rep edge between two faces ends sampled at the smaller size.
// Moved and new points are put back on their face by `on_face`, new points on a B-Rep edge on it
// by `on_edge`. B-Rep vertices stay; no mesh edge along a B-Rep edge is flipped, so every
// triangle keeps its face and every B-Rep edge stays a chain of mesh edges, re-traced after.
// Updates every field of `out` except summary. Throws MeshError(name) when the triangles do not
// form a manifold surface or an edge cannot be re-traced.
void remeshFaces(const std::string& name, const std::vector<double>& size, const Projector& on_face,
                 const Projector& on_edge, CadMesh& out);

}  // namespace isoquad::cad::detail
