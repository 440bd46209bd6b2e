#pragma once
// Temporarily closing a boundary loop (the paper's "after filling the cutting hole"): a
// centre vertex at the loop's centroid and a fan of triangles. The added elements are the
// last ones in the mesh, so removing them leaves every other handle unchanged.
#include <vector>

#include "mesh/tri_mesh.h"
#include "surface/result.h"

namespace isoquad {

struct HoleFill {
  OpenMesh::VertexHandle centre;
  std::vector<OpenMesh::FaceHandle> faces;
  std::vector<int> loop;  // the filled boundary loop's vertices
};

// Returns the fill of the boundary loop through boundary halfedge h; error if h is not a boundary halfedge.
Result<HoleFill> fill_hole(TriMesh& mesh, OpenMesh::HalfedgeHandle h);
// Returns true after removing a fill made by fill_hole (and compacting the mesh); false if it no longer matches.
bool remove_fill(TriMesh& mesh, const HoleFill& fill);

}  // namespace isoquad
