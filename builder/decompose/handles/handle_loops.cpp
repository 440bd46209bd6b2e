#include "decompose/handles/handle_loops.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>

#include "decompose/handles/homology.h"
#include "mesh/topology.h"

namespace isoquad {
namespace {

using VH = OpenMesh::VertexHandle;
using HH = OpenMesh::HalfedgeHandle;
using EH = OpenMesh::EdgeHandle;

struct Candidate {
  std::vector<int> loop;  // vertices of the current (cut) mesh
  uint64_t cls = 0;
  double length = 0;
  Vec3 centroid{0, 0, 0};
  LoopKind kind = LoopKind::Unknown;
  bool classified = false;  // the linking-number test is the costly part: run it on demand
};

std::vector<Vec3> loopPoints(const TriMesh& mesh, const std::vector<int>& loop) {
  std::vector<Vec3> p;
  p.reserve(loop.size());
  for (int v : loop) p.push_back(mesh.point(VH(v)));
  return p;
}

Vec3 centroidOf(const std::vector<Vec3>& p) {
  Vec3 c(0, 0, 0);
  double total = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec3& a = p[i];
    const Vec3& b = p[(i + 1) % p.size()];
    double l = (b - a).norm();
    c += 0.5 * l * (a + b);
    total += l;
  }
  return total > 0 ? c / total : p.front();
}

// The best (shortest through-root estimate) non-tree edge of each non-zero class, over trees.
// Loops touching the boundary (the input's, or an earlier cut) are skipped: disjointness.
void collectBest(const TriMesh& mesh, const ShortestPathTree& tree, const std::vector<uint64_t>& edge_class,
                 uint64_t only_class, std::map<uint64_t, std::pair<double, std::vector<int>>>& best) {
  for (auto e : mesh.edges()) {
    HH h0 = mesh.halfedge_handle(e, 0), h1 = mesh.halfedge_handle(e, 1);
    int u = mesh.from_vertex_handle(h0).idx(), v = mesh.to_vertex_handle(h0).idx();
    if (tree.parent_halfedge[v] == h0.idx() || tree.parent_halfedge[u] == h1.idx()) continue;
    if (mesh.is_boundary(VH(u)) || mesh.is_boundary(VH(v))) continue;
    if (!std::isfinite(tree.dist[u]) || !std::isfinite(tree.dist[v])) continue;  // not reached
    if (tree.boundary_hops[u] || tree.boundary_hops[v]) continue;
    uint64_t c = tree.cls[u] ^ tree.cls[v] ^ edge_class[e.idx()];
    if (c == 0 || (only_class && c != only_class)) continue;
    double key = tree.dist[u] + tree.dist[v] + mesh.calc_edge_length(e);
    auto it = best.find(c);
    if (it != best.end() && it->second.first <= key) continue;
    best[c] = {key, treeCycle(mesh, tree, e.idx())};
  }
}

struct Context {
  const std::vector<int>& to_input;  // current (cut) mesh vertex -> input vertex
  const LoopSideTest& side;
};

Candidate realize(const TriMesh& mesh, std::vector<int> loop, uint64_t cls) {
  Candidate c;
  auto pts = loopPoints(mesh, loop);
  c.loop = std::move(loop);
  c.cls = cls;
  c.length = cycleLength(mesh, c.loop);
  c.centroid = centroidOf(pts);
  return c;
}

LoopKind kindOf(Candidate& c, const Context& ctx) {
  if (!c.classified) {
    std::vector<int> input;
    for (int v : c.loop) input.push_back(ctx.to_input[v]);
    c.kind = ctx.side.classify(input);
    c.classified = true;
  }
  return c.kind;
}

// The shortest realised loops of the `keep` shortest classes through the given roots: the best
// over all roots per class, or (`per_root`) each root's own, so a class can appear once per root.
std::vector<Candidate> candidates(const TriMesh& mesh, const std::vector<uint64_t>& edge_class,
                                  const std::vector<ShortestPathTree>& trees, size_t keep, bool per_root = false) {
  std::vector<Candidate> out;
  std::map<uint64_t, std::pair<double, std::vector<int>>> best;
  for (size_t i = 0; i < trees.size(); ++i) {
    collectBest(mesh, trees[i], edge_class, 0, best);
    if (!per_root && i + 1 < trees.size()) continue;
    std::vector<std::pair<double, uint64_t>> order;
    for (auto& [c, b] : best) order.emplace_back(b.first, c);
    std::sort(order.begin(), order.end());
    if (order.size() > keep) order.resize(keep);
    for (auto& [key, c] : order) out.push_back(realize(mesh, best[c].second, c));
    best.clear();
  }
  std::stable_sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) { return a.length < b.length; });
  return out;
}

// Shortening: re-root at four of the loop's own vertices (spread round it) and take the
// shortest loop of the same class through any of them, while that gets shorter (a tightening
// pass on edges only: the loop does not leave the mesh edges).
Candidate tighten(const TriMesh& mesh, const std::vector<uint64_t>& edge_class, Candidate c, int rounds,
                  const Context& ctx) {
  for (int i = 0; i < rounds; ++i) {
    Candidate best_t;
    for (int k = 0; k < 4; ++k) {
      std::map<uint64_t, std::pair<double, std::vector<int>>> best;
      int root = c.loop[(k * c.loop.size()) / 4 + c.loop.size() / 8];
      collectBest(mesh, shortestPathTree(mesh, root, edge_class), edge_class, c.cls, best);
      if (best.empty()) continue;
      Candidate t = realize(mesh, best.begin()->second.second, c.cls);
      double bar = best_t.loop.empty() ? c.length : best_t.length;
      if (t.length >= bar - 1e-12 * bar) continue;  // not shorter beyond round-off (1e-12 of the length)
      if (kindOf(c, ctx) == LoopKind::Handle && kindOf(t, ctx) != LoopKind::Handle) continue;
      best_t = std::move(t);
    }
    if (best_t.loop.empty()) break;
    c = std::move(best_t);
  }
  kindOf(c, ctx);
  return c;
}

std::vector<int> interiorVertices(const TriMesh& mesh) {
  std::vector<int> out;
  for (auto v : mesh.vertices())
    if (!mesh.is_boundary(v)) out.push_back(v.idx());
  return out;
}

// Shortest-path trees from k farthest-point samples among interior vertices (graph distance),
// starting at the first interior vertex; they carry the Z2 classes.
std::vector<ShortestPathTree> spreadTrees(const TriMesh& mesh, const std::vector<int>& interior, int k,
                                          const std::vector<uint64_t>& edge_class) {
  std::vector<double> mind(mesh.n_vertices(), std::numeric_limits<double>::infinity());
  std::vector<ShortestPathTree> roots;
  int next = interior.front();
  for (int i = 0; i < k; ++i) {
    roots.push_back(shortestPathTree(mesh, next, edge_class));
    const ShortestPathTree& t = roots.back();
    double far = -1;
    for (int v : interior) {
      mind[v] = std::min(mind[v], t.dist[v]);
      if (mind[v] > far && std::isfinite(mind[v])) far = mind[v], next = v;
    }
    if (far <= 0) break;
  }
  return roots;
}

struct State {
  TriMesh mesh;
  std::vector<int> to_input;
};

Result<HomologyBasis> basisOf(const TriMesh& mesh, const std::vector<int>& interior) {
  if (interior.empty()) return Result<HomologyBasis>::failure("no interior vertex left");
  return homologyBasis(mesh, interior.front());
}

HandleLoop record(const TriMesh& input, const State& s, const Candidate& c) {
  HandleLoop h;
  for (int v : c.loop) h.vertices.push_back(s.to_input[v]);
  h.curve = curve_from_vertices(h.vertices, true);
  h.points = loopPoints(input, h.vertices);
  h.kind = c.kind;
  h.centroid = c.centroid;
  h.length = c.length;
  return h;
}

Result<State> cutStep(State s, const std::vector<int>& loop) {
  std::vector<int> to_parent;
  auto cut = cutAlongLoop(s.mesh, loop, to_parent);
  if (!cut) return Result<State>::failure(cut.error);
  State n;
  n.mesh = std::move(cut.value);
  for (int p : to_parent) n.to_input.push_back(s.to_input[p]);
  return Result<State>::success(std::move(n));
}

Result<HandleLoops> finish(std::vector<HandleLoop> loops, State s, long genus, size_t boundaries, const std::string& who) {
  Topology t = computeTopology(s.mesh);
  size_t want = 2 * genus + boundaries;
  if (t.components != 1 || t.genus != 0 || t.boundaries.size() != want)
    return Result<HandleLoops>::failure(who + "after cutting along " + std::to_string(loops.size()) +
                                        " handle loops: " + std::to_string(t.components) + " component(s), genus " +
                                        std::to_string(t.genus) + ", " + std::to_string(t.boundaries.size()) +
                                        " boundaries; expected 1 component, genus 0, " + std::to_string(want));
  HandleLoops out;
  out.loops = std::move(loops);
  out.cut = std::move(s.mesh);
  out.cut_to_input = std::move(s.to_input);
  return Result<HandleLoops>::success(std::move(out));
}

Result<State> start(const TriMesh& mesh, const std::string& who, long& genus, size_t& boundaries) {
  std::vector<int> comp;
  if (mesh.n_faces() == 0) return Result<State>::failure(who + "the mesh has no faces");
  if (int c = faceComponents(mesh, comp); c != 1)
    return Result<State>::failure(who + "handle loops need one connected surface, found " + std::to_string(c) + " components");
  Topology t = computeTopology(mesh);
  genus = t.genus;
  boundaries = t.boundaries.size();
  State s;
  s.mesh = mesh;
  for (size_t v = 0; v < mesh.n_vertices(); ++v) s.to_input.push_back(int(v));
  return Result<State>::success(std::move(s));
}

}  // namespace

const char* loopKindName(LoopKind kind) {
  switch (kind) {
    case LoopKind::Handle: return "handle";
    case LoopKind::Tunnel: return "tunnel";
    default: return "unknown";
  }
}

Result<TriMesh> cutAlongLoop(const TriMesh& mesh, const std::vector<int>& loop, std::vector<int>& to_parent) {
  using R = Result<TriMesh>;
  const size_t n = loop.size();
  if (n < 3) return R::failure("cut along loop: a loop needs at least 3 vertices, got " + std::to_string(n));
  if (std::set<int>(loop.begin(), loop.end()).size() != n) return R::failure("cut along loop: the loop is not simple");
  // Per loop vertex, the faces on the left of the loop's direction: rotate from the outgoing
  // loop edge to the incoming one.
  std::set<std::pair<int, int>> left;  // (face, vertex)
  for (size_t i = 0; i < n; ++i) {
    int p = loop[(i + n - 1) % n], v = loop[i], nx = loop[(i + 1) % n];
    if (mesh.is_boundary(VH(v)))
      return R::failure("cut along loop: vertex " + std::to_string(v) + " is on the boundary");
    HH h = mesh.find_halfedge(VH(v), VH(nx));
    if (!h.is_valid() || !mesh.find_halfedge(VH(p), VH(v)).is_valid())
      return R::failure("cut along loop: vertices " + std::to_string(v) + " and a neighbour on the loop share no edge");
    for (size_t guard = 0; mesh.to_vertex_handle(h).idx() != p; ++guard) {
      if (guard > mesh.valence(VH(v))) return R::failure("cut along loop: vertex " + std::to_string(v) + " is not manifold");
      left.emplace(mesh.face_handle(h).idx(), v);
      h = mesh.ccw_rotated_halfedge_handle(h);
    }
  }
  TriMesh out;
  to_parent.clear();
  for (auto v : mesh.vertices()) out.add_vertex(mesh.point(v)), to_parent.push_back(v.idx());
  std::map<int, int> copy;
  for (int v : loop) copy[v] = int(out.add_vertex(mesh.point(VH(v))).idx()), to_parent.push_back(v);
  for (auto f : mesh.faces()) {
    std::vector<VH> c;
    for (auto v : mesh.fv_range(f)) c.push_back(left.count({f.idx(), v.idx()}) ? VH(copy[v.idx()]) : VH(v.idx()));
    if (!out.add_face(c).is_valid())
      return R::failure("cut along loop: face " + std::to_string(f.idx()) + " could not be re-added (non-manifold cut)");
  }
  return R::success(std::move(out));
}

Result<HandleLoops> handleLoops(const TriMesh& mesh, const HandleLoopOptions& options) {
  using R = Result<HandleLoops>;
  long genus = 0;
  size_t boundaries = 0;
  auto st = start(mesh, "", genus, boundaries);
  if (!st) return R::failure(st.error);
  State s = std::move(st.value);
  auto side = LoopSideTest::build(mesh);
  if (!side) return R::failure(side.error);
  std::vector<HandleLoop> loops;
  for (long step = 0; step < genus; ++step) {
    auto interior = interiorVertices(s.mesh);
    auto basis = basisOf(s.mesh, interior);
    if (!basis) return R::failure("handle loop " + std::to_string(step) + ": " + basis.error);
    auto trees = spreadTrees(s.mesh, interior, std::max(1, options.roots), basis.value.edge_class);
    Context ctx{s.to_input, side.value};
    auto cands = candidates(s.mesh, basis.value.edge_class, trees, size_t(std::max(1, options.classified)));
    if (cands.empty())
      return R::failure("handle loop " + std::to_string(step) + ": no non-separating loop avoids the boundaries and earlier cuts");
    Candidate* pick = &cands.front();
    if (options.prefer_handles)
      for (auto& c : cands)
        if (kindOf(c, ctx) == LoopKind::Handle) { pick = &c; break; }
    Candidate chosen = tighten(s.mesh, basis.value.edge_class, *pick, options.tighten_rounds, ctx);
    loops.push_back(record(mesh, s, chosen));
    auto next = cutStep(std::move(s), chosen.loop);
    if (!next) return R::failure("handle loop " + std::to_string(step) + ": " + next.error);
    s = std::move(next.value);
  }
  return finish(std::move(loops), std::move(s), genus, boundaries, "");
}

Result<HandleLoops> replayHandleLoops(const TriMesh& mesh, const std::vector<HandleLoop>& reference,
                                      const std::string& instance, const HandleLoopOptions& options) {
  using R = Result<HandleLoops>;
  const std::string who = instance + ": ";
  long genus = 0;
  size_t boundaries = 0;
  auto st = start(mesh, who, genus, boundaries);
  if (!st) return R::failure(st.error);
  if (size_t(genus) != reference.size())
    return R::failure(who + "genus " + std::to_string(genus) + ", the reference has " +
                      std::to_string(reference.size()) + " handle loops");
  State s = std::move(st.value);
  auto side = LoopSideTest::build(mesh);
  if (!side) return R::failure(who + side.error);
  const double diag = boundingBoxDiagonal(mesh);
  std::vector<HandleLoop> loops;
  for (size_t i = 0; i < reference.size(); ++i) {
    const HandleLoop& ref = reference[i];
    const std::string which = who + "reference handle loop " + std::to_string(i) + ": ";
    if (ref.points.size() < 3) return R::failure(which + "it has fewer than 3 points");
    auto interior = interiorVertices(s.mesh);
    auto basis = basisOf(s.mesh, interior);
    if (!basis) return R::failure(which + basis.error);
    // Roots: the interior vertices nearest to three points spread along the reference loop.
    std::vector<int> roots;
    for (int k = 0; k < 3; ++k) {
      const Vec3& q = ref.points[k * ref.points.size() / 3];
      int best = -1;
      double bd = std::numeric_limits<double>::max();
      for (int v : interior)
        if (double d = (s.mesh.point(VH(v)) - q).sqrnorm(); d < bd) bd = d, best = v;
      roots.push_back(best);
    }
    Context ctx{s.to_input, side.value};
    std::vector<ShortestPathTree> trees;
    for (int r : roots) trees.push_back(shortestPathTree(s.mesh, r, basis.value.edge_class));
    auto cands = candidates(s.mesh, basis.value.edge_class, trees, size_t(std::max(8, options.classified)), true);
    if (cands.empty()) return R::failure(which + "no non-separating loop avoids the boundaries and earlier cuts");
    std::sort(cands.begin(), cands.end(), [&](const Candidate& a, const Candidate& b) {
      return (a.centroid - ref.centroid).norm() < (b.centroid - ref.centroid).norm();
    });
    Candidate& c = cands.front();
    kindOf(c, ctx);
    double d1 = (c.centroid - ref.centroid).norm();
    if (d1 > 0.1 * diag)
      return R::failure(which + "no loop near it (nearest centroid " + std::to_string(d1) + " away, diagonal " +
                        std::to_string(diag) + ")");
    // Loops of the same class through other roots are alternatives, not rivals.
    auto rival = std::find_if(cands.begin(), cands.end(), [&](const Candidate& k) { return k.cls != c.cls; });
    if (rival != cands.end()) {
      double d2 = (rival->centroid - ref.centroid).norm();
      if (d2 < 1.25 * d1)
        return R::failure(which + "ambiguous: two loops of different classes are almost as near (centroids " +
                          std::to_string(d1) + " and " + std::to_string(d2) + " away)");
    }
    if (ref.kind != LoopKind::Unknown && c.kind != ref.kind)
      return R::failure(which + "the nearest loop is a " + loopKindName(c.kind) + ", the reference's is a " +
                        loopKindName(ref.kind));
    loops.push_back(record(mesh, s, c));
    auto next = cutStep(std::move(s), c.loop);
    if (!next) return R::failure(which + next.error);
    s = std::move(next.value);
  }
  return finish(std::move(loops), std::move(s), genus, boundaries, who);
}

}  // namespace isoquad
