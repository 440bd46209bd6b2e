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
      const int n = int(mesh.n_vertices());
      const bool in = pts[k] >= 0 && pts[k] < n && pts[k + 1] >= 0 && pts[k + 1] < n;
      auto h = in ? mesh.find_halfedge(TriMesh::VertexHandle(pts[k]), TriMesh::VertexHandle(pts[k + 1]))
                  : TriMesh::HalfedgeHandle();
      if (!h.is_valid())
        throw MeshError(path, "B-Rep edge " + std::to_string(i) + " does not follow the triangulation's edges");
      mesh.property(edge, mesh.edge_handle(h)) = int(i);
    }
  }
  mesh.property(model) = std::move(tags);
}

std::shared_ptr<const BrepTags> brepTagsOfComponent(const BrepTags& tags, const std::vector<int>& component, int id,
                                                    const std::vector<int>& new_vertex) {
  auto out = std::make_shared<BrepTags>();
  out->summary = tags.summary;
  for (size_t f = 0; f < tags.face_of_triangle.size() && f < component.size(); ++f)
    if (component[f] == id) out->face_of_triangle.push_back(tags.face_of_triangle[f]);
  for (size_t p = 0; p < tags.vertex_of_point.size() && p < new_vertex.size(); ++p)
    if (new_vertex[p] >= 0) {
      if (out->vertex_of_point.size() <= size_t(new_vertex[p])) out->vertex_of_point.resize(size_t(new_vertex[p]) + 1, -1);
      out->vertex_of_point[size_t(new_vertex[p])] = tags.vertex_of_point[p];
    }
  for (const cad::CadEdge& e : tags.edges) {
    // A B-Rep edge lies on one component: its polyline follows mesh edges.
    if (e.points.empty() || size_t(e.points[0]) >= new_vertex.size() || new_vertex[size_t(e.points[0])] < 0) continue;
    cad::CadEdge kept = e;
    for (int& p : kept.points) p = size_t(p) < new_vertex.size() ? new_vertex[size_t(p)] : -1;
    out->edges.push_back(std::move(kept));
  }
  return out;
}

const BrepTags* brepTags(const TriMesh& mesh) {
  OpenMesh::MPropHandleT<std::shared_ptr<const BrepTags>> model;
  if (!mesh.get_property_handle(model, kPropBrep)) return nullptr;
  return mesh.property(model).get();
}

}  // namespace isoquad
