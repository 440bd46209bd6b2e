#include "mesh/brep_tags.h"

#include "mesh/mesh_error.h"

namespace isoquad {

void attachBrepTags(TriMesh& mesh, std::shared_ptr<const BrepTags> tags, const std::string& path) {
  OpenMesh::MPropHandleT<std::shared_ptr<const BrepTags>> model;
  OpenMesh::FPropHandleT<int> face;
  OpenMesh::EPropHandleT<int> edge;
  OpenMesh::VPropHandleT<int> vertex;
  if (!mesh.get_property_handle(model, kPropBrep)) mesh.add_property(model, kPropBrep);
  if (!mesh.get_property_handle(face, kPropBrepFace)) mesh.add_property(face, kPropBrepFace);
  if (!mesh.get_property_handle(edge, kPropBrepEdge)) mesh.add_property(edge, kPropBrepEdge);
  if (!mesh.get_property_handle(vertex, kPropBrepVertex)) mesh.add_property(vertex, kPropBrepVertex);
  for (auto f : mesh.faces()) mesh.property(face, f) = tags->face_of_triangle.at(size_t(f.idx()));
  for (auto v : mesh.vertices()) mesh.property(vertex, v) = tags->vertex_of_point.at(size_t(v.idx()));
  for (auto e : mesh.edges()) mesh.property(edge, e) = -1;
  for (size_t i = 0; i < tags->edges.size(); ++i) {
    const auto& pts = tags->edges[i].points;
    for (size_t k = 0; k + 1 < pts.size(); ++k) {
      if (pts[k] == pts[k + 1]) continue;  // a degenerate edge: all its points are one vertex
      auto h = mesh.find_halfedge(TriMesh::VertexHandle(pts[k]), TriMesh::VertexHandle(pts[k + 1]));
      if (!h.is_valid())
        throw MeshError(path, "B-Rep edge " + std::to_string(i) + " does not follow the triangulation's edges");
      mesh.property(edge, mesh.edge_handle(h)) = int(i);
    }
  }
  mesh.property(model) = std::move(tags);
}

const BrepTags* brepTags(const TriMesh& mesh) {
  OpenMesh::MPropHandleT<std::shared_ptr<const BrepTags>> model;
  if (!mesh.get_property_handle(model, kPropBrep)) return nullptr;
  return mesh.property(model).get();
}

}  // namespace isoquad
