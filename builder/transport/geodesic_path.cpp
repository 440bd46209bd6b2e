// Exact geodesics by CGAL (the transport's one CGAL translation unit).
#include "transport/geodesic_path.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>

namespace isoquad::transport {

namespace {

using K = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Traits = CGAL::Surface_mesh_shortest_path_traits<K, Mesh>;
using Paths = CGAL::Surface_mesh_shortest_path<Traits>;

// Collects the path from the target back to the source as points of the OpenMesh mesh (the
// CGAL copy has the same vertex indices).
struct Collect {
  const Mesh& sm;
  const TriMesh& tm;
  std::vector<SurfacePoint>& out;
  bool ok = true;
  void operator()(Mesh::Halfedge_index h, double t) {
    // The point t * target + (1 - t) * source of the halfedge.
    const OpenMesh::VertexHandle a(int(sm.source(h))), b(int(sm.target(h)));
    const auto oh = tm.find_halfedge(a, b);
    if (!oh.is_valid()) return void(ok = false);
    const auto e = tm.edge_handle(oh);
    const double along = tm.halfedge_handle(e, 0) == oh ? t : 1 - t;
    out.push_back(canonical(tm, SurfacePoint::on_edge(e, along), 1e-9));
  }
  void operator()(Mesh::Vertex_index v) { out.push_back(SurfacePoint::at_vertex(OpenMesh::VertexHandle(int(v)))); }
  void operator()(Mesh::Face_index, Paths::Barycentric_coordinates) {}  // the source itself: added by the caller
};

}  // namespace

SurfaceCurve geodesicPath(const TriMesh& mesh, int a, int b) {
  SurfaceCurve c;
  if (a == b) return c;
  Mesh sm;
  for (auto v : mesh.vertices()) {
    const auto p = mesh.point(v);
    sm.add_vertex(K::Point_3(p[0], p[1], p[2]));
  }
  for (auto f : mesh.faces()) {
    const auto fc = face_corners(mesh, f);
    if (sm.add_face(Mesh::Vertex_index(fc[0].idx()), Mesh::Vertex_index(fc[1].idx()), Mesh::Vertex_index(fc[2].idx())) ==
        Mesh::null_face())
      return c;
  }
  Paths paths(sm);
  paths.add_source_point(Mesh::Vertex_index(a));
  std::vector<SurfacePoint> back;
  Collect visit{sm, mesh, back};
  paths.shortest_path_sequence_to_source_points(Mesh::Vertex_index(b), visit);
  if (!visit.ok) return c;
  c.points.push_back(SurfacePoint::at_vertex(OpenMesh::VertexHandle(a)));
  for (auto it = back.rbegin(); it != back.rend(); ++it)
    if (!same_point(mesh, c.points.back(), *it)) c.points.push_back(*it);
  const SurfacePoint end = SurfacePoint::at_vertex(OpenMesh::VertexHandle(b));
  if (!same_point(mesh, c.points.back(), end)) c.points.push_back(end);
  if (first_broken_segment(mesh, c) >= 0) c.points.clear();
  return c;
}

}  // namespace isoquad::transport
