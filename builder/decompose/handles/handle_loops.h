#pragma once
// Handle loops (paper: "Feature-aware cuboid decomposition", input 2 of Algorithm 1): g simple,
// pairwise disjoint, non-separating, geometrically short loops; cutting along them leaves a
// genus-0 surface with 2g+b boundaries.
//
// Greedy, one loop per step on the mesh cut so far: a tree–cotree basis fixes Z2 classes
// (homology.h); from several roots (farthest-point samples) every non-tree edge whose
// fundamental cycle has a non-zero class is a non-separating loop through that root
// (Erickson & Whittlesey: the shortest such loop through a root is among these). The
// shortest loop of each class is kept, the few shortest classes are classified handle/tunnel,
// the shortest handle is taken (or the shortest of any kind; also when none of the tried
// classes is a handle: its kind is recorded), tightened by re-rooting at its
// own vertices, and the mesh is cut along it. Loops run along mesh EDGES (first version;
// design decision 1 wants surface curves: the loops are returned as SurfaceCurves through
// their vertices, not shortened across faces).
#include <memory>
#include <string>
#include <vector>

#include "mesh/tri_mesh.h"
#include "surface/result.h"
#include "surface/surface_point.h"

namespace isoquad {

// Paper: a handle loop spans a disk inside the solid, a tunnel loop a disk outside it.
enum class LoopKind { Unknown, Handle, Tunnel };

struct HandleLoopOptions {
  int roots = 8;               // farthest-point-sampled roots per step
  int classified = 6;          // shortest classes tried per step (classified in length order)
  bool prefer_handles = true;  // take the shortest handle; false: the shortest loop of any kind
  int tighten_rounds = 3;      // re-rootings at the chosen loop's vertices
};

struct HandleLoop {
  std::vector<int> vertices;  // input-mesh vertices, in order (closing edge implied)
  SurfaceCurve curve;         // the closed curve through them (on the input mesh)
  LoopKind kind = LoopKind::Unknown;
  std::vector<Vec3> points;   // their positions: the descriptor replay matches against
  Vec3 centroid{0, 0, 0};     // length-weighted
  double length = 0;
};

struct HandleLoops {
  std::vector<HandleLoop> loops;  // in the order they were cut
  TriMesh cut;                    // the input cut along every loop: genus 0, 2g+b boundaries
  std::vector<int> cut_to_input;  // cut-mesh vertex -> input vertex
};

// Decides handle/tunnel for loops on one surface (the solid it bounds, holes filled) by
// linking numbers with the surface's homology basis pushed off to either side (see
// handle_loops_side.cpp). Built once per input mesh.
class LoopSideTest {
 public:
  struct Impl;
  // Returns the test for the solid bounded by `mesh` (its tree–cotree basis, outward normals).
  static Result<LoopSideTest> build(const TriMesh& mesh);
  // Returns Handle if the edge cycle (vertices of the mesh given to build) pushed inwards links
  // no outward-pushed generator, Tunnel if pushed outwards it links no inward one, else Unknown.
  LoopKind classify(const std::vector<int>& loop) const;

 private:
  std::shared_ptr<const Impl> impl_;
};

// Returns the handle loops of `mesh` (one face-connected component), verified: after the cuts
// the mesh is genus 0 with 2g+b boundaries, else an error saying what was found.
Result<HandleLoops> handleLoops(const TriMesh& mesh, const HandleLoopOptions& options = {});
// Returns the loops of `reference` found again on `mesh` (another instance of the family):
// for each reference loop in order, candidates through roots near it, the one nearest by
// centroid; error naming `instance` when the genus differs, no candidate is near, the match is
// ambiguous (another class almost as near) or its kind differs.
Result<HandleLoops> replayHandleLoops(const TriMesh& mesh, const std::vector<HandleLoop>& reference,
                                      const std::string& instance, const HandleLoopOptions& options = {});
// Returns `mesh` cut along the simple closed edge cycle `loop` (its vertices duplicated, the
// copy taking the faces left of the loop's direction); `to_parent` maps new vertices to old.
// Error if a loop vertex is on the boundary or consecutive vertices share no edge.
Result<TriMesh> cutAlongLoop(const TriMesh& mesh, const std::vector<int>& loop, std::vector<int>& to_parent);
// Returns the name of a loop kind ("handle", "tunnel", "unknown").
const char* loopKindName(LoopKind kind);

}  // namespace isoquad
