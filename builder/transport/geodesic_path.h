#pragma once
// Internal to the transport: the exact geodesic between two vertices of a triangle mesh
// (CGAL's Surface_mesh_shortest_path, Mitchell-Mount-Papadimitriou), as a surface curve. Cut
// paths along mesh edges zig-zag, differently on every triangulation; a geodesic does not, so
// the reference's and an instance's cuts correspond point by point.
#include <vector>

#include "mesh/tri_mesh.h"
#include "surface/surface_point.h"

namespace isoquad::transport {

// Returns the geodesic on `mesh` from vertex a to vertex b (a and b included, crossings as
// edge points, passes through vertices as vertices), sought within a few face rings of
// `near_path` (vertices, e.g. the shortest edge path; empty: the whole mesh); empty when there
// is none.
SurfaceCurve geodesicPath(const TriMesh& mesh, int a, int b, const std::vector<int>& near_path);

}  // namespace isoquad::transport
