#include "surface/hole_fill.h"

#include <string>

namespace isoquad {

using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;

Result<HoleFill> fill_hole(TriMesh& mesh, HalfedgeHandle h) {
  using R = Result<HoleFill>;
  if (!h.is_valid() || h.idx() >= int(mesh.n_halfedges()) || !mesh.is_boundary(h))
    return R::failure("halfedge " + std::to_string(h.idx()) + " is not a boundary halfedge");
  HoleFill fill;
  std::vector<HalfedgeHandle> loop;
  HalfedgeHandle c = h;
  do {
    loop.push_back(c);
    fill.loop.push_back(mesh.from_vertex_handle(c).idx());
    c = mesh.next_halfedge_handle(c);
  } while (c != h && loop.size() <= mesh.n_halfedges());
  if (loop.size() < 3) return R::failure("boundary loop has fewer than 3 edges");
  Vec3 centroid(0, 0, 0);
  double total = 0.0;
  // Length-weighted, so dense stretches of the loop do not pull the centre towards them.
  for (HalfedgeHandle b : loop) {
    Vec3 a = mesh.point(mesh.from_vertex_handle(b)), e = mesh.point(mesh.to_vertex_handle(b));
    double l = (e - a).norm();
    centroid += l * 0.5 * (a + e);
    total += l;
  }
  if (!(total > 0.0)) return R::failure("boundary loop has zero length");
  fill.centre = mesh.add_vertex(centroid / total);
  // Each fan face takes the boundary halfedge itself, so it continues the mesh's orientation.
  for (HalfedgeHandle b : loop) {
    FaceHandle f = mesh.add_face(mesh.from_vertex_handle(b), mesh.to_vertex_handle(b), fill.centre);
    if (!f.is_valid()) {
      remove_fill(mesh, fill);
      return R::failure("could not fill the boundary loop (non-manifold vertex on it)");
    }
    fill.faces.push_back(f);
  }
  return R::success(std::move(fill));
}

bool remove_fill(TriMesh& mesh, const HoleFill& fill) {
  if (!fill.centre.is_valid() || fill.centre.idx() != int(mesh.n_vertices()) - 1) return false;
  for (FaceHandle f : fill.faces) mesh.delete_face(f, false);
  mesh.delete_vertex(fill.centre, false);
  mesh.garbage_collection();
  return true;
}

}  // namespace isoquad
