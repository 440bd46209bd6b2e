#pragma once
// Internal to the general construction: one feature region opened into a disk along cut
// paths that join its loops between existing nodes (a tree: b - 1 paths for b loops), mapped
// onto the unit circle (MVC, Floater: convex boundary => bijective), so that a straight
// segment between two points of the disk is a curve inside the region, and two such segments
// meet only where they do in the disk.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "decompose/feature_regions.h"
#include "decompose/general/layout_sink.h"
#include "decompose/loops.h"
#include "surface/point_location.h"

namespace isoquad::general {

struct RegionDisk {
  const TriMesh* input = nullptr;
  const FeatureRegions* regions = nullptr;
  int region = -1;
  std::vector<std::vector<int>> cut_paths;  // as input vertices, each from a node to a node
  CutMesh cut;                              // the region's patch cut along them: patch 0 is the disk
  std::vector<int> input_vertex;            // per disk vertex: its input vertex (-1 when none)
  std::vector<int> boundary;                // disk boundary vertices, counter-clockwise with the faces
  std::vector<Eigen::Vector2d> uv;          // per disk vertex, on the unit circle's disk
  std::unique_ptr<UvLocator> locator;
  // A flat region (every face normal within half a degree of their mean): the disk drawn in the
  // region's plane as well, where a straight segment between two nodes is the shortest curve
  // (the disk's two copies of a cut path overlap there).
  bool planar = false;
  Vec3 plane_u{0, 0, 0}, plane_w{0, 0, 0};  // the plane's axes: a point x is at (x | u, x | w)
  std::vector<Eigen::Vector2d> plane_uv;
  std::unique_ptr<UvLocator> plane_locator;

  const TriMesh& disk() const { return cut.patches[0].mesh; }
  // Returns a point (curve) of the disk as a point (curve) of the input mesh.
  SurfacePoint toInput(const SurfacePoint& p) const;
  SurfaceCurve toInput(const SurfaceCurve& c) const;
};

// Returns region `region` opened into a disk and mapped; `where` names it in errors (no interior
// path between two loops, the cut not a disk, a flipped map). A path runs between nodes when
// one does; else (a band one triangle wide whose nodes share no edge) between any vertices of
// the two loops, whose ends become nodes.
Result<std::unique_ptr<RegionDisk>> regionDisk(const TriMesh& input, const FeatureRegions& regions, int region,
                                               const std::vector<MeshLoop>& loops, LayoutSink& nodes, const std::string& where);

}  // namespace isoquad::general
