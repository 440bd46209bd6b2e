#pragma once
// A homology basis of a triangulated surface by tree–cotree decomposition (Eppstein 2003;
// Erickson & Whittlesey 2005): a shortest-path tree T from a root vertex, a spanning tree C of
// the dual graph using no edge of T, and the 2g edges in neither; each leftover edge closes one
// generator loop through T.
//
// Boundaries: every boundary loop is closed by a virtual dual node (a "hole face"), so the
// basis is that of the hole-filled closed surface: 2g loops, none homologous to a sum of
// boundary loops (the b-1 boundary classes are the boundary loops themselves and are not
// returned). Every generator is non-separating. Shortest paths leave boundary vertices only
// when no other path exists, so generators stay off the boundary where the mesh allows.
#include <cstdint>
#include <vector>

#include "mesh/tri_mesh.h"
#include "surface/result.h"
#include "surface/surface_point.h"

namespace isoquad {

// A shortest-path tree on the mesh edges (Dijkstra on edge lengths). Paths are ordered first
// by how many boundary vertices they pass through (not counting their ends), then by length.
struct ShortestPathTree {
  int root = -1;
  std::vector<double> dist;          // per vertex: length of the tree path from the root
  std::vector<int> parent_halfedge;  // per vertex: halfedge parent -> vertex; -1 at the root
  std::vector<int> depth;            // per vertex: edges on the tree path
  std::vector<int> boundary_hops;    // per vertex: boundary vertices the tree path passes through
  std::vector<uint64_t> cls;         // per vertex: homology class of the tree path (see below)
};

struct HomologyBasis {
  int root = -1;
  int genus = 0;
  std::vector<std::vector<int>> loops;  // 2g simple vertex cycles (the closing edge is implied)
  std::vector<int> edges;               // per loop: its leftover edge (not in T, not dual to C)
  std::vector<double> lengths;          // per loop: 3D length
  std::vector<SurfaceCurve> curves;     // per loop: the closed curve through its vertices
  // Per mesh edge: bit l set if the edge is crossed by dual cycle l (leftover edge l plus its
  // path in C). The parity of crossings is a Z2 homology invariant of any closed edge path,
  // and the 2g dual cycles pair non-degenerately with H1, so a cycle's XOR of these masks is
  // zero exactly when it is null-homologous (separating) on the hole-filled surface.
  std::vector<uint64_t> edge_class;
};

// Returns the shortest-path tree from `root`; `edge_class` (may be empty) fills `cls`.
ShortestPathTree shortestPathTree(const TriMesh& mesh, int root, const std::vector<uint64_t>& edge_class);
// Returns the simple cycle that edge `edge` (not a tree edge) closes: tree path from the lowest
// common ancestor of its ends to one end, the edge, and back (the shared stem from the root is
// dropped: it is traversed twice and changes neither homology nor the cut).
std::vector<int> treeCycle(const TriMesh& mesh, const ShortestPathTree& tree, int edge);
// Returns the 2g tree–cotree generators rooted at vertex `root`; error if the mesh is not
// compact, not one face-connected component, the root is invalid, or g > 32.
Result<HomologyBasis> homologyBasis(const TriMesh& mesh, int root);
// Returns the Z2 homology class (bitmask over the basis' dual cycles) of a closed vertex cycle
// (0 means null-homologous on the hole-filled surface); error if two consecutive vertices share no edge.
Result<uint64_t> cycleClass(const TriMesh& mesh, const std::vector<uint64_t>& edge_class, const std::vector<int>& loop);
// Returns true if cutting the mesh along the closed edge cycle leaves its faces in more than
// one piece (faces are connected across every edge not on the cycle); error if two
// consecutive vertices share no edge.
Result<bool> separates(const TriMesh& mesh, const std::vector<int>& loop);
// Returns the 3D length of a closed vertex cycle.
double cycleLength(const TriMesh& mesh, const std::vector<int>& loop);

}  // namespace isoquad
