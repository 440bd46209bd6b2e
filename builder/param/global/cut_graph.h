#pragma once
// The cut that makes a mesh a disk for a seamless parameterization (issue 15, item 2): a
// tree-cotree cut through the cones of a cross field. A dual spanning tree over the faces
// (breadth first) combs the field -- each face's representative d1 is chosen so it does not
// turn across a tree edge -- and the primal edges the tree does not cross, pruned of branches
// that dangle at non-cone vertices, are the cut: every cone, every boundary loop joined to the
// others, and 2g loops round the handles (Erickson and Whittlesey 2005, "Greedy optimal
// homotopy and homology generators", the tree-cotree of Eppstein 2003). The cut mesh's
// vertices are wedges: the corners round a vertex between two cut (or boundary) edges.
#include <array>
#include <vector>

#include "field/cross_field.h"
#include "mesh/tri_mesh.h"
#include "surface/result.h"

namespace isoquad {

// A maximal chain of interior cut edges between two nodes of the cut graph (cones, branch
// points, points where the cut meets the boundary). Across it the parameterizations of its
// two sides differ by one rotation and one translation:
//   uv(right) = R^k uv(left) + t,   R = rotation by +90deg in the uv plane, (u, v) -> (-v, u)
// "left" is the face of each of `halfedges` (they run from `start` to `end` with the left face
// on their left), "right" the face of their opposites.
struct CutArc {
  std::vector<int> halfedges;
  int start = -1, end = -1;  // node vertices (equal for a loop)
  int k = 0;                 // quarter turns, 0..3
};

struct CutGraph {
  std::vector<char> cut;        // per edge: 1 on an arc (boundary edges are not arcs, 0)
  std::vector<int> arc_of_edge; // per edge: its arc, -1 off the cut
  std::vector<CutArc> arcs;
  // Per face: quarter turns q_f of the combed representative, d1_f = Rot(q_f * 90deg) u_f.
  std::vector<int> comb;
  std::vector<Vec3> d1, d2;     // per face: the combed frame, d2 = n x d1
  std::vector<int> tree_parent_edge;  // per face: the dual tree edge to its parent, -1 at the root
  // Wedges: per halfedge with a face, the wedge of its corner at from_vertex (-1 for boundary
  // halfedges); per wedge, its vertex.
  std::vector<int> corner_wedge;
  std::vector<int> wedge_vertex;
  // Cones: interior vertices round which the combed field turns by a non-whole number of
  // turns (index4 mod 4 != 0), and every vertex the field's report lists with a non-zero
  // index (boundary corners included). Sorted.
  std::vector<int> cones;
  std::vector<int> nodes;       // node vertices of the cut graph, sorted
  int genus = 0, boundary_loops = 0;
};

// The cut of `mesh` for `field` (computeCrossField's, on the same mesh). Errors: a field of
// the wrong size, a mesh in several pieces, matchings that turn round a vertex the field's
// report does not list as singular (or the other way round).
Result<CutGraph> cutThroughCones(const TriMesh& mesh, const CrossField& field);

// R^k applied to (u, v), k taken mod 4.
inline std::array<double, 2> rotateQuarter(int k, std::array<double, 2> uv) {
  switch (((k % 4) + 4) % 4) {
    case 1: return {-uv[1], uv[0]};
    case 2: return {-uv[0], -uv[1]};
    case 3: return {uv[1], -uv[0]};
    default: return uv;
  }
}

}  // namespace isoquad
