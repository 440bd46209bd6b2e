#pragma once
// Internal to the transport: how a reference loop corresponds to the instance's. Anchors are
// the loop's corners (matched exactly) and the ends of the cut paths (each an instance vertex);
// between anchors, normalised arc length. A loop without corners turns by a rotation first: the
// one that keeps its points' world directions, or (an option) where its shape tells one (an
// elliptic or lobed loop) the one that fits the shape turned with it, so a twisting section
// carries its points along.
#include <optional>
#include <unordered_map>
#include <vector>

#include <Eigen/Dense>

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
// Returns the loop's shape: points at equal arc-length steps, centred on their mean (`centre`,
// when given, receives it).
std::vector<Vec3> loopSamples(const TriMesh& mesh, const LoopParam& loop, Vec3* centre = nullptr);

// The affine map x -> [x 1] map that best carries the part's corners (reference position,
// instance position; each once) onto the instance's: where a corner-free loop starts its correspondence (a
// circle's own image does not tell how it turned; the part round it does).
struct PartAffine {
  Eigen::Matrix<double, 4, 3> map;
};
// Fitted to pairs of points (the corners, or loop points): empty with fewer than four pairs or
// all in one plane.
std::optional<PartAffine> partAffine(const std::vector<std::pair<Vec3, Vec3>>& corners);

// Two closed curves sampled alike (centred; sample i + shift of y against sample i of ref):
// returns the shift (in samples, fractional) by the curves' shapes: the minimum, downhill from
// `fallback`, of the residual of y turned (about ref's normal) and scaled onto ref, where it fits
// clearly better than at `fallback` (fully when the fallback's residual is twice that minimum's
// or more, not at all below 1.5 times, in proportion between); else `fallback`. `told`, when
// given, receives how far the shape decided (0: not at all, 1: fully).
double alignShift(const std::vector<Vec3>& y, const std::vector<Vec3>& ref, double fallback, double* told = nullptr);

// Per reference sample i, the fractional index into y of its counterpart (about i + shift): y
// turned and scaled onto ref as alignShift's fit at `shift`, each ref sample's nearest point on
// it, the offsets from i + shift smoothed to their first two harmonics round the curve (a turned
// squeezed section's points move by angles that vary as cos 2 theta); i + shift itself when the
// result would not run round in order.
std::vector<double> curveCorrespondence(const std::vector<Vec3>& y, const std::vector<Vec3>& ref, double shift);

struct LoopMap {
  std::vector<double> ref_s, inst_s;  // anchors: reference arc length -> instance arc length
  std::vector<double> back_from, back_to;  // the same anchors ordered by instance arc length (for toReference)
  double ref_length = 0, inst_length = 0;
  double rotation = 0;                // turns, loops without corners
  std::unordered_map<int, int> vertex;  // reference anchor vertex -> instance vertex
  std::vector<double> cut_end_image;    // per cut-end anchor, its image's arc length before it took the nearest vertex
  bool exact_images = false;            // those images follow from the part's corners (not from a shape alignment)

  double toInstance(double s) const;
  double toReference(double s) const;
  int instanceVertex(int reference_vertex) const;
};

// Returns the correspondence of reference loop `ref` with instance loop `inst`; error when two
// anchors land on one instance vertex or their order differs. A loop without corners follows
// the part's affine map when given (each point where that map sends it, on the instance loop,
// in proportion to how well the map explains the loop), else alignLoop's rotation, then arc length.
Result<LoopMap> mapLoop(const TriMesh& instance, const LoopParam& ref, const LoopParam& inst, const LoopAnchors& anchors,
                        const std::vector<Vec3>& ref_samples, const Vec3& ref_centre, const PartAffine* part = nullptr,
                        bool by_shape = false);
// Returns the rotation (turns: the instance arc length, over its length, where the reference loop
// starts): by position (world directions), or with `by_shape` by shape where the shape tells it
// (alignShift).
double alignLoop(const TriMesh& instance, const LoopParam& inst, const std::vector<Vec3>& ref_samples, bool by_shape = false);

}  // namespace isoquad::transport
