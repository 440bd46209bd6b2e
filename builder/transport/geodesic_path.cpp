// Exact geodesics by CGAL (the transport's one CGAL translation unit).
#include "transport/geodesic_path.h"

#include <vector>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>

namespace isoquad::transport {

namespace {

using K = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Traits = CGAL::Surface_mesh_shortest_path_traits<K, Mesh>;
using Paths = CGAL::Surface_mesh_shortest_path<Traits>;

// Collects the path from the target back to the source as points of the OpenMesh mesh
// (`original`: CGAL vertex -> OpenMesh vertex).
struct Collect {
  const Mesh& sm;
  const TriMesh& tm;
  const std::vector<int>& original;
  std::vector<SurfacePoint>& out;
  bool ok = true;
  void operator()(Mesh::Halfedge_index h, double t) {
    // The point t * target + (1 - t) * source of the halfedge.
    const OpenMesh::VertexHandle a(original[size_t(sm.source(h))]), b(original[size_t(sm.target(h))]);
    const auto oh = tm.find_halfedge(a, b);
    if (!oh.is_valid()) return void(ok = false);
    const auto e = tm.edge_handle(oh);
    const double along = tm.halfedge_handle(e, 0) == oh ? t : 1 - t;
    out.push_back(canonical(tm, SurfacePoint::on_edge(e, along), 1e-9));
  }
  void operator()(Mesh::Vertex_index v) { out.push_back(SurfacePoint::at_vertex(OpenMesh::VertexHandle(original[size_t(v)]))); }
  void operator()(Mesh::Face_index, Paths::Barycentric_coordinates) {}  // the source itself: added by the caller
};


// The faces within kCorridor rings of `path` (vertices): where the geodesic is sought. The exact
// propagation over a whole region (every path's tree covers it all) was most of the
// transport's time; a geodesic strays from the shortest edge path by about an edge, and where it
// would leave the band, the shortest path inside the band is taken (the same rule on every
// instance). An empty path: the whole mesh.
constexpr int kCorridor = 4;

std::vector<char> corridor(const TriMesh& mesh, const std::vector<int>& path) {
  if (path.empty()) return std::vector<char>(mesh.n_faces(), 1);
  std::vector<char> near(mesh.n_vertices(), 0), in(mesh.n_faces(), 0);
  std::vector<int> ring = path;
  for (int v : path) near[size_t(v)] = 1;
  for (int k = 0; k < kCorridor; ++k) {
    std::vector<int> next;
    for (int v : ring)
      for (auto w : mesh.vv_range(OpenMesh::VertexHandle(v)))
        if (!near[size_t(w.idx())]) near[size_t(w.idx())] = 1, next.push_back(w.idx());
    ring = std::move(next);
  }
  for (auto f : mesh.faces())
    for (auto v : mesh.fv_range(f))
      if (near[size_t(v.idx())]) in[size_t(f.idx())] = 1;
  return in;
}

}  // namespace

SurfaceCurve geodesicPath(const TriMesh& mesh, int a, int b, const std::vector<int>& near_path) {
  SurfaceCurve c;
  if (a == b) return c;
  const std::vector<char> in = corridor(mesh, near_path);
  Mesh sm;
  std::vector<int> local(mesh.n_vertices(), -1), original;
  auto vertexOf = [&](OpenMesh::VertexHandle v) {
    if (local[size_t(v.idx())] < 0) {
      const auto p = mesh.point(v);
      local[size_t(v.idx())] = int(sm.add_vertex(K::Point_3(p[0], p[1], p[2])));
      original.push_back(v.idx());
    }
    return Mesh::Vertex_index(Mesh::size_type(local[size_t(v.idx())]));
  };
  for (auto f : mesh.faces()) {
    if (!in[size_t(f.idx())]) continue;
    const auto fc = face_corners(mesh, f);
    if (sm.add_face(vertexOf(fc[0]), vertexOf(fc[1]), vertexOf(fc[2])) == Mesh::null_face()) return c;
  }
  if (local[size_t(a)] < 0 || local[size_t(b)] < 0) return c;
  Paths paths(sm);
  paths.add_source_point(Mesh::Vertex_index(Mesh::size_type(local[size_t(a)])));
  std::vector<SurfacePoint> back;
  Collect visit{sm, mesh, original, back};
  paths.shortest_path_sequence_to_source_points(Mesh::Vertex_index(Mesh::size_type(local[size_t(b)])), visit);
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
