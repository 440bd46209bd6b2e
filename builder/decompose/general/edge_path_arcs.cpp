#include "decompose/general/edge_path_arcs.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace isoquad::general {

namespace {

using OpenMesh::VertexHandle;

Vec3 at(const TriMesh& m, int v) { return m.point(VertexHandle(v)); }

// A midpoint within this fraction of an edge's end is put on that end: a node a hair from a
// vertex that other arcs pass through would cut a sliver off there (and the layout's patch
// beside it would lose the node as a corner); a tenth of an edge moves no arc visibly.
constexpr double kAtEnd = 0.1;

}  // namespace

int EdgePathArcs::find(const std::vector<int>& vertices) const {
  std::vector<int> back(vertices.rbegin(), vertices.rend());
  auto it = key_.find(std::min(vertices, back));
  return it == key_.end() ? -1 : it->second;
}

int EdgePathArcs::add(std::vector<int> vertices, int from, int to, bool sharp) {
  if (int k = find(vertices); k >= 0) return k;
  std::vector<int> back(vertices.rbegin(), vertices.rend());
  key_[std::min(vertices, back)] = int(arcs_.size());
  EdgePathArc a;
  a.vertices = std::move(vertices);
  a.from = from, a.to = to, a.sharp = sharp;
  arcs_.push_back(std::move(a));
  return int(arcs_.size()) - 1;
}

void EdgePathArcs::subdivide(const TriMesh& mesh, LayoutSink& sink) {
  for (EdgePathArc& a : arcs_) {
    const auto& v = a.vertices;
    double total = 0;
    for (size_t i = 0; i + 1 < v.size(); ++i) total += (at(mesh, v[i + 1]) - at(mesh, v[i])).norm();
    size_t k = 0;
    double t = 0, s = 0;
    for (; k + 1 < v.size(); ++k) {
      const double l = (at(mesh, v[k + 1]) - at(mesh, v[k])).norm();
      if (s + l >= total / 2 || k + 2 == v.size()) {
        t = l > 0 ? std::clamp((total / 2 - s) / l, 0.0, 1.0) : 0.0;
        break;
      }
      s += l;
    }
    if (t > 1 - kAtEnd) ++k, t = 0;
    if (t < kAtEnd) t = 0;
    a.mid_segment = k, a.mid_t = t;
    std::vector<int> head(v.begin(), v.begin() + long(k) + 1), tail(v.begin() + long(k) + (t > 0 ? 1 : 0), v.end());
    SurfacePoint mid;
    if (t == 0) {
      mid = SurfacePoint::at_vertex(VertexHandle(v[k]));
    } else {
      auto h = mesh.find_halfedge(VertexHandle(v[k]), VertexHandle(v[k + 1]));
      auto e = mesh.edge_handle(h);
      const bool along = mesh.from_vertex_handle(mesh.halfedge_handle(e, 0)).idx() == v[k];
      mid = SurfacePoint::on_edge(e, along ? t : 1 - t);
    }
    a.mid = sink.addNode(mid, a.sharp);
    SurfaceCurve c1 = curve_from_vertices(head, false), c2 = curve_from_vertices(tail, false);
    if (t > 0) c1.points.push_back(mid), c2.points.insert(c2.points.begin(), mid);
    a.halves[0] = int(sink.curves().arcs.size()), a.halves[1] = a.halves[0] + 1;
    sink.addArc(std::move(c1), a.from, a.mid, a.sharp);
    sink.addArc(std::move(c2), a.mid, a.to, a.sharp);
  }
}

namespace {

// Arc length from L[0] to L[i] for every i, and the loop's length at index n.
std::vector<double> arcLengths(const TriMesh& mesh, const std::vector<int>& L) {
  const size_t n = L.size();
  std::vector<double> s(n + 1, 0.0);
  for (size_t i = 0; i < n; ++i) s[i + 1] = s[i] + (at(mesh, L[(i + 1) % n]) - at(mesh, L[i])).norm();
  return s;
}

}  // namespace

void placeLoopNodes(const TriMesh& mesh, const std::vector<MeshLoop>& loops, const std::vector<int>& corners,
                    const std::vector<std::vector<int>>& partners, int min_nodes, LayoutSink& sink) {
  const std::set<int> corner_set(corners.begin(), corners.end());
  std::vector<size_t> order(loops.size());
  for (size_t k = 0; k < loops.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return isCornerLoop(loops[a]) > isCornerLoop(loops[b]); });
  std::vector<char> done(loops.size(), 0);
  for (size_t li : order) {
    const MeshLoop& l = loops[li];
    const auto& L = l.vertices;
    const size_t n = L.size();
    const std::vector<double> s = arcLengths(mesh, L);
    std::vector<size_t> nodes;
    for (size_t i = 0; i < n; ++i)
      if (corner_set.count(L[i]) || sink.nodeAt(L[i]) >= 0) nodes.push_back(i);
    auto has = [&](size_t i) { return std::find(nodes.begin(), nodes.end(), i) != nodes.end(); };
    // The loop vertex nearest arc length x (modulo the length), not already a node (n: none).
    auto nearest = [&](double x) {
      x = std::fmod(std::fmod(x, s[n]) + s[n], s[n]);
      size_t best = n;
      double bd = INFINITY;
      for (size_t i = 0; i < n; ++i) {
        const double d = std::min(std::abs(s[i] - x), s[n] - std::abs(s[i] - x));
        if (d < bd && !has(i)) bd = d, best = i;
      }
      return best;
    };
    if (int(nodes.size()) < min_nodes) {
      std::vector<size_t> moved = nodes;
      for (int p : partners[li]) {
        if (!done[size_t(p)]) continue;
        for (int v : loops[size_t(p)].vertices) {
          if (sink.nodeAt(v) < 0) continue;
          size_t best = n;
          double bd = INFINITY;
          for (size_t i = 0; i < n; ++i)
            if (double d = (at(mesh, L[i]) - at(mesh, v)).norm(); d < bd) bd = d, best = i;
          if (best < n && std::find(moved.begin(), moved.end(), best) == moved.end()) moved.push_back(best);
        }
      }
      if (int(moved.size()) >= min_nodes) nodes = moved;
    }
    if (nodes.size() <= 1 && int(n) >= min_nodes) {
      // Evenly round the loop from its one node (or its first vertex).
      const double s0 = nodes.empty() ? 0.0 : s[nodes[0]];
      if (nodes.empty()) nodes.push_back(0);
      for (int k = 1; k < min_nodes; ++k)
        if (size_t i = nearest(s0 + s[n] * k / min_nodes); i < n) nodes.push_back(i);
    }
    while (int(nodes.size()) < min_nodes && nodes.size() < n) {
      std::sort(nodes.begin(), nodes.end());
      size_t gap = 0;
      double gl = -1;
      for (size_t k = 0; k < nodes.size(); ++k) {
        const size_t a = nodes[k], b = nodes[(k + 1) % nodes.size()];
        const double len = b > a ? s[b] - s[a] : s[n] - s[a] + s[b];
        if (len > gl) gl = len, gap = k;
      }
      const size_t i = nearest(s[nodes[gap]] + gl / 2);
      if (i >= n) break;
      nodes.push_back(i);
    }
    for (size_t i : nodes) sink.vertexNode(L[i], l.sharp);
    done[li] = 1;
  }
}

void loopPieces(const TriMesh& mesh, const std::vector<MeshLoop>& loops, double max_ratio, double max_turn, LayoutSink& sink,
                EdgePathArcs& arcs) {
  auto nodesOf = [&](const std::vector<int>& L) {
    std::vector<size_t> nodes;
    for (size_t i = 0; i < L.size(); ++i)
      if (sink.nodeAt(L[i]) >= 0) nodes.push_back(i);
    return nodes;
  };
  std::vector<double> lengths;
  for (const MeshLoop& l : loops) {
    const std::vector<double> s = arcLengths(mesh, l.vertices);
    const auto nodes = nodesOf(l.vertices);
    for (size_t k = 0; k < nodes.size(); ++k) {
      const size_t a = nodes[k], b = nodes[(k + 1) % nodes.size()];
      lengths.push_back(b > a ? s[b] - s[a] : s.back() - s[a] + s[b]);
    }
  }
  double limit = INFINITY;
  if (!lengths.empty() && max_ratio > 0) {
    std::nth_element(lengths.begin(), lengths.begin() + long(lengths.size() / 2), lengths.end());
    limit = max_ratio * lengths[lengths.size() / 2];
  }
  for (const MeshLoop& l : loops) {
    const auto& L = l.vertices;
    const size_t n = L.size();
    const std::vector<double> s = arcLengths(mesh, L);
    // The loop's turning (3D angle between consecutive edges) accumulated from vertex 0.
    std::vector<double> turn(n + 1, 0.0);
    for (size_t i = 0; i < n; ++i) {
      const Vec3 e0 = at(mesh, L[i]) - at(mesh, L[(i + n - 1) % n]), e1 = at(mesh, L[(i + 1) % n]) - at(mesh, L[i]);
      const double c = e0.norm() * e1.norm() > 0 ? std::clamp((e0 | e1) / (e0.norm() * e1.norm()), -1.0, 1.0) : 1.0;
      turn[i + 1] = turn[i] + std::acos(c);
    }
    const auto nodes = nodesOf(L);
    for (size_t k = 0; k < nodes.size(); ++k) {
      const size_t a = nodes[k], b = nodes[(k + 1) % nodes.size()];
      // Along the piece from a to b: arc length and the turning at its inner vertices.
      auto span = [&](const std::vector<double>& f, size_t i) { return i >= a ? f[i] - f[a] : f[n] - f[a] + f[i]; };
      const double len = span(s, b == a ? n : b);
      const double bent = span(turn, b == a ? n : b) - (turn[a + 1] - turn[a]);  // the node's own turn is no part of it
      const int by_length = std::isfinite(limit) ? int(std::ceil(len / limit)) : 1;
      const int by_turn = max_turn > 0 ? int(std::ceil(bent / max_turn - 1e-9)) : 1;
      const int parts = std::max(by_length, by_turn);
      for (int p = 1; p < parts; ++p) {
        // Evenly by turning where the turn asks for the split (the nodes go where the loop bends),
        // else evenly by length.
        const bool turning = by_turn > by_length;
        const double want = (turning ? bent : len) * p / parts;
        size_t best = a;
        double bd = INFINITY;
        for (size_t i = (a + 1) % n; i != b; i = (i + 1) % n) {
          const double x = turning ? span(turn, i) - (turn[a + 1] - turn[a]) + 0.5 * (turn[i + 1] - turn[i]) : span(s, i);
          if (double dd = std::abs(x - want); dd < bd) bd = dd, best = i;
        }
        if (best != a) sink.vertexNode(L[best], l.sharp);
      }
    }
  }
  for (const MeshLoop& l : loops) {
    const auto& L = l.vertices;
    const size_t n = L.size();
    const auto nodes = nodesOf(L);
    for (size_t k = 0; k < nodes.size(); ++k) {
      const size_t a = nodes[k], b = nodes[(k + 1) % nodes.size()];
      std::vector<int> piece{L[a]};
      for (size_t i = (a + 1) % n;; i = (i + 1) % n) {
        piece.push_back(L[i]);
        if (i == b) break;
      }
      arcs.add(std::move(piece), sink.nodeAt(L[a]), sink.nodeAt(L[b]), l.sharp);
    }
  }
}

}  // namespace isoquad::general
