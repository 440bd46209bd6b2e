#pragma once
// Loops of a mesh that the layout must contain: the input's boundary loops and its closed
// sharp curves. Each gets an id; on another instance of the family the loops are matched to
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
  bool sharp = false;         // a closed sharp curve (else a boundary loop of the input)
  std::vector<int> vertices;  // in order; a boundary loop runs along its boundary halfedges
  Vec3 centroid{0, 0, 0};     // length-weighted
  double length = 0;
};

// Returns the boundary loops and closed sharp curves of `mesh`, in a fixed order (boundaries
// as boundary_loops() finds them, then sharp curves); error on an open sharp curve or a corner
// (feature graphs with corners have no template yet).
Result<std::vector<MeshLoop>> meshLoops(const TriMesh& mesh, const FeatureGraph& features);
// Returns, per reference loop r, the index of the candidate nearest to it by centroid distance
// plus |length difference| / 2 pi, among candidates of the same kind (kinds empty: all one
// kind); error naming the candidate when it is the nearest to two reference loops.
Result<std::vector<int>> matchByCentroidAndLength(const std::vector<Vec3>& centroids, const std::vector<double>& lengths,
                                                  const std::vector<Vec3>& ref_centroids,
                                                  const std::vector<double>& ref_lengths,
                                                  const std::vector<int>& kinds = {}, const std::vector<int>& ref_kinds = {});
// Returns the loops reordered so that loop i is the one matching reference loop i (same kind,
// matchByCentroidAndLength); error naming what differs when counts, kinds or the matching disagree.
Result<std::vector<MeshLoop>> matchLoops(std::vector<MeshLoop> loops, const std::vector<MeshLoop>& reference);
// Returns the loop as a closed surface curve through its vertices.
SurfaceCurve loopCurve(const MeshLoop& loop);
// Returns p's position along a closed loop of n vertices whose vertex -> index map is `at`
// (loop vertex k at k, a point on the edge from vertex k to vertex k+1 at k + t), or -1 when
// p is not on the loop.
double loopPosition(const TriMesh& m, const std::unordered_map<int, int>& at, size_t n, const SurfacePoint& p);

}  // namespace isoquad
