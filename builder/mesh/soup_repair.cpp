#include "mesh/soup_repair.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <numeric>
#include <unordered_map>

#include "mesh/soup_topology.h"

namespace isoquad {
namespace {

int findRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// Keeps one point per class of `root` (the smallest index) and renumbers faces.
size_t compact(PolygonSoup& soup, std::vector<int>& root) {
  std::vector<int> new_index(soup.points.size(), -1);
  std::vector<Vec3> kept;
  for (size_t i = 0; i < soup.points.size(); ++i) {
    int r = findRoot(root, int(i));
    if (new_index[r] < 0) {
      new_index[r] = int(kept.size());
      kept.push_back(soup.points[r]);
    }
    new_index[i] = new_index[r];
  }
  for (auto& f : soup.faces)
    for (int& v : f) v = new_index[v];
  size_t removed = soup.points.size() - kept.size();
  soup.points = std::move(kept);
  return removed;
}

struct KeyHash {
  size_t operator()(const std::array<int64_t, 3>& k) const {
    uint64_t h = 1469598103934665603ull;
    for (int64_t v : k) h = (h ^ uint64_t(v)) * 1099511628211ull;
    return size_t(h);
  }
};

bool finite(const Vec3& p) { return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]); }

}  // namespace

size_t mergeVertices(PolygonSoup& soup, double tolerance) {
  const size_t n = soup.points.size();
  std::vector<int> root(n);
  std::iota(root.begin(), root.end(), 0);
  if (tolerance <= 0) {
    // Exact: key on the bit patterns (+0.0 for -0.0); non-finite points are never merged.
    std::unordered_map<std::array<int64_t, 3>, int, KeyHash> first;
    first.reserve(n);
    for (size_t i = 0; i < n; ++i) {
      if (!finite(soup.points[i])) continue;
      std::array<int64_t, 3> key;
      for (int a = 0; a < 3; ++a) {
        double c = soup.points[i][a] + 0.0;
        std::memcpy(&key[a], &c, 8);
      }
      auto [it, fresh] = first.emplace(key, int(i));
      if (!fresh) root[i] = it->second;
    }
    return compact(soup, root);
  }
  // Tolerance: a grid of cells `tolerance` wide; neighbours are in the 27 surrounding cells.
  std::unordered_map<std::array<int64_t, 3>, std::vector<int>, KeyHash> cells;
  auto cellOf = [&](const Vec3& p) {
    std::array<int64_t, 3> k;
    for (int a = 0; a < 3; ++a)
      k[a] = int64_t(std::clamp(std::floor(p[a] / tolerance), -4.0e18, 4.0e18));
    return k;
  };
  for (size_t i = 0; i < n; ++i)
    if (finite(soup.points[i])) cells[cellOf(soup.points[i])].push_back(int(i));
  const double tol2 = tolerance * tolerance;
  for (size_t i = 0; i < n; ++i) {
    const Vec3& p = soup.points[i];
    if (!finite(p)) continue;
    auto c = cellOf(p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = cells.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == cells.end()) continue;
          for (int j : it->second) {
            if (j <= int(i) || (soup.points[j] - p).sqrnorm() > tol2) continue;
            int a = findRoot(root, int(i)), b = findRoot(root, j);
            if (a != b) root[std::max(a, b)] = std::min(a, b);
          }
        }
  }
  return compact(soup, root);
}

size_t removeUnreferencedVertices(PolygonSoup& soup) {
  std::vector<char> used(soup.points.size(), 0);
  for (const auto& f : soup.faces)
    for (int v : f) used[v] = 1;
  std::vector<int> new_index(soup.points.size(), -1);
  std::vector<Vec3> kept;
  for (size_t i = 0; i < soup.points.size(); ++i)
    if (used[i]) {
      new_index[i] = int(kept.size());
      kept.push_back(soup.points[i]);
    }
  for (auto& f : soup.faces)
    for (int& v : f) v = new_index[v];
  size_t removed = soup.points.size() - kept.size();
  soup.points = std::move(kept);
  return removed;
}

size_t triangulatePolygons(PolygonSoup& soup) {
  size_t split = 0;
  std::vector<std::vector<int>> out;
  out.reserve(soup.faces.size());
  for (auto& f : soup.faces) {
    if (f.size() == 3) {
      out.push_back(std::move(f));
      continue;
    }
    ++split;
    for (size_t i = 1; i + 1 < f.size(); ++i) out.push_back({f[0], f[i], f[i + 1]});
  }
  soup.faces = std::move(out);
  return split;
}

size_t removeIndexDegenerateFaces(PolygonSoup& soup) {
  size_t before = soup.faces.size();
  soup.faces.erase(std::remove_if(soup.faces.begin(), soup.faces.end(),
                                  [](const std::vector<int>& f) {
                                    for (size_t i = 0; i < f.size(); ++i)
                                      for (size_t j = i + 1; j < f.size(); ++j)
                                        if (f[i] == f[j]) return true;
                                    return false;
                                  }),
                   soup.faces.end());
  return before - soup.faces.size();
}

size_t removeDuplicateFaces(PolygonSoup& soup) {
  std::map<std::vector<int>, int> seen;
  std::vector<std::vector<int>> out;
  for (auto& f : soup.faces) {
    std::vector<int> key = f;
    std::sort(key.begin(), key.end());
    if (seen.emplace(std::move(key), 1).second) out.push_back(std::move(f));
  }
  size_t removed = soup.faces.size() - out.size();
  soup.faces = std::move(out);
  return removed;
}

size_t orientConsistently(PolygonSoup& soup, bool& orientable) {
  orientable = true;
  SoupEdges edges(soup);
  const size_t nf = soup.faces.size();
  std::vector<int> comp(nf, -1);
  std::vector<char> flip(nf, 0);
  size_t flipped = 0;
  for (size_t seed = 0; seed < nf; ++seed) {
    if (comp[seed] >= 0) continue;
    // Breadth-first over two-face edges: a neighbour must traverse the shared edge the other
    // way, so it is flipped iff it lists the edge in the same direction (after its own flip).
    std::vector<int> members{int(seed)};
    comp[seed] = int(seed);
    bool ok = true;
    for (size_t k = 0; k < members.size(); ++k) {
      int f = members[k];
      const auto& fv = soup.faces[f];
      for (size_t i = 0; i < fv.size(); ++i) {
        int a = fv[i], b = fv[(i + 1) % fv.size()];
        const auto& inc = edges.faces(a, b);
        if (inc.size() != 2) continue;
        int g = inc[0] == f ? inc[1] : inc[0];
        bool same_dir = edges.direction(g, a, b) == (flip[f] ? -1 : 1);
        char want = same_dir ? 1 : 0;
        if (comp[g] < 0) {
          comp[g] = int(seed);
          flip[g] = want;
          members.push_back(g);
        } else if (flip[g] != want) {
          ok = false;
        }
      }
    }
    if (!ok) {
      orientable = false;
      for (int f : members) flip[f] = 0;
      continue;
    }
    // A closed component should enclose positive volume (normals outward).
    bool closed = true;
    double volume = 0;
    for (int f : members) {
      const auto& fv = soup.faces[f];
      for (size_t i = 0; i < fv.size(); ++i)
        if (edges.faces(fv[i], fv[(i + 1) % fv.size()]).size() != 2) closed = false;
      for (size_t i = 1; i + 1 < fv.size(); ++i) {
        const Vec3 &p = soup.points[fv[0]], &q = soup.points[fv[i]], &r = soup.points[fv[i + 1]];
        double v = OpenMesh::dot(p, OpenMesh::cross(q, r)) / 6.0;
        volume += flip[f] ? -v : v;
      }
    }
    if (closed && volume < 0)
      for (int f : members) flip[f] = !flip[f];
  }
  for (size_t f = 0; f < nf; ++f)
    if (flip[f]) {
      std::reverse(soup.faces[f].begin(), soup.faces[f].end());
      ++flipped;
    }
  return flipped;
}

}  // namespace isoquad
