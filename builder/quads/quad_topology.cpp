#include "quads/quad_topology.h"

#include <algorithm>
#include <utility>

namespace isoquad {

long QuadTopology::euler() const {
  return static_cast<long>(used_vertices) - static_cast<long>(edges) + static_cast<long>(faces);
}

bool QuadTopology::conforming() const {
  return nonmanifold_edges == 0 && misoriented_edges == 0 && degenerate_faces == 0;
}

QuadTopology analyzeQuadTopology(const QuadMesh& mesh) {
  const size_t nv = mesh.positions.size();
  QuadTopology t;
  t.valence.assign(nv, 0);
  t.on_boundary.assign(nv, 0);
  t.faces = mesh.quads.size() + mesh.triangles.size();
  // Each face side as (undirected key, walked low->high); sorting groups the uses of an edge.
  std::vector<std::pair<uint64_t, bool>> sides;
  sides.reserve(4 * mesh.quads.size() + 3 * mesh.triangles.size());
  std::vector<uint8_t> used(nv, 0);
  auto addFace = [&](const uint32_t* f, int n) {
    for (int k = 0; k < n; ++k)
      for (int m = k + 1; m < n; ++m)
        if (f[k] == f[m] || f[k] >= nv) {
          ++t.degenerate_faces;
          return;
        }
    if (f[n - 1] >= nv) {
      ++t.degenerate_faces;
      return;
    }
    for (int k = 0; k < n; ++k) {
      uint32_t a = f[k], b = f[(k + 1) % n];
      used[a] = 1;
      uint64_t lo = std::min(a, b), hi = std::max(a, b);
      sides.push_back({(lo << 32) | hi, a < b});
    }
  };
  for (const auto& q : mesh.quads) addFace(q.data(), 4);
  for (const auto& f : mesh.triangles) addFace(f.data(), 3);
  std::sort(sides.begin(), sides.end());
  for (size_t i = 0; i < sides.size();) {
    size_t j = i;
    int forward = 0;
    while (j < sides.size() && sides[j].first == sides[i].first) forward += sides[j++].second;
    const size_t uses = j - i;
    const uint32_t a = static_cast<uint32_t>(sides[i].first >> 32);
    const uint32_t b = static_cast<uint32_t>(sides[i].first & 0xffffffffu);
    ++t.edges;
    ++t.valence[a];
    ++t.valence[b];
    if (uses == 1) {
      ++t.boundary_edges;
      t.on_boundary[a] = t.on_boundary[b] = 1;
    } else if (uses > 2) {
      ++t.nonmanifold_edges;
    } else if (forward != 1) {
      ++t.misoriented_edges;
    }
    i = j;
  }
  t.used_vertices = static_cast<size_t>(std::count(used.begin(), used.end(), 1));
  return t;
}

}  // namespace isoquad
