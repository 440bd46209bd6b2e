#pragma once
// Internal to the transport: how a reference loop corresponds to the instance's. Anchors are
// the loop's corners (matched exactly) and the ends of the cut paths (each an instance vertex);
// between anchors, normalised arc length. A loop without corners turns by a rotation first:
// the one that best aligns the loop's shape with the reference loop's (centred, sampled by arc
// length), so a twisting loop carries its anchors along.
#include <unordered_map>
#include <vector>

#include "transport/region_chart.h"
#include "transport/region_set.h"

namespace isoquad::transport {

struct LoopAnchor {
  double s = 0;      // arc length on the reference loop
  int vertex = -1;   // the reference vertex there
  int corner = -1;   // index among the loop's corners, or -1 for a cut end
};
using LoopAnchors = std::vector<LoopAnchor>;

// Returns per loop its anchors on the reference, ordered by arc length: corners and the ends of
// every region's cut paths.
std::vector<LoopAnchors> referenceAnchors(const RegionSet& s, const std::vector<std::vector<CutPath>>& paths);
// Returns the loop's shape: points at equal arc-length steps, centred on their mean.
std::vector<Vec3> loopSamples(const TriMesh& mesh, const LoopParam& loop);

struct LoopMap {
  std::vector<double> ref_s, inst_s;  // anchors: reference arc length -> instance arc length
  std::vector<double> back_from, back_to;  // the same anchors ordered by instance arc length (for toReference)
  double ref_length = 0, inst_length = 0;
  double rotation = 0;                // turns, loops without corners
  std::unordered_map<int, int> vertex;  // reference anchor vertex -> instance vertex

  double toInstance(double s) const;
  double toReference(double s) const;
  int instanceVertex(int reference_vertex) const;
};

// Returns the correspondence of reference loop `ref` with instance loop `inst`; error when two
// anchors land on one instance vertex or their order differs. `rotation`, when given, replaces
// the shape alignment (turns) for a loop without corners.
Result<LoopMap> mapLoop(const TriMesh& instance, const LoopParam& ref, const LoopParam& inst, const LoopAnchors& anchors,
                        const std::vector<Vec3>& ref_samples, const double* rotation = nullptr);
// Returns the rotation (turns) that best aligns the instance loop's shape with the reference's.
double alignLoop(const TriMesh& instance, const LoopParam& inst, const std::vector<Vec3>& ref_samples);

}  // namespace isoquad::transport
