#pragma once
// Edge adjacency of a polygon soup: which faces use each undirected edge, and in which
// direction. The checks and the orientation repair both need it before any mesh exists; the
// family's first pass (family/family_check.h) takes the soup's counts and topology from it.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "mesh/polygon_soup.h"

namespace isoquad {

class SoupEdges {
 public:
  explicit SoupEdges(const PolygonSoup& soup);
  // Returns the faces using edge {a, b} (empty if none).
  const std::vector<int>& faces(int a, int b) const;
  // Returns +1 if face f goes a -> b, -1 if b -> a, 0 if it has no such edge.
  int direction(int f, int a, int b) const;
  // Calls fn(a, b, faces) once per undirected edge (a < b).
  template <class Fn> void forEach(Fn fn) const {
    for (const auto& [key, fs] : map_) fn(int(key >> 32), int(key & 0xffffffffu), fs);
  }
  size_t size() const { return map_.size(); }

 private:
  static uint64_t key(int a, int b);
  const PolygonSoup& soup_;
  std::unordered_map<uint64_t, std::vector<int>> map_;
  std::vector<int> empty_;
};

// Counts and topology of a soup as read, without checks or a half-edge mesh: cheap enough to run
// on every instance of a family before any meshing.
struct SoupTopology {
  size_t vertices = 0;            // used by some face
  size_t faces = 0, edges = 0;
  size_t invalid_faces = 0;       // with a vertex index outside the points (left out of the rest)
  size_t boundary_edges = 0;      // used by one face
  size_t nonmanifold_edges = 0;   // used by three or more faces
  int components = 0;             // vertex-connected
  size_t boundary_loops = 0;      // connected pieces of the boundary edges
  long euler = 0;                 // V - E + F
};

// Returns the counts and topology of `soup`.
SoupTopology soupTopology(const PolygonSoup& soup);

}  // namespace isoquad
