#pragma once
// Combinatorial facts about a QuadMesh (quads and leftover triangles): edges, valences,
// boundary, and the defects that make a mesh non-conforming or inconsistently oriented.
#include "quads/quad_mesh.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace isoquad {

struct QuadTopology {
  std::vector<uint32_t> valence;      // distinct edges at each vertex
  std::vector<uint8_t> on_boundary;   // 1 if the vertex is on an edge used by one face
  size_t used_vertices = 0;           // vertices referenced by some face
  size_t faces = 0;                   // quads + triangles
  size_t edges = 0, boundary_edges = 0;
  size_t nonmanifold_edges = 0;       // used by more than two faces
  size_t misoriented_edges = 0;       // two faces walk the edge in the same direction
  size_t degenerate_faces = 0;        // a face repeating a vertex or out of range
  // V - E + F over the used vertices.
  long euler() const;
  // True when every edge has one or two faces, oriented consistently, with no degenerate face.
  bool conforming() const;
};

// The topology of the mesh's faces (edge list built by sorting, 16 bytes per face side).
QuadTopology analyzeQuadTopology(const QuadMesh& mesh);

}  // namespace isoquad
