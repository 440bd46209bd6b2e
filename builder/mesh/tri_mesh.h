#pragma once
// The builder's triangle mesh: OpenMesh half-edge connectivity with double-precision points.
// Positions live in the mesh; every other per-element quantity is a named, typed OpenMesh
// property created by the stage that computes it (see geometry-central's VertexData<T>).
#include <OpenMesh/Core/IO/MeshIO.hh>  // must precede the kernel header
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

namespace isoquad {

struct MeshTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  VertexAttributes(OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
  HalfedgeAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::PrevHalfedge);
  FaceAttributes(OpenMesh::Attributes::Status);
};

using TriMesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;
using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<MeshTraits>;
using Vec3 = OpenMesh::Vec3d;

// Returns the length of the diagonal of the mesh's axis-aligned bounding box (0 without
// vertices): the length unit of the builder's tolerances.
inline double boundingBoxDiagonal(const TriMesh& mesh) {
  if (mesh.n_vertices() == 0) return 0;
  Vec3 lo = mesh.point(*mesh.vertices_begin()), hi = lo;
  for (auto v : mesh.vertices()) lo.minimize(mesh.point(v)), hi.maximize(mesh.point(v));
  return (hi - lo).norm();
}

// Returns the mean edge length (0 without edges): the scale of "a few edges" in tolerances.
inline double meanEdgeLength(const TriMesh& mesh) {
  double sum = 0;
  for (auto e : mesh.edges()) sum += mesh.calc_edge_length(e);
  return mesh.n_edges() ? sum / double(mesh.n_edges()) : 0.0;
}

}  // namespace isoquad
