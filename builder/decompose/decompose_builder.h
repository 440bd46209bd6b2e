#pragma once
// The builder behind decomposeReference / decomposeReplay (decompose.h), private to
// builder/decompose: one object per mesh, choosing (reference) or replaying (instance) every
// combinatorial decision. Its phases live in one file each: decompose.cpp (loops, regions,
// loops-n and genus-g regions, nodes and arcs), decompose_pants.cpp (pant regions),
// decompose_corners.cpp (corner loops, layouts without pants), decompose_annuli.cpp (the
// annuli, in waves). Data flows one way through run(): loops -> regions -> per-region
// templates -> annuli.
#include <array>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "decompose/decompose.h"
#include "decompose/feature_regions.h"
#include "surface/cut.h"

namespace isoquad::detail {

class Builder {
 public:
  Builder(TriMesh& mesh, const DecomposeOptions& o, const DecompositionRecord* rec)
      : mesh_(mesh), opt_(o), rec_(rec), tol_(1e-7 * boundingBoxDiagonal(mesh)) {}
  Result<LayoutCurves> run();

 private:
  // decompose.cpp: loops, regions, loops-n and genus-g regions, nodes and arcs.
  static std::vector<std::pair<std::vector<int>, int>> regionsByLoops(const FeatureRegions& regions, RegionClass cls);
  std::string cutIntoPants(const FeatureRegions& regions);
  std::string sectorRegion(const FeatureRegions& regions, const Region& g, const std::string& where, const SectorsRecord* rec);
  void addCycle(SurfaceCurve on_input, bool handle);
  std::string genusRegions(const FeatureRegions& regions);
  std::string nameCycleLoops(FeatureRegions& r) const;
  bool isSharp(int id) const { return id >= 0 && size_t(id) < loops_.size() && loops_[size_t(id)].sharp; }
  static std::string join(const std::vector<RegionKind>& v);
  int addNode(const SurfacePoint& p, bool sharp);
  void addArc(SurfaceCurve c, int from, int to, bool sharp);
  std::string loopName(int id) const;

  // decompose_pants.cpp: pant regions (hub choice, four-cuboid, hub-ring, corner hub).
  int chooseHub(const Region& g, size_t pant_index, std::string& error) const;
  void hubPieces(const MeshLoop& loop, const std::array<int, 4>& nodes);
  std::string pants(const FeatureRegions& regions, std::vector<char>& hub_used);
  std::string cornerHubPant(const FeatureRegions& regions, const Region& g, const RegionLoop& hl, int hub,
                            const std::vector<const RegionLoop*>& others, const std::string& name, bool grid);
  int nearestLoop(const Vec3& p) const;
  std::vector<Vec3> featurePointsOf(int hub);
  std::string unusedFeaturePoint() const;
  std::string cyclePant(const FeatureRegions& regions, const Region& g, size_t k, const std::string& name,
                        std::vector<char>& hub_used);

  // decompose_corners.cpp: corner loops and the layouts without pants (disk, torus).
  std::string cornerRegions(const FeatureRegions& fr) const;
  void cornerNodes();
  int cornerNode(int v);
  void sideArc(const std::vector<int>& loop, int a, int b, bool sharp);
  std::optional<std::string> directLayout(const FeatureRegions& regions);
  std::string cornerPatch(const std::optional<DiskFrame>& frame);
  std::string torus();
  std::string splitCornerPatch(const CutMesh& cut, int patch, const std::vector<int>& loop,
                               const std::vector<std::pair<int, int>>& found, const std::string& where);

  // decompose_annuli.cpp: the annuli, in waves (corner transfer).
  std::vector<std::pair<int, int>> nodesOnLoop(const TriMesh& m, const std::vector<int>& loop) const;
  static bool isBoundaryLoop(const RegionLoop& l, const std::vector<MeshLoop>& loops);
  static bool landingsCrowded(const TriMesh& m, const std::vector<int>& loop, const std::vector<SurfacePoint>& points);
  Result<std::vector<Vec3>> recordedDirections(int id, size_t count) const;
  std::string arcsAcross(const CutMesh& cut, int patch, const std::vector<SurfacePoint>& near, const std::vector<int>& near_ids,
                         std::vector<SurfacePoint> far, std::vector<int> far_ids, std::vector<Vec3>* far_dirs,
                         const std::string& where, bool far_sharp = false, bool in_order = false);
  std::string annuli();
  std::string annuliWave(const FeatureRegions& fr);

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
  LayoutCurves out_;
};

}  // namespace isoquad::detail
