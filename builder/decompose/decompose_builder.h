#pragma once
// The builder behind decomposeReference / decomposeReplay (decompose.h), private to
// builder/decompose: one object per mesh, choosing (reference) or replaying (instance) every
// combinatorial decision. It dispatches each region to a construction (region_layout.h) and is
// the only code that turns the constructions' pieces into layout nodes and arcs. Its phases
// live in one file each: decompose.cpp (run, loops-n and genus-g regions, committing pieces),
// decompose_pants.cpp (pant regions: hub choice, scheme), decompose_corners.cpp (corner loops,
// layouts without pants), decompose_annuli.cpp (the annuli, in waves). Data flows one way
// through run(): loops -> regions -> per-region constructions -> annuli.
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "decompose/decompose.h"
#include "decompose/feature_regions.h"
#include "decompose/region_layout.h"
#include "surface/cut.h"

namespace isoquad::detail {

class Builder {
 public:
  Builder(TriMesh& mesh, const DecomposeOptions& o, const DecompositionRecord* rec)
      : mesh_(mesh), opt_(o), rec_(rec), tol_(1e-7 * boundingBoxDiagonal(mesh)) {}
  Result<LayoutCurves> run();
  // The regions where several constructions applied (reference), as far as run() got.
  const std::vector<RegionChoice>& choices() const { return choices_; }

 private:
  // decompose.cpp
  static std::vector<std::pair<std::vector<int>, int>> regionsByLoops(const FeatureRegions& regions, RegionClass cls);
  Status cutIntoPants(const FeatureRegions& regions);
  Status genusRegions(const FeatureRegions& regions);
  void addCycle(SurfaceCurve on_input, bool handle);
  Status nameCycleLoops(FeatureRegions& r) const;
  bool isSharp(int id) const { return id >= 0 && size_t(id) < loops_.size() && loops_[size_t(id)].sharp; }
  static std::string join(const std::vector<RegionKind>& v);
  int addNode(const SurfacePoint& p, bool sharp);
  void addArc(SurfaceCurve c, int from, int to, bool sharp);
  std::string loopName(int id) const;
  // Reference: the scheme named `names[0]` (the template's) unless the options force another
  // of `names` for region g (key from its kind and sorted loop ids); the choice is recorded.
  Result<std::string> regionScheme(const Region& g, const std::string& name, const std::vector<std::string>& names);
  std::string unusedRegionConstruction() const;
  // What a construction sees of region g (its patch in `regions`).
  RegionInput inputFor(const FeatureRegions& regions, const Region& g, const std::string& name, size_t index) const;
  // Runs construction c and commits its pieces; the new pieces' node ids are returned.
  Result<std::vector<int>> apply(Construction c, const RegionInput& in, RegionPieces* kept = nullptr);
  // Turns pieces on region g's patch into layout nodes and arcs; returns the node ids.
  std::vector<int> commit(const RegionInput& in, RegionPieces& p);
  void hubPieces(const MeshLoop& loop, const std::array<int, 4>& nodes);
  int cornerNode(int v);
  void sideArc(std::vector<int> side, bool sharp);
  std::set<int> cornerNodeIds() const;

  // decompose_pants.cpp
  Result<int> chooseHub(const Region& g, size_t pant_index) const;
  Status pants(const FeatureRegions& regions, std::vector<char>& hub_used);
  Status cutPant(const FeatureRegions& regions, const Region& g, size_t k, const std::string& name, std::vector<char>& hub_used);
  void recordPant(const PantChoice& c);
  int nearestLoop(const Vec3& p) const;
  std::vector<Vec3> featurePointsOf(int hub);
  std::string unusedFeaturePoint() const;

  // decompose_corners.cpp
  Status cornerRegions(const FeatureRegions& fr) const;
  void cornerNodes();
  std::optional<Status> directLayout(const FeatureRegions& regions);

  // decompose_annuli.cpp
  std::vector<std::pair<int, int>> nodesOnLoop(const TriMesh& m, const std::vector<int>& loop) const;
  Status annuli();
  // One wave: true when some annulus or face was processed (go again), false when none is left.
  Result<bool> annuliWave(const FeatureRegions& fr);

  TriMesh& mesh_;
  const DecomposeOptions& opt_;
  const DecompositionRecord* rec_;
  double tol_;
  std::vector<MeshLoop> loops_;
  std::vector<int> corners_;  // feature-graph corners of the input
  std::vector<SurfaceCurve> open_sharp_;  // its open sharp curves (corner to corner)
  std::map<int, int> corner_node_;        // input vertex -> node (cornerNode)
  std::set<std::vector<int>> sides_;      // arcs along loops between corners, as vertex lists (sideArc)
  size_t levels_used_ = 0;             // replay: pant_levels taken so far
  std::vector<SurfaceCurve> cycles_;  // loop L + k: cycle k of the pants decompositions, on the input
  std::set<int> cycle_square_;        // cycles that are a pant's hub square (their nodes are given to the other side)
  std::vector<Vec3> cycle_centroids_;
  std::vector<double> cycle_lengths_;
  std::vector<Vec3> cycle_areas_;   // vector area of cycle k as run on the input (handle_sides.h)
  std::vector<char> cycle_handle_;  // cycle k is a handle loop: its two sides are loops L + k and L + C + k
  std::vector<char> feature_used_;     // per config feature point: a pant's hub took it
  std::vector<RegionChoice> choices_;  // regions with several applicable constructions (reference)
  LayoutCurves out_;
};

}  // namespace isoquad::detail
