#include "decompose/handles/homology.h"

#include <algorithm>
#include <limits>
#include <queue>
#include <string>
#include <tuple>

#include "mesh/topology.h"

namespace isoquad {
namespace {

using VH = OpenMesh::VertexHandle;
using HH = OpenMesh::HalfedgeHandle;
using EH = OpenMesh::EdgeHandle;

int edgeBetween(const TriMesh& mesh, int a, int b) {
  HH h = mesh.find_halfedge(VH(a), VH(b));
  return h.is_valid() ? mesh.edge_handle(h).idx() : -1;
}

// Face components with the edges marked in `blocked` not crossed.
int blockedComponents(const TriMesh& mesh, const std::vector<char>& blocked) {
  std::vector<int> comp(mesh.n_faces(), -1);
  std::vector<OpenMesh::FaceHandle> stack;
  int n = 0;
  for (auto seed : mesh.faces()) {
    if (comp[seed.idx()] >= 0) continue;
    comp[seed.idx()] = n;
    stack.push_back(seed);
    while (!stack.empty()) {
      auto f = stack.back();
      stack.pop_back();
      for (auto h : mesh.fh_range(f)) {
        if (blocked[mesh.edge_handle(h).idx()]) continue;
        auto g = mesh.opposite_face_handle(h);
        if (g.is_valid() && comp[g.idx()] < 0) {
          comp[g.idx()] = n;
          stack.push_back(g);
        }
      }
    }
    ++n;
  }
  return n;
}

}  // namespace

ShortestPathTree shortestPathTree(const TriMesh& mesh, int root, const std::vector<uint64_t>& edge_class) {
  const size_t n = mesh.n_vertices();
  ShortestPathTree t;
  t.root = root;
  t.dist.assign(n, std::numeric_limits<double>::infinity());
  t.parent_halfedge.assign(n, -1);
  t.depth.assign(n, 0);
  t.cls.assign(n, 0);
  // Lexicographic key (boundary vertices passed, length): a path detours around the boundary
  // whenever it can, so loops built from the tree stay disjoint from boundaries and earlier cuts.
  std::vector<int>& crossings = t.boundary_hops;
  crossings.assign(n, std::numeric_limits<int>::max());
  std::vector<char> done(n, 0);
  using Key = std::tuple<int, double, int>;
  std::priority_queue<Key, std::vector<Key>, std::greater<Key>> queue;
  t.dist[root] = 0;
  crossings[root] = 0;
  queue.emplace(0, 0.0, root);
  while (!queue.empty()) {
    auto [c, d, u] = queue.top();
    queue.pop();
    if (done[u]) continue;
    done[u] = 1;
    VH uh(u);
    const int step = (u != root && mesh.is_boundary(uh)) ? 1 : 0;
    for (auto h : mesh.voh_range(uh)) {
      int w = mesh.to_vertex_handle(h).idx();
      if (done[w]) continue;
      int cw = c + step;
      double dw = d + mesh.calc_edge_length(h);
      if (std::make_pair(cw, dw) < std::make_pair(crossings[w], t.dist[w])) {
        crossings[w] = cw;
        t.dist[w] = dw;
        t.parent_halfedge[w] = h.idx();
        t.depth[w] = t.depth[u] + 1;
        t.cls[w] = t.cls[u] ^ (edge_class.empty() ? 0 : edge_class[mesh.edge_handle(h).idx()]);
        queue.emplace(cw, dw, w);
      }
    }
  }
  return t;
}

std::vector<int> treeCycle(const TriMesh& mesh, const ShortestPathTree& tree, int edge) {
  HH h0 = mesh.halfedge_handle(EH(edge), 0);
  int a = mesh.from_vertex_handle(h0).idx(), b = mesh.to_vertex_handle(h0).idx();
  auto up = [&](int v) { return mesh.from_vertex_handle(HH(tree.parent_halfedge[v])).idx(); };
  std::vector<int> pa{a}, pb{b};
  while (tree.depth[a] > tree.depth[b]) pa.push_back(a = up(a));
  while (tree.depth[b] > tree.depth[a]) pb.push_back(b = up(b));
  while (a != b) {
    pa.push_back(a = up(a));
    pb.push_back(b = up(b));
  }
  pb.pop_back();  // the common ancestor is already the last of pa
  pa.insert(pa.end(), pb.rbegin(), pb.rend());
  return pa;
}

Result<HomologyBasis> homologyBasis(const TriMesh& mesh, int root) {
  using R = Result<HomologyBasis>;
  const int nv = int(mesh.n_vertices()), nf = int(mesh.n_faces()), ne = int(mesh.n_edges());
  if (nf == 0) return R::failure("homology basis: the mesh has no faces");
  if (root < 0 || root >= nv) return R::failure("homology basis: root vertex " + std::to_string(root) + " is not a vertex");
  for (auto v : mesh.all_vertices()) {
    if (mesh.status(v).deleted()) return R::failure("homology basis: the mesh has deleted vertices (call garbage_collection)");
    if (mesh.is_isolated(v)) return R::failure("homology basis: vertex " + std::to_string(v.idx()) + " has no faces");
  }
  std::vector<int> comp;
  if (int c = faceComponents(mesh, comp); c != 1)
    return R::failure("homology basis: the mesh has " + std::to_string(c) + " components, expected 1");

  ShortestPathTree tree = shortestPathTree(mesh, root, {});
  std::vector<char> in_tree(ne, 0);
  for (int v = 0; v < nv; ++v)
    if (tree.parent_halfedge[v] >= 0) in_tree[mesh.edge_handle(HH(tree.parent_halfedge[v])).idx()] = 1;

  // Dual nodes: faces 0..F-1, then one node per boundary loop (the hole it encloses).
  std::vector<int> hole(mesh.n_halfedges(), -1);
  std::vector<std::vector<int>> hole_halfedges;
  for (auto h : mesh.halfedges()) {
    if (!mesh.is_boundary(h) || hole[h.idx()] >= 0) continue;
    hole_halfedges.emplace_back();
    for (HH g = h; hole[g.idx()] < 0; g = mesh.next_halfedge_handle(g)) {
      hole[g.idx()] = int(hole_halfedges.size()) - 1;
      hole_halfedges.back().push_back(g.idx());
    }
  }
  const int nb = int(hole_halfedges.size());
  auto node = [&](HH h) { return mesh.is_boundary(h) ? nf + hole[h.idx()] : mesh.face_handle(h).idx(); };

  // Cotree: breadth-first spanning tree of the dual graph over the edges not in T.
  std::vector<int> parent_edge(nf + nb, -1), parent_node(nf + nb, -1), depth(nf + nb, -1);
  std::vector<char> in_cotree(ne, 0);
  std::vector<int> queue{0};
  depth[0] = 0;
  for (size_t qi = 0; qi < queue.size(); ++qi) {
    int a = queue[qi];
    auto visit = [&](HH h) {  // h: a halfedge on node a's side
      int e = mesh.edge_handle(h).idx();
      if (in_tree[e]) return;
      int b = node(mesh.opposite_halfedge_handle(h));
      if (depth[b] >= 0) return;
      depth[b] = depth[a] + 1, parent_edge[b] = e, parent_node[b] = a, in_cotree[e] = 1;
      queue.push_back(b);
    };
    if (a < nf)
      for (auto h : mesh.fh_range(OpenMesh::FaceHandle(a))) visit(h);
    else
      for (int h : hole_halfedges[a - nf]) visit(HH(h));
  }
  if (int(queue.size()) != nf + nb)
    return R::failure("homology basis: the dual graph minus the shortest-path tree is disconnected (non-manifold mesh?)");

  std::vector<int> leftover;
  for (int e = 0; e < ne; ++e)
    if (!in_tree[e] && !in_cotree[e]) leftover.push_back(e);
  const long chi_filled = long(nv) - ne + nf + nb;
  if (long(leftover.size()) != 2 - chi_filled || leftover.size() % 2)
    return R::failure("homology basis: " + std::to_string(leftover.size()) + " leftover edges, expected 2 - chi = " +
                      std::to_string(2 - chi_filled) + " (non-orientable or non-manifold mesh?)");
  if (leftover.size() > 64)
    return R::failure("homology basis: genus " + std::to_string(leftover.size() / 2) + " is above the supported 32");

  HomologyBasis basis;
  basis.root = root;
  basis.genus = int(leftover.size() / 2);
  basis.edge_class.assign(ne, 0);
  for (size_t k = 0; k < leftover.size(); ++k) {
    const uint64_t bit = uint64_t(1) << k;
    int e = leftover[k];
    basis.edge_class[e] ^= bit;
    int a = node(mesh.halfedge_handle(EH(e), 0)), b = node(mesh.halfedge_handle(EH(e), 1));
    while (a != b) {
      int& deeper = depth[a] >= depth[b] ? a : b;
      basis.edge_class[parent_edge[deeper]] ^= bit;
      deeper = parent_node[deeper];
    }
    basis.loops.push_back(treeCycle(mesh, tree, e));
    basis.edges.push_back(e);
    basis.lengths.push_back(cycleLength(mesh, basis.loops.back()));
    basis.curves.push_back(curve_from_vertices(basis.loops.back(), true));
  }
  return R::success(std::move(basis));
}

Result<uint64_t> cycleClass(const TriMesh& mesh, const std::vector<uint64_t>& edge_class, const std::vector<int>& loop) {
  uint64_t c = 0;
  for (size_t i = 0; i < loop.size(); ++i) {
    int e = edgeBetween(mesh, loop[i], loop[(i + 1) % loop.size()]);
    if (e < 0)
      return Result<uint64_t>::failure("cycle class: vertices " + std::to_string(loop[i]) + " and " +
                                       std::to_string(loop[(i + 1) % loop.size()]) + " share no edge");
    c ^= edge_class[e];
  }
  return Result<uint64_t>::success(c);
}

Result<bool> separates(const TriMesh& mesh, const std::vector<int>& loop) {
  std::vector<char> blocked(mesh.n_edges(), 0);
  const int before = blockedComponents(mesh, blocked);
  for (size_t i = 0; i < loop.size(); ++i) {
    int e = edgeBetween(mesh, loop[i], loop[(i + 1) % loop.size()]);
    if (e < 0)
      return Result<bool>::failure("separates: vertices " + std::to_string(loop[i]) + " and " +
                                   std::to_string(loop[(i + 1) % loop.size()]) + " share no edge");
    blocked[e] = 1;
  }
  return Result<bool>::success(blockedComponents(mesh, blocked) > before);
}

double cycleLength(const TriMesh& mesh, const std::vector<int>& loop) {
  double l = 0;
  for (size_t i = 0; i < loop.size(); ++i)
    l += (mesh.point(VH(loop[i])) - mesh.point(VH(loop[(i + 1) % loop.size()]))).norm();
  return l;
}

}  // namespace isoquad
