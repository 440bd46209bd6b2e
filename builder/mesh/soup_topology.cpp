#include "mesh/soup_topology.h"

#include <algorithm>
#include <numeric>

namespace isoquad {

uint64_t SoupEdges::key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (uint64_t(uint32_t(a)) << 32) | uint32_t(b);
}

SoupEdges::SoupEdges(const PolygonSoup& soup) : soup_(soup) {
  map_.reserve(soup.faces.size() * 2);
  for (size_t f = 0; f < soup.faces.size(); ++f) {
    const auto& fv = soup.faces[f];
    for (size_t i = 0; i < fv.size(); ++i) {
      auto& list = map_[key(fv[i], fv[(i + 1) % fv.size()])];
      if (list.empty() || list.back() != int(f)) list.push_back(int(f));
    }
  }
}

const std::vector<int>& SoupEdges::faces(int a, int b) const {
  auto it = map_.find(key(a, b));
  return it == map_.end() ? empty_ : it->second;
}

int SoupEdges::direction(int f, int a, int b) const {
  const auto& fv = soup_.faces[f];
  for (size_t i = 0; i < fv.size(); ++i) {
    int u = fv[i], w = fv[(i + 1) % fv.size()];
    if (u == a && w == b) return 1;
    if (u == b && w == a) return -1;
  }
  return 0;
}

namespace {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int v) {
    while (parent[size_t(v)] != v) v = parent[size_t(v)] = parent[size_t(parent[size_t(v)])];
    return v;
  }
  void join(int a, int b) { parent[size_t(find(a))] = find(b); }
};

}  // namespace

SoupTopology soupTopology(const PolygonSoup& soup) {
  SoupTopology t;
  const size_t n = soup.points.size();
  std::vector<char> used(n, 0);
  UnionFind all(n), boundary(n);
  std::vector<char> on_boundary(n, 0);
  for (const auto& fv : soup.faces) {
    if (fv.empty()) continue;
    if (std::any_of(fv.begin(), fv.end(), [&](int v) { return v < 0 || size_t(v) >= n; })) {
      ++t.invalid_faces;
      continue;
    }
    ++t.faces;
    for (int v : fv) used[size_t(v)] = 1, all.join(v, fv[0]);
  }
  SoupEdges edges(soup);
  t.edges = edges.size();
  edges.forEach([&](int a, int b, const std::vector<int>& fs) {
    if (a < 0 || size_t(b) >= n) return;  // an invalid face's edge (counted above)
    if (fs.size() >= 3) ++t.nonmanifold_edges;
    if (fs.size() != 1) return;
    ++t.boundary_edges;
    boundary.join(a, b);
    on_boundary[size_t(a)] = on_boundary[size_t(b)] = 1;
  });
  for (size_t v = 0; v < n; ++v) {
    if (!used[v]) continue;
    ++t.vertices;
    t.components += all.find(int(v)) == int(v);
    t.boundary_loops += on_boundary[v] && boundary.find(int(v)) == int(v);
  }
  t.euler = long(t.vertices) - long(t.edges) + long(t.faces);
  return t;
}

}  // namespace isoquad
