#pragma once
// Loops of a mesh that the layout must contain: the input's boundary loops, its closed
// sharp curves and the closed chains of open sharp curves through corners (a B-Rep face's
// rim on a box: a "corner loop", its corners marked). Each gets an id; on another instance of the family the loops are matched to
// the reference's ids by nearest centroid and length (the loops of a CAD family move, never
// swap; concentric loops, a rim around a bore, share a centroid and differ in size).
#include <string>
#include <unordered_map>
#include <vector>

#include "mesh/sharp_features.h"
#include "mesh/tri_mesh.h"
#include "surface/result.h"
#include "surface/surface_point.h"

namespace isoquad {

struct MeshLoop {
  bool sharp = false;         // a closed sharp curve or a corner loop (else a boundary loop of the input)
  std::vector<int> vertices;  // in order; a boundary loop runs along its boundary halfedges
  Vec3 centroid{0, 0, 0};     // length-weighted
  double length = 0;
  // Corner loop only: its feature-graph corners in loop order (vertices[0] == corners[0]) and
  // their positions (kept in the record: an instance's corners are matched to them).
  std::vector<int> corners;
  std::vector<Vec3> corner_points;
};

// Length-weighted centroid and length of a closed polyline: how loops are measured and matched.
struct LoopShape {
  Vec3 centroid{0, 0, 0};
  double length = 0;
};
// Returns the shape of the closed polyline through `points` (centroid 0 when its length is 0).
LoopShape closedPolylineShape(const std::vector<Vec3>& points);
// Returns the shape of the closed loop through vertices `loop` of `mesh`.
LoopShape loopShape(const TriMesh& mesh, const std::vector<int>& loop);

// Returns whether the loop is a chain of open sharp curves through corners.
inline bool isCornerLoop(const MeshLoop& l) { return !l.corner_points.empty(); }
// Returns the part of closed vertex loop `loop` from vertex a to the next occurrence of b (after a).
std::vector<int> loopPiece(const std::vector<int>& loop, int a, int b);

// Returns the boundary loops, closed sharp curves and corner loops of `mesh`, in a fixed order
// (boundaries as boundary_loops() finds them, closed sharp curves, corner loops). Corner loops
// are the rims of the regions the open sharp curves bound: each side of each open curve is
// walked with the region on its left, turning at every vertex to the next feature edge.
// Error on a dangling open curve (its two sides on one rim), a rim mixing open sharp curves
// with boundary edges, or a rim through a corner twice.
Result<std::vector<MeshLoop>> meshLoops(const TriMesh& mesh, const FeatureGraph& features);
// Returns, per reference loop r, the index of the candidate nearest to it by centroid distance
// plus |length difference| / 2 pi, among candidates of the same kind (kinds empty: all one
// kind). Where one candidate is the nearest to two reference loops, the one-to-one matching of
// least total cost, if no loop's cost in it exceeds its radius (length / 2 pi); else an error
// naming the candidate.
Result<std::vector<int>> matchByCentroidAndLength(const std::vector<Vec3>& centroids, const std::vector<double>& lengths,
                                                  const std::vector<Vec3>& ref_centroids,
                                                  const std::vector<double>& ref_lengths,
                                                  const std::vector<int>& kinds = {}, const std::vector<int>& ref_kinds = {});
// Returns the loops reordered so that loop i is the one matching reference loop i (same kind,
// matchByCentroidAndLength), a corner loop's corners (and vertices) rotated so that corner k
// is the one nearest the reference's corner k; error naming what differs when counts, kinds,
// the matching or the corners' order disagree.
Result<std::vector<MeshLoop>> matchLoops(std::vector<MeshLoop> loops, const std::vector<MeshLoop>& reference);
// Returns the loop as a closed surface curve through its vertices.
SurfaceCurve loopCurve(const MeshLoop& loop);
// Returns p's position along a closed loop of n vertices whose vertex -> index map is `at`
// (loop vertex k at k, a point on the edge from vertex k to vertex k+1 at k + t), or -1 when
// p is not on the loop.
double loopPosition(const TriMesh& m, const std::unordered_map<int, int>& at, size_t n, const SurfacePoint& p);

}  // namespace isoquad
