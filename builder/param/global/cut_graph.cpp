#include "param/global/cut_graph.h"

#include <algorithm>
#include <deque>
#include <string>

#include "field/connection.h"
#include "mesh/topology.h"

namespace isoquad {
namespace {

using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;

int mod4(int k) { return ((k % 4) + 4) % 4; }

Vec3 quarterTurn(const Vec3& u, const Vec3& n, int q) {
  const Vec3 w = OpenMesh::cross(n, u);
  switch (mod4(q)) {
    case 1: return w;
    case 2: return -u;
    case 3: return -w;
    default: return u;
  }
}

Vec3 faceNormal(const TriMesh& m, OpenMesh::FaceHandle f) {
  const auto h = m.halfedge_handle(f);
  const Vec3 p0 = m.point(m.from_vertex_handle(h)), p1 = m.point(m.to_vertex_handle(h)),
             p2 = m.point(m.to_vertex_handle(m.next_halfedge_handle(h)));
  const Vec3 n = OpenMesh::cross(p1 - p0, p2 - p0);
  const double l = n.norm();
  return l > 0 ? n / l : Vec3(0, 0, 1);
}

// The first outgoing halfedge (with a face) of v's fan in counter-clockwise order: after the
// boundary, else after a cut edge, else any.
HalfedgeHandle fanStart(const TriMesh& m, VertexHandle v, const std::vector<char>& cut) {
  HalfedgeHandle any;
  for (auto h : m.voh_range(v)) {
    if (m.is_boundary(h)) continue;
    if (m.is_boundary(m.opposite_halfedge_handle(h))) return h;
    if (!any.is_valid() || cut[size_t(m.edge_handle(h).idx())]) any = h;
  }
  for (auto h : m.voh_range(v))
    if (!m.is_boundary(h) && cut[size_t(m.edge_handle(h).idx())]) return h;
  return any;
}

}  // namespace

Result<CutGraph> cutThroughCones(const TriMesh& mesh, const CrossField& field) {
  using R = Result<CutGraph>;
  const size_t nf = mesh.n_faces(), ne = mesh.n_edges(), nv = mesh.n_vertices();
  if (nf == 0) return R::failure("cut graph: the mesh has no faces");
  if (field.direction.size() != nf || field.matching.size() != ne)
    return R::failure("cut graph: the cross field has " + std::to_string(field.direction.size()) + " directions and " +
                      std::to_string(field.matching.size()) + " matchings for a mesh of " + std::to_string(nf) +
                      " faces and " + std::to_string(ne) + " edges");
  for (auto e : mesh.edges())
    if (!mesh.is_boundary(e) && (field.matching[size_t(e.idx())] < 0 || field.matching[size_t(e.idx())] > 3))
      return R::failure("cut graph: interior edge " + std::to_string(e.idx()) + " has matching " +
                        std::to_string(field.matching[size_t(e.idx())]) + " (0..3 expected)");

  CutGraph g;
  // Dual spanning tree, breadth first from face 0, combing the field as it goes.
  g.comb.assign(nf, -1);
  g.tree_parent_edge.assign(nf, -1);
  std::vector<char> tree(ne, 0);
  std::deque<int> queue{0};
  g.comb[0] = 0;
  size_t reached = 1;
  while (!queue.empty()) {
    const auto f = OpenMesh::FaceHandle(queue.front());
    queue.pop_front();
    for (auto h : mesh.fh_range(f)) {
      const auto o = mesh.opposite_halfedge_handle(h);
      const auto c = mesh.face_handle(o);
      if (!c.is_valid() || g.comb[size_t(c.idx())] >= 0) continue;
      const auto e = mesh.edge_handle(h);
      const int m = field.matching[size_t(e.idx())];
      // The field's d1 turns by m quarters from face(opposite(h0)) to face(h0); the child's
      // representative undoes it.
      const bool child_is_b = mesh.halfedge_handle(e, 0) == o;
      g.comb[size_t(c.idx())] = mod4(g.comb[size_t(f.idx())] + (child_is_b ? -m : m));
      g.tree_parent_edge[size_t(c.idx())] = e.idx();
      tree[size_t(e.idx())] = 1;
      queue.push_back(c.idx());
      ++reached;
    }
  }
  if (reached != nf)
    return R::failure("cut graph: the mesh is in several pieces (" + std::to_string(nf - reached) + " of " +
                      std::to_string(nf) + " faces not reached from face 0)");
  g.d1.resize(nf), g.d2.resize(nf);
  for (auto f : mesh.faces()) {
    const size_t i = size_t(f.idx());
    const Vec3 n = faceNormal(mesh, f);
    g.d1[i] = quarterTurn(field.direction[i], n, g.comb[i]);
    g.d2[i] = OpenMesh::cross(n, g.d1[i]);
  }
  // The combed matching per edge (face(opposite(h0)) -> face(h0)): 0 across tree edges.
  std::vector<int> jump(ne, 0);
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) continue;
    const auto h0 = mesh.halfedge_handle(e, 0);
    const int b = mesh.face_handle(h0).idx(), a = mesh.face_handle(mesh.opposite_halfedge_handle(h0)).idx();
    jump[size_t(e.idx())] = mod4(field.matching[size_t(e.idx())] + g.comb[size_t(b)] - g.comb[size_t(a)]);
  }

  // Cones: where the combed field turns round a vertex (index = -turn, quarter turns mod 4).
  std::vector<char> cone(nv, 0);
  std::vector<int> turn4(nv, 0);
  for (auto v : mesh.vertices()) {
    if (mesh.is_boundary(v)) continue;
    const HalfedgeHandle h0 = fanStart(mesh, v, tree);
    HalfedgeHandle h = h0;
    int t = 0;
    do {
      h = field::ccwOutgoing(mesh, h);
      t += field::crossingSign(mesh, h) * jump[size_t(mesh.edge_handle(h).idx())];
    } while (h != h0);
    turn4[size_t(v.idx())] = mod4(t);
    cone[size_t(v.idx())] = mod4(t) != 0;
  }
  std::vector<char> listed(nv, 0);
  for (const Singularity& s : field.report.singularities) {
    if (s.vertex < 0 || size_t(s.vertex) >= nv)
      return R::failure("cut graph: the field's report lists vertex " + std::to_string(s.vertex) + ", the mesh has " +
                        std::to_string(nv) + " vertices");
    if (s.index4 == 0) continue;
    listed[size_t(s.vertex)] = 1;
    if (!mesh.is_boundary(VertexHandle(s.vertex)) && mod4(-s.index4) != turn4[size_t(s.vertex)])
      return R::failure("cut graph: the field's report gives vertex " + std::to_string(s.vertex) + " index " +
                        std::to_string(s.index4) + "/4 but its matchings turn by " +
                        std::to_string(turn4[size_t(s.vertex)]) + " quarters round it");
  }
  for (size_t v = 0; v < nv; ++v) {
    if (cone[v] && !listed[v])
      return R::failure("cut graph: the field's matchings turn by " + std::to_string(turn4[v]) + " quarters round vertex " +
                        std::to_string(v) + ", which its report does not list as a singularity");
    if (cone[v] || listed[v]) g.cones.push_back(int(v));
  }

  // The cut: edges the dual tree does not cross, pruned of branches dangling at non-cones.
  std::vector<int> degree(nv, 0);
  for (auto e : mesh.edges()) {
    const size_t i = size_t(e.idx());
    g.cut.push_back(!tree[i] && !mesh.is_boundary(e));
    if (g.cut[i] || mesh.is_boundary(e))
      ++degree[size_t(mesh.to_vertex_handle(mesh.halfedge_handle(e, 0)).idx())],
          ++degree[size_t(mesh.from_vertex_handle(mesh.halfedge_handle(e, 0)).idx())];
  }
  std::vector<char> keep(nv, 0);
  for (int c : g.cones) keep[size_t(c)] = 1;
  std::vector<int> leaves;
  for (size_t v = 0; v < nv; ++v)
    if (degree[v] == 1 && !keep[v]) leaves.push_back(int(v));
  while (!leaves.empty()) {
    const VertexHandle v(leaves.back());
    leaves.pop_back();
    if (degree[size_t(v.idx())] != 1) continue;
    for (auto h : mesh.voh_range(v)) {
      const size_t e = size_t(mesh.edge_handle(h).idx());
      if (!g.cut[e]) continue;
      if (jump[e] != 0)
        return R::failure("cut graph: edge " + std::to_string(e) + " at regular vertex " + std::to_string(v.idx()) +
                          " has a non-zero combed matching (inconsistent field)");
      g.cut[e] = 0;
      --degree[size_t(v.idx())];
      const int w = mesh.to_vertex_handle(h).idx();
      if (--degree[size_t(w)] == 1 && !keep[size_t(w)]) leaves.push_back(w);
      break;
    }
  }
  for (auto e : mesh.edges())
    if (!g.cut[size_t(e.idx())] && !mesh.is_boundary(e) && jump[size_t(e.idx())] != 0)
      return R::failure("cut graph: edge " + std::to_string(e.idx()) +
                        " is off the cut but the combed field turns across it (inconsistent field)");

  // Nodes and arcs.
  std::vector<int> arc_degree(nv, 0);
  for (auto e : mesh.edges())
    if (g.cut[size_t(e.idx())])
      ++arc_degree[size_t(mesh.to_vertex_handle(mesh.halfedge_handle(e, 0)).idx())],
          ++arc_degree[size_t(mesh.from_vertex_handle(mesh.halfedge_handle(e, 0)).idx())];
  std::vector<char> node(nv, 0);
  for (size_t v = 0; v < nv; ++v) node[v] = arc_degree[v] > 0 && (degree[v] != 2 || keep[v]);
  g.arc_of_edge.assign(ne, -1);
  auto walk = [&](VertexHandle start, HalfedgeHandle h) -> Result<CutArc> {
    CutArc arc;
    arc.start = start.idx();
    const int a = int(g.arcs.size());
    for (;;) {
      const auto e = mesh.edge_handle(h);
      g.arc_of_edge[size_t(e.idx())] = a;
      arc.halfedges.push_back(h.idx());
      const int k = mod4(field::crossingSign(mesh, h) * jump[size_t(e.idx())]);
      if (arc.halfedges.size() == 1) arc.k = k;
      if (k != arc.k)
        return Result<CutArc>::failure("cut graph: the combed field's turn changes along a cut arc at edge " +
                                       std::to_string(e.idx()) + " (inconsistent field)");
      const VertexHandle v = mesh.to_vertex_handle(h);
      if (node[size_t(v.idx())]) {
        arc.end = v.idx();
        return Result<CutArc>::success(std::move(arc));
      }
      HalfedgeHandle next;
      for (auto n : mesh.voh_range(v))
        if (g.cut[size_t(mesh.edge_handle(n).idx())] && g.arc_of_edge[size_t(mesh.edge_handle(n).idx())] < 0) next = n;
      if (!next.is_valid())
        return Result<CutArc>::failure("cut graph: a cut arc ends at vertex " + std::to_string(v.idx()) +
                                       ", which is not a node (internal error)");
      h = next;
    }
  };
  for (int pass = 0; pass < 2; ++pass)
    for (auto v : mesh.vertices()) {
      if (pass == 1 && arc_degree[size_t(v.idx())] > 0 && !node[size_t(v.idx())]) {
        // A loop through no node: any of its vertices becomes one.
        bool open = false;
        for (auto h : mesh.voh_range(v)) open |= g.arc_of_edge[size_t(mesh.edge_handle(h).idx())] < 0 && g.cut[size_t(mesh.edge_handle(h).idx())];
        if (open) node[size_t(v.idx())] = 1;
      }
      if (!node[size_t(v.idx())]) continue;
      for (auto h : mesh.voh_range(v)) {
        const size_t e = size_t(mesh.edge_handle(h).idx());
        if (!g.cut[e] || g.arc_of_edge[e] >= 0) continue;
        auto arc = walk(v, h);
        if (!arc) return R::failure(arc.error);
        g.arcs.push_back(std::move(arc.value));
      }
    }
  for (size_t v = 0; v < nv; ++v)
    if (node[v]) g.nodes.push_back(int(v));

  // Wedges: runs of corners round each vertex between cut or boundary edges.
  g.corner_wedge.assign(mesh.n_halfedges(), -1);
  for (auto v : mesh.vertices()) {
    const HalfedgeHandle h0 = fanStart(mesh, v, g.cut);
    if (!h0.is_valid()) continue;  // an isolated vertex
    HalfedgeHandle h = h0;
    g.wedge_vertex.push_back(v.idx());
    for (;;) {
      g.corner_wedge[size_t(h.idx())] = int(g.wedge_vertex.size()) - 1;
      const auto p = mesh.prev_halfedge_handle(h);
      if (mesh.is_boundary(mesh.opposite_halfedge_handle(p))) break;
      h = field::ccwOutgoing(mesh, h);
      if (h == h0) break;
      if (g.cut[size_t(mesh.edge_handle(h).idx())]) g.wedge_vertex.push_back(v.idx());
    }
  }
  const Topology topo = computeTopology(mesh);
  g.genus = int(topo.genus);
  g.boundary_loops = int(topo.boundaries.size());
  return R::success(std::move(g));
}

}  // namespace isoquad
