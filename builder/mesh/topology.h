#pragma once
// Topology of a built triangle mesh: counts, components, boundary loops, Euler characteristic
// and genus (chi = sum over components of 2 - 2g - b, for orientable surfaces).
#include <vector>

#include "mesh/tri_mesh.h"

namespace isoquad {

struct BoundaryLoop {
  size_t edges = 0;
  double length = 0;
  int first_vertex = -1;  // a vertex on the loop, to locate it
};

struct Topology {
  size_t vertices = 0, edges = 0, faces = 0;
  int components = 0;
  std::vector<BoundaryLoop> boundaries;  // longest first
  long euler = 0;    // V - E + F
  long genus = 0;    // summed over components
  bool orientable = true;
};

// Returns the number of face-connected components; `component[f]` gets each face's (0-based,
// in order of first face).
int faceComponents(const TriMesh& mesh, std::vector<int>& component);
// Returns the boundary loops of `mesh` (as half-edge cycles), longest first.
std::vector<BoundaryLoop> boundaryLoops(const TriMesh& mesh);
// Returns V, E, F, components, boundary loops, chi and genus; `orientable` is recorded as
// given (the soup checks decide it: a built OpenMesh mesh is always oriented).
Topology computeTopology(const TriMesh& mesh, bool orientable = true);

}  // namespace isoquad
