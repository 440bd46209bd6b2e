// The one CGAL translation unit of isoquad_cad (OpenCASCADE's Handle() macro and CGAL's Handle
// class cannot share one): CGAL::Polygon_mesh_processing::isotropic_remeshing, one call per
// face size, then each B-Rep edge's chain of mesh edges traced again.
#include "mesh/cad/remesh_faces.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/tangential_relaxation.h>
#include <CGAL/Surface_mesh.h>

#include "mesh/mesh_error.h"

namespace isoquad::cad::detail {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using VI = Mesh::Vertex_index;
using FI = Mesh::Face_index;
using HI = Mesh::Halfedge_index;

// Split/collapse/flip/relax rounds per size: the first splits BRepMesh's face-long slivers down
// to the size at once (CGAL splits until no edge is too long), the others even the shapes out
// (tangential relaxation converges slowly; the shapes stop improving after a handful).
constexpr unsigned kIterations = 6;

// The two faces beside a mesh edge, the smaller first (-1 for none: a free edge).
std::pair<int, int> facesBeside(const Mesh& m, const Mesh::Property_map<FI, int>& patch, HI h) {
  const FI a = m.face(h), b = m.face(m.opposite(h));
  const int pa = a == Mesh::null_face() ? -1 : patch[a], pb = b == Mesh::null_face() ? -1 : patch[b];
  return {std::min(pa, pb), std::max(pa, pb)};
}

Kernel::Vector_3 direction(const Mesh& m, HI h) {
  const Kernel::Vector_3 d = m.point(m.target(h)) - m.point(m.source(h));
  const double n = std::sqrt(d.squared_length());
  return n > 0 ? d / n : d;
}

}  // namespace

void remeshFaces(const std::string& name, const std::vector<double>& size, const Projector& on_face,
                 const Projector& on_edge, CadMesh& out) {
  Mesh m;
  auto patch = m.add_property_map<FI, int>("f:brep_face", -1).first;
  auto original = m.add_property_map<VI, int>("v:original", -1).first;
  auto fixed = m.add_property_map<VI, bool>("v:fixed", false).first;
  auto constrained = m.add_property_map<Mesh::Edge_index, bool>("e:constrained", false).first;

  std::vector<VI> vertex(out.points.size());
  for (size_t i = 0; i < out.points.size(); ++i) {
    const auto& p = out.points[i];
    vertex[i] = m.add_vertex(Kernel::Point_3(p[0], p[1], p[2]));
    original[vertex[i]] = int(i);
    fixed[vertex[i]] = out.point_vertex[i] >= 0;
  }
  for (size_t t = 0; t < out.triangles.size(); ++t) {
    const auto& tri = out.triangles[t];
    const FI f = m.add_face(vertex[size_t(tri[0])], vertex[size_t(tri[1])], vertex[size_t(tri[2])]);
    if (f == Mesh::null_face())
      throw MeshError(name, "the welded triangulation is not a manifold surface at triangle " + std::to_string(t) +
                                " (B-Rep face " + std::to_string(out.triangle_face[t]) + "): it cannot be remeshed");
    patch[f] = out.triangle_face[t];
  }
  // Each B-Rep edge's mesh edges are constrained; the faces beside it identify its chain later.
  std::vector<std::pair<int, int>> beside(out.edges.size(), {-2, -2});
  for (size_t i = 0; i < out.edges.size(); ++i) {
    const auto& pts = out.edges[i].points;
    for (size_t k = 0; k + 1 < pts.size(); ++k) {
      if (pts[k] == pts[k + 1]) continue;  // a degenerate edge: one point
      const HI h = m.halfedge(vertex[size_t(pts[k])], vertex[size_t(pts[k + 1])]);
      if (h == Mesh::null_halfedge())
        throw MeshError(name, "B-Rep edge " + std::to_string(i) + " does not follow the welded triangulation");
      constrained[m.edge(h)] = true;
      beside[i] = facesBeside(m, patch, h);
    }
  }

  // One call per size, the largest first: a finer face's call then splits the B-Rep edges it
  // shares with a coarser one down to its own size (never the reverse, which would coarsen it).
  std::map<double, std::vector<FI>, std::greater<double>> faces_of;
  for (FI f : m.faces())
    if (patch[f] >= 0 && size_t(patch[f]) < size.size() && size[size_t(patch[f])] > 0)
      faces_of[size[size_t(patch[f])]].push_back(f);
  // The B-Rep edges between each pair of faces (two faces can share several: a tube's halves).
  std::map<std::pair<int, int>, std::vector<int>> edges_beside;
  for (size_t i = 0; i < out.edges.size(); ++i)
    if (beside[i].first != -2) edges_beside[beside[i]].push_back(int(i));
  // A point on a B-Rep edge (inside a constrained chain) goes back onto the edge's exact curve,
  // the nearest of the edges between its chain's two faces; any other moved point lies inside
  // one face and goes onto that face's surface.
  const auto onSurface = [&](VI v) {
    const Kernel::Point_3& p = m.point(v);
    const std::array<double, 3> x{p.x(), p.y(), p.z()};
    for (HI h : CGAL::halfedges_around_source(v, m)) {
      if (!constrained[m.edge(h)]) continue;
      const auto it = edges_beside.find(facesBeside(m, patch, h));
      if (it == edges_beside.end()) break;
      std::array<double, 3> best = x;
      double best_d2 = INFINITY;
      const auto dist2 = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
        return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]);
      };
      for (int i : it->second) {
        const auto q = on_edge(i, x);
        // A projection onto an end vertex (a closed edge's nearest point found past its end and
        // clamped to it) would put two points on one: the point then stays where it is. (B-Rep
        // vertex b is input point b: the welding adds the vertices first.)
        bool at_end = false;
        for (int b : out.edges[size_t(i)].vertices)
          at_end = at_end || (b >= 0 && dist2(q, out.points[size_t(b)]) < 1e-12 * dist2(x, out.points[size_t(b)]) + 1e-300);
        if (at_end) continue;
        if (const double d2 = dist2(q, x); d2 < best_d2) best_d2 = d2, best = q;
      }
      return Kernel::Point_3(best[0], best[1], best[2]);
    }
    const auto q = on_face(patch[m.face(m.halfedge(v))], x);
    return Kernel::Point_3(q[0], q[1], q[2]);
  };
  // The size a chain between faces fa and fb is sampled at: the finer face's (a free edge or a
  // seam: its one face's).
  const auto chainSize = [&](const std::pair<int, int>& fs) {
    double h = INFINITY;
    for (int f : {fs.first, fs.second})
      if (f >= 0 && size_t(f) < size.size() && size[size_t(f)] > 0) h = std::min(h, size[size_t(f)]);
    return h;
  };
  auto held = m.add_property_map<VI, bool>("v:held", false).first;
  for (auto& [target, faces] : faces_of) {
    // A coarser face's call must not coarsen the chains it shares with a finer face (welded at
    // the finer size, remeshed in the finer face's call): their points are held in this call.
    // Collapsed here and split again there, at chord midpoints, they ended far inside a curved
    // edge (the T-shape's junction, 3 mm on a 14 mm branch).
    for (VI v : m.vertices()) {
      held[v] = fixed[v];
      for (HI h : CGAL::halfedges_around_source(v, m))
        if (constrained[m.edge(h)] && chainSize(facesBeside(m, patch, h)) < target) held[v] = true;
    }
    // One round per call, every moved point projected after it: CGAL projects only the points
    // whose triangles all take part in the call, so a chain between two faces split at chord
    // midpoints and relaxed along its own polyline was never put back onto its curve (round
    // after round it shrank beyond the final re-trace's reach).
    for (unsigned round = 0; round < kIterations; ++round) {
      // Faces of this size now, some created or removed by the earlier calls.
      faces.clear();
      for (FI f : m.faces())
        if (patch[f] >= 0 && size_t(patch[f]) < size.size() && size[size_t(patch[f])] == target) faces.push_back(f);
      namespace params = CGAL::parameters;
      // Split, collapse and flip here; the relaxation apart below: inside isotropic_remeshing
      // CGAL 5.5 relaxes with a vertex-constraint map of its own (from the patch), ignoring
      // vertex_is_constrained_map, so it slid B-Rep vertices and held points along their chains.
      CGAL::Polygon_mesh_processing::isotropic_remeshing(faces, target, m,
                                                         params::number_of_iterations(1)
                                                             .number_of_relaxation_steps(0)
                                                             .edge_is_constrained_map(constrained)
                                                             .vertex_is_constrained_map(held)
                                                             .face_patch_map(patch)
                                                             .projection_functor(onSurface));
      std::vector<VI> moving;
      for (FI f : m.faces())
        if (patch[f] >= 0 && size_t(patch[f]) < size.size() && size[size_t(patch[f])] == target)
          for (VI v : CGAL::vertices_around_face(m.halfedge(f), m))
            if (!held[v]) moving.push_back(v);
      std::sort(moving.begin(), moving.end());
      moving.erase(std::unique(moving.begin(), moving.end()), moving.end());
      CGAL::Polygon_mesh_processing::tangential_relaxation(moving, m,
                                                           params::number_of_iterations(1)
                                                               .edge_is_constrained_map(constrained)
                                                               .vertex_is_constrained_map(held)
                                                               .relax_constraints(true));
      // Relaxed points back onto their face, chain points onto their curve.
      for (VI v : moving) m.point(v) = onSurface(v);
    }
  }

  // Re-trace every B-Rep edge from its start vertex along constrained mesh edges with its two
  // faces beside, to the next B-Rep vertex; its points are put on the exact curve on the way.
  std::vector<VI> of_vertex;  // mesh vertex of each B-Rep vertex id
  for (VI v : m.vertices())
    if (original[v] >= 0 && out.point_vertex[size_t(original[v])] >= 0) {
      const size_t id = size_t(out.point_vertex[size_t(original[v])]);
      if (of_vertex.size() <= id) of_vertex.resize(id + 1, Mesh::null_vertex());
      of_vertex[id] = v;
    }
  const auto isBrepVertex = [&](VI v) { return fixed[v]; };
  std::vector<std::vector<VI>> chain(out.edges.size());
  for (size_t i = 0; i < out.edges.size(); ++i) {
    const CadEdge& e = out.edges[i];
    const auto fail = [&](const std::string& what) {
      return MeshError(name, "B-Rep edge " + std::to_string(i) + " after remeshing: " + what + " (internal error)");
    };
    const VI start = of_vertex.at(size_t(e.vertices[0])), end = of_vertex.at(size_t(e.vertices[1]));
    if (beside[i].first == -2) {  // degenerate: stays its one point
      chain[i].assign(e.points.size(), start);
      continue;
    }
    // The way out of the start vertex: a constrained mesh edge with the edge's two faces beside,
    // the one along the edge's exact tangent there (a closed edge leaves its vertex both ways).
    const Kernel::Vector_3 tangent(e.out_tangent[0][0], e.out_tangent[0][1], e.out_tangent[0][2]);
    HI h = Mesh::null_halfedge();
    double best = -2;
    for (HI g : CGAL::halfedges_around_source(start, m)) {
      if (!constrained[m.edge(g)] || facesBeside(m, patch, g) != beside[i]) continue;
      const double along = direction(m, g) * tangent;
      if (along > best) best = along, h = g;
    }
    if (h == Mesh::null_halfedge()) throw fail("no mesh edge leaves its start vertex");
    chain[i] = {start};
    for (size_t steps = 0;; ++steps) {
      if (steps > m.number_of_edges()) throw fail("its chain does not end");
      const VI w = m.target(h);
      chain[i].push_back(w);
      if (isBrepVertex(w)) {
        if (w != end) throw fail("its chain ends at another B-Rep vertex");
        break;
      }
      HI next = Mesh::null_halfedge();
      for (HI g : CGAL::halfedges_around_source(w, m))
        if (m.opposite(g) != h && constrained[m.edge(g)] && facesBeside(m, patch, g) == beside[i]) {
          if (next != Mesh::null_halfedge()) throw fail("its chain branches");
          next = g;
        }
      if (next == Mesh::null_halfedge()) throw fail("its chain stops");
      h = next;
      // A point inside the edge: on the exact curve (a split left it on a chord).
      const Kernel::Point_3& p = m.point(w);
      const auto q = on_edge(int(i), {p.x(), p.y(), p.z()});
      m.point(w) = Kernel::Point_3(q[0], q[1], q[2]);
    }
  }

  // Read the mesh back.
  std::vector<int> index(m.num_vertices(), -1);
  std::vector<std::array<double, 3>> points;
  std::vector<int> point_vertex;
  for (VI v : m.vertices()) {
    const Kernel::Point_3& p = m.point(v);
    index[size_t(v)] = int(points.size());
    points.push_back({p.x(), p.y(), p.z()});
    point_vertex.push_back(original[v] >= 0 ? out.point_vertex[size_t(original[v])] : -1);
  }
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> triangle_face;
  for (FI f : m.faces()) {
    std::array<int, 3> t{};
    int k = 0;
    for (VI v : CGAL::vertices_around_face(m.halfedge(f), m)) t[size_t(k++)] = index[size_t(v)];
    triangles.push_back(t);
    triangle_face.push_back(patch[f]);
  }
  for (size_t i = 0; i < out.edges.size(); ++i) {
    out.edges[i].points.clear();
    for (VI v : chain[i]) out.edges[i].points.push_back(index[size_t(v)]);
  }
  out.points = std::move(points);
  out.point_vertex = std::move(point_vertex);
  out.triangles = std::move(triangles);
  out.triangle_face = std::move(triangle_face);
}

}  // namespace isoquad::cad::detail
