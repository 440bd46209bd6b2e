#include "surface/iso_curves.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

namespace isoquad {

using OpenMesh::EdgeHandle;
using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;

namespace {

// Curve nodes are keyed by element so that segments from neighbouring faces meet exactly.
// key >= 0: vertex index; key < 0: edge index -(e + 1).
using Key = long long;

struct Graph {
  std::map<Key, std::vector<Key>> adj;
  std::map<Key, SurfacePoint> point;
  void add(Key a, const SurfacePoint& pa, Key b, const SurfacePoint& pb) {
    if (a == b) return;
    auto& na = adj[a];
    if (std::find(na.begin(), na.end(), b) != na.end()) return;  // edge along the level seen from both faces
    na.push_back(b);
    adj[b].push_back(a);
    point[a] = pa;
    point[b] = pb;
  }
};

}  // namespace

Result<std::vector<SurfaceCurve>> iso_curves(const TriMesh& mesh, const std::vector<double>& f_in, double value,
                                             const IsoCurveOptions& options) {
  using R = Result<std::vector<SurfaceCurve>>;
  if (f_in.size() != mesh.n_vertices())
    return R::failure("function has " + std::to_string(f_in.size()) + " values for " +
                      std::to_string(mesh.n_vertices()) + " vertices");
  if (!std::isfinite(value)) return R::failure("iso-value is not finite");
  double lo = INFINITY, hi = -INFINITY;
  for (double x : f_in) {
    if (!std::isfinite(x)) return R::failure("function has a non-finite value");
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  const double eps = options.snap_eps * std::max(hi - lo, 1e-300);
  // sign: -1 below, 0 on the level (after snapping), +1 above.
  std::vector<int> sign(f_in.size());
  for (size_t i = 0; i < f_in.size(); ++i) {
    double d = f_in[i] - value;
    sign[i] = std::abs(d) <= eps ? 0 : (d < 0 ? -1 : 1);
  }
  auto vkey = [](VertexHandle v) { return Key(v.idx()); };
  auto ekey = [](EdgeHandle e) { return -Key(e.idx()) - 1; };
  auto edge_point = [&](HalfedgeHandle h) {
    EdgeHandle e = mesh.edge_handle(h);
    HalfedgeHandle h0 = mesh.halfedge_handle(e, 0);
    double fa = f_in[mesh.from_vertex_handle(h0).idx()], fb = f_in[mesh.to_vertex_handle(h0).idx()];
    double t = (value - fa) / (fb - fa);
    return SurfacePoint::on_edge(e, std::clamp(t, 0.0, 1.0));
  };

  Graph g;
  for (FaceHandle fh : mesh.faces()) {
    if (mesh.status(fh).deleted()) continue;
    std::vector<std::pair<Key, SurfacePoint>> hits;
    HalfedgeHandle hs[3];
    hs[0] = mesh.halfedge_handle(fh);
    hs[1] = mesh.next_halfedge_handle(hs[0]);
    hs[2] = mesh.next_halfedge_handle(hs[1]);
    int zeros = 0;
    for (HalfedgeHandle h : hs) zeros += sign[mesh.from_vertex_handle(h).idx()] == 0;
    if (zeros == 3) continue;  // face flat on the level: its edges are handled by the neighbours
    if (zeros == 2) {
      // The edge joining the two on-level vertices is part of the level set if it separates
      // the two sides (or lies on the boundary); a face touching the level is not a crossing.
      for (HalfedgeHandle h : hs) {
        VertexHandle a = mesh.from_vertex_handle(h), b = mesh.to_vertex_handle(h);
        if (sign[a.idx()] != 0 || sign[b.idx()] != 0) continue;
        int mine = sign[mesh.to_vertex_handle(mesh.next_halfedge_handle(h)).idx()];
        HalfedgeHandle o = mesh.opposite_halfedge_handle(h);
        bool take = mesh.is_boundary(o);
        if (!take) {
          int theirs = sign[mesh.to_vertex_handle(mesh.next_halfedge_handle(o)).idx()];
          take = (theirs == -mine) || (theirs == 0);
          // Keep the edge once: from the face on its positive side.
          if (theirs == -mine && mine < 0) take = false;
        }
        if (take) g.add(vkey(a), SurfacePoint::at_vertex(a), vkey(b), SurfacePoint::at_vertex(b));
      }
      continue;
    }
    for (HalfedgeHandle h : hs) {
      VertexHandle a = mesh.from_vertex_handle(h), b = mesh.to_vertex_handle(h);
      if (sign[a.idx()] == 0)
        hits.emplace_back(vkey(a), SurfacePoint::at_vertex(a));
      else if (sign[b.idx()] != 0 && sign[a.idx()] != sign[b.idx()])
        hits.emplace_back(ekey(mesh.edge_handle(h)), edge_point(h));
    }
    if (hits.size() == 2) g.add(hits[0].first, hits[0].second, hits[1].first, hits[1].second);
  }

  // Chain the segment graph into polylines: start from endpoints and junctions, then loops.
  std::vector<SurfaceCurve> curves;
  std::map<Key, std::vector<char>> used;
  for (auto& [k, nb] : g.adj) used[k].assign(nb.size(), 0);
  auto mark = [&](Key a, Key b) {
    auto& na = g.adj[a];
    for (size_t i = 0; i < na.size(); ++i)
      if (na[i] == b && !used[a][i]) { used[a][i] = 1; break; }
    auto& nb = g.adj[b];
    for (size_t i = 0; i < nb.size(); ++i)
      if (nb[i] == a && !used[b][i]) { used[b][i] = 1; break; }
  };
  auto walk = [&](Key start, size_t first) {
    SurfaceCurve c;
    c.points.push_back(g.point[start]);
    Key prev = start, cur = g.adj[start][first];
    mark(prev, cur);
    while (true) {
      if (cur == start) {
        c.closed = true;
        break;
      }
      c.points.push_back(g.point[cur]);
      if (g.adj[cur].size() != 2) break;
      size_t next = used[cur][0] ? 1 : 0;
      if (used[cur][next]) break;
      prev = cur;
      cur = g.adj[cur][next];
      mark(prev, cur);
    }
    curves.push_back(std::move(c));
  };
  for (auto& [k, nb] : g.adj)
    if (nb.size() != 2)
      for (size_t i = 0; i < nb.size(); ++i)
        if (!used[k][i]) walk(k, i);
  for (auto& [k, nb] : g.adj)
    for (size_t i = 0; i < nb.size(); ++i)
      if (!used[k][i]) walk(k, i);
  return R::success(std::move(curves));
}

}  // namespace isoquad
