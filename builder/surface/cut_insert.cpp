// insert_curves: the only CGAL translation unit of the cutting code (a constrained Delaunay
// triangulation per touched face).
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include "surface/cut.h"

namespace isoquad {

using OpenMesh::EdgeHandle;
using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Fb = CGAL::Triangulation_face_base_with_info_2<int, K, CGAL::Constrained_triangulation_face_base_2<K>>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Crossing constraints would need constructed intersection points that belong to no curve:
// this tag makes CGAL throw instead, and the crossing is reported as bad input.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::No_constraint_intersection_requiring_constructions_tag>;

constexpr double kSameEps = 1e-9;

// The edge whose closure holds both points, if any (so their segment runs along that edge).
EdgeHandle shared_edge(const TriMesh& m, const SurfacePoint& a, const SurfacePoint& b) {
  auto edge_has_vertex = [&](int e, int v) {
    HalfedgeHandle h = m.halfedge_handle(EdgeHandle(e), 0);
    return m.from_vertex_handle(h).idx() == v || m.to_vertex_handle(h).idx() == v;
  };
  if (a.is_face() || b.is_face()) return EdgeHandle();
  if (a.is_vertex() && b.is_vertex()) {
    HalfedgeHandle h = m.find_halfedge(VertexHandle(a.index), VertexHandle(b.index));
    return h.is_valid() ? m.edge_handle(h) : EdgeHandle();
  }
  if (a.is_edge() && b.is_edge()) return a.index == b.index ? EdgeHandle(a.index) : EdgeHandle();
  const SurfacePoint& e = a.is_edge() ? a : b;
  const SurfacePoint& v = a.is_edge() ? b : a;
  return edge_has_vertex(e.index, v.index) ? EdgeHandle(e.index) : EdgeHandle();
}

// Parameter of a point along edge e measured from from_vertex(halfedge(e, 0)).
double along(const TriMesh& m, EdgeHandle e, const SurfacePoint& p) {
  if (p.is_edge()) return p.t;
  return m.from_vertex_handle(m.halfedge_handle(e, 0)).idx() == p.index ? 0.0 : 1.0;
}

}  // namespace

Result<RefinedMesh> insert_curves(const TriMesh& mesh, const std::vector<SurfaceCurve>& curves) {
  using R = Result<RefinedMesh>;
  for (VertexHandle v : mesh.all_vertices())
    if (mesh.status(v).deleted()) return R::failure("mesh has deleted vertices: call garbage_collection() first");
  for (FaceHandle f : mesh.all_faces())
    if (mesh.status(f).deleted()) return R::failure("mesh has deleted faces: call garbage_collection() first");

  RefinedMesh out;
  const int nv = int(mesh.n_vertices());
  for (int v = 0; v < nv; ++v) out.vertex_origin.push_back(SurfacePoint::at_vertex(VertexHandle(v)));
  std::map<int, std::vector<std::pair<double, int>>> edge_points;  // edge -> (t, refined id)
  std::map<int, std::vector<int>> face_points;                     // face -> refined ids
  auto id_of = [&](const SurfacePoint& p) -> int {
    if (p.is_vertex()) return p.index;
    if (p.is_edge()) {
      auto& list = edge_points[p.index];
      for (auto& [t, id] : list)
        if (std::abs(t - p.t) <= kSameEps) return id;
      int id = int(out.vertex_origin.size());
      out.vertex_origin.push_back(p);
      list.emplace_back(p.t, id);
      return id;
    }
    auto& list = face_points[p.index];
    for (int id : list)
      if (same_point(mesh, out.vertex_origin[id], p, kSameEps)) return id;
    int id = int(out.vertex_origin.size());
    out.vertex_origin.push_back(p);
    list.push_back(id);
    return id;
  };

  std::map<int, std::vector<std::pair<int, int>>> face_segments;  // face -> constrained id pairs
  std::vector<std::pair<int, int>> cut_pairs;                     // refined vertex pairs on curves
  std::map<int, std::vector<std::pair<int, int>>> edge_segments;  // edge -> id pairs along it
  for (size_t ci = 0; ci < curves.size(); ++ci) {
    const std::string where = "curve " + std::to_string(ci);
    std::vector<SurfacePoint> pts;
    for (size_t j = 0; j < curves[ci].points.size(); ++j) {
      const SurfacePoint& p = curves[ci].points[j];
      if (!is_valid(mesh, p)) return R::failure(where + ": point " + std::to_string(j) + " is not a valid surface point");
      SurfacePoint c = canonical(mesh, p, kSameEps);
      if (!pts.empty() && same_point(mesh, pts.back(), c, kSameEps)) continue;
      pts.push_back(c);
    }
    bool closed = curves[ci].closed;
    if (closed && pts.size() > 1 && same_point(mesh, pts.front(), pts.back(), kSameEps)) pts.pop_back();
    if (closed && pts.size() < 3) return R::failure(where + ": a closed curve needs at least 3 distinct points");
    std::vector<int> ids;
    for (const SurfacePoint& p : pts) ids.push_back(id_of(p));
    size_t segs = closed ? pts.size() : (pts.empty() ? 0 : pts.size() - 1);
    for (size_t j = 0; j < segs; ++j) {
      const SurfacePoint &a = pts[j], &b = pts[(j + 1) % pts.size()];
      int ia = ids[j], ib = ids[(j + 1) % ids.size()];
      EdgeHandle e = shared_edge(mesh, a, b);
      if (e.is_valid()) {
        edge_segments[e.idx()].emplace_back(ia, ib);
        continue;
      }
      FaceHandle f = common_face(mesh, a, b);
      if (!f.is_valid())
        return R::failure(where + ": points " + std::to_string(j) + " and " + std::to_string((j + 1) % pts.size()) +
                          " share no face (the curve is not continuous on the surface)");
      face_segments[f.idx()].emplace_back(ia, ib);
    }
    out.curve_vertices.push_back(std::move(ids));
  }
  for (auto& [e, list] : edge_points) std::sort(list.begin(), list.end());

  // Ids along edge e in increasing t, end vertices included.
  auto edge_chain = [&](EdgeHandle e) {
    HalfedgeHandle h = mesh.halfedge_handle(e, 0);
    std::vector<std::pair<double, int>> chain{{0.0, mesh.from_vertex_handle(h).idx()}};
    auto it = edge_points.find(e.idx());
    if (it != edge_points.end()) chain.insert(chain.end(), it->second.begin(), it->second.end());
    chain.emplace_back(1.0, mesh.to_vertex_handle(h).idx());
    return chain;
  };
  for (auto& [e, segs] : edge_segments) {
    auto chain = edge_chain(EdgeHandle(e));
    for (auto [ia, ib] : segs) {
      double ta = along(mesh, EdgeHandle(e), out.vertex_origin[ia]);
      double tb = along(mesh, EdgeHandle(e), out.vertex_origin[ib]);
      if (ta > tb) std::swap(ta, tb);
      for (size_t k = 0; k + 1 < chain.size(); ++k)
        if (chain[k].first >= ta - kSameEps && chain[k + 1].first <= tb + kSameEps)
          cut_pairs.emplace_back(chain[k].second, chain[k + 1].second);
    }
  }

  std::vector<std::array<int, 3>> triangles;
  for (FaceHandle f : mesh.faces()) {
    auto c = face_corners(mesh, f);
    // Boundary of the face polygon: corner i, the points on edge (i, i+1) in order, ...
    std::vector<int> ring;
    HalfedgeHandle h = mesh.halfedge_handle(f);
    bool touched = face_points.count(f.idx()) > 0;
    for (int i = 0; i < 3; ++i, h = mesh.next_halfedge_handle(h)) {
      EdgeHandle e = mesh.edge_handle(h);
      auto chain = edge_chain(e);
      if (chain.size() > 2) touched = true;
      if (mesh.halfedge_handle(e, 0) != h) std::reverse(chain.begin(), chain.end());
      for (size_t k = 0; k + 1 < chain.size(); ++k) ring.push_back(chain[k].second);
    }
    if (!touched) {
      triangles.push_back({c[0].idx(), c[1].idx(), c[2].idx()});
      out.face_origin.push_back(f.idx());
      continue;
    }
    // An isometric 2D copy of the face, so the Delaunay criterion sees the real shapes.
    Vec3 x0 = mesh.point(c[0]), e1 = mesh.point(c[1]) - x0, e2 = mesh.point(c[2]) - x0;
    double l1 = e1.norm();
    Vec3 n = e1.cross(e2);
    if (!(l1 > 0.0) || !(n.norm() > 0.0)) return R::failure("face " + std::to_string(f.idx()) + " is degenerate");
    K::Point_2 P[3] = {K::Point_2(0, 0), K::Point_2(l1, 0), K::Point_2(e2.dot(e1) / l1, n.norm() / l1)};
    bool lost = false;
    auto to2d = [&](int id) {
      std::array<double, 3> b{1.0 / 3, 1.0 / 3, 1.0 / 3};
      lost |= !barycentric_in_face(mesh, out.vertex_origin[id], f, b);
      return K::Point_2(b[0] * P[0].x() + b[1] * P[1].x() + b[2] * P[2].x(),
                        b[0] * P[0].y() + b[1] * P[1].y() + b[2] * P[2].y());
    };
    Cdt cdt;
    std::map<int, Cdt::Vertex_handle> vh;
    std::vector<int> ids = ring;
    if (face_points.count(f.idx())) ids.insert(ids.end(), face_points[f.idx()].begin(), face_points[f.idx()].end());
    for (int id : ids) {
      size_t before = cdt.number_of_vertices();
      Cdt::Vertex_handle v = cdt.insert(to2d(id));
      if (cdt.number_of_vertices() == before)
        return R::failure("face " + std::to_string(f.idx()) + ": two curve points coincide numerically");
      v->info() = id;
      vh[id] = v;
    }
    if (lost) return R::failure("internal: a point inserted in face " + std::to_string(f.idx()) + " does not lie on it");
    std::set<std::pair<int, int>> ring_edges;
    try {
      for (size_t k = 0; k < ring.size(); ++k) {
        int a = ring[k], b = ring[(k + 1) % ring.size()];
        ring_edges.insert({std::min(a, b), std::max(a, b)});
        cdt.insert_constraint(vh[a], vh[b]);
      }
      for (auto [a, b] : face_segments[f.idx()]) cdt.insert_constraint(vh[a], vh[b]);
    } catch (const std::exception&) {
      return R::failure("face " + std::to_string(f.idx()) + ": curves cross inside the face without a common point");
    }
    // Faces reachable from infinity without crossing a constraint lie outside the polygon
    // (slivers between the numerical hull and the boundary chain).
    for (auto fit = cdt.all_faces_begin(); fit != cdt.all_faces_end(); ++fit) fit->info() = 0;
    std::vector<Cdt::Face_handle> stack;
    for (auto fit = cdt.all_faces_begin(); fit != cdt.all_faces_end(); ++fit)
      if (cdt.is_infinite(fit)) {
        fit->info() = 1;
        stack.push_back(fit);
      }
    while (!stack.empty()) {
      Cdt::Face_handle fh = stack.back();
      stack.pop_back();
      for (int i = 0; i < 3; ++i) {
        Cdt::Face_handle nb = fh->neighbor(i);
        if (nb->info() || cdt.is_constrained(Cdt::Edge(fh, i))) continue;
        nb->info() = 1;
        stack.push_back(nb);
      }
    }
    for (auto fit = cdt.finite_faces_begin(); fit != cdt.finite_faces_end(); ++fit) {
      if (fit->info()) continue;
      triangles.push_back({fit->vertex(0)->info(), fit->vertex(1)->info(), fit->vertex(2)->info()});
      out.face_origin.push_back(f.idx());
    }
    for (auto eit = cdt.finite_edges_begin(); eit != cdt.finite_edges_end(); ++eit) {
      if (!cdt.is_constrained(*eit)) continue;
      int a = eit->first->vertex(Cdt::cw(eit->second))->info();
      int b = eit->first->vertex(Cdt::ccw(eit->second))->info();
      if (!ring_edges.count({std::min(a, b), std::max(a, b)})) cut_pairs.emplace_back(a, b);
    }
  }

  TriMesh& R_ = out.mesh;
  for (const SurfacePoint& p : out.vertex_origin) R_.add_vertex(position(mesh, p));
  for (size_t i = 0; i < triangles.size(); ++i) {
    auto& t = triangles[i];
    if (!R_.add_face(VertexHandle(t[0]), VertexHandle(t[1]), VertexHandle(t[2])).is_valid())
      return R::failure("re-triangulating face " + std::to_string(out.face_origin[i]) +
                        " produced a non-manifold configuration (is the input mesh manifold and consistently oriented?)");
  }
  out.on_curve.assign(R_.n_edges(), 0);
  for (auto [a, b] : cut_pairs) {
    HalfedgeHandle h = R_.find_halfedge(VertexHandle(a), VertexHandle(b));
    if (!h.is_valid()) return R::failure("internal: an inserted curve segment is not an edge of the refined mesh");
    out.on_curve[R_.edge_handle(h).idx()] = 1;
  }
  return R::success(std::move(out));
}

}  // namespace isoquad
