#pragma once
// Internal to the transport: a mesh's feature regions (cut along its sharp curves) with the
// loops that bound them in one orientation per loop, so that the reference's and an
// instance's regions pair by key (loop id, side) and their loops run the same way round.
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "decompose/feature_regions.h"
#include "decompose/loops.h"
#include "mesh/sharp_features.h"
#include "surface/result.h"

namespace isoquad::transport {

// A loop's vertices on the original mesh with arc length: s[i] at vertices[i], s[0] = 0.
struct LoopParam {
  std::vector<int> vertices;
  std::vector<double> s;
  double length = 0;
  std::unordered_map<int, int> at;  // vertex -> index
  std::vector<int> corners;         // indices into vertices, in loop order (corner loops only)
  Vec3 vector_area{0, 0, 0};        // (1/2) sum of x_i x x_(i+1): tells the direction of a loop whose sides agree
};

// Returns the loop's parameterisation on `mesh`.
LoopParam loopParam(const TriMesh& mesh, const MeshLoop& loop);
// Returns the arc length along the loop of p (a loop vertex or a point on a loop edge), -1 if p is not on it.
double arcLength(const TriMesh& mesh, const LoopParam& loop, const SurfacePoint& p);
// Returns the point at arc length s (taken modulo the length) on the loop.
SurfacePoint pointAt(const TriMesh& mesh, const LoopParam& loop, double s);

struct RegionInfo {
  std::vector<int> loops;  // mesh loop ids, in the region's loop order
  std::vector<int> sign;   // +1 when the region's boundary walks the loop in its vertex order
  std::vector<std::pair<int, int>> key;  // sorted (loop, sign): pairs reference and instance regions
  std::string name;        // for messages: "region i (kind, loops ...)"
  std::unordered_map<int, int> patch_vertex;  // original vertex -> vertex of the region's patch
};

struct RegionSet {
  std::vector<MeshLoop> loops;
  std::vector<LoopParam> params;   // per loop
  FeatureRegions split;            // the mesh cut along its sharp curves; region i = split.regions[i]
  std::vector<RegionInfo> regions;
  std::vector<int> face_region;    // original face -> region
};

// Returns the original vertex of vertex v of region r's patch, -1 when it is not a mesh vertex.
int vertexOriginal(const RegionSet& s, int region, int v);
// Returns the original face of face f of region r's patch.
int faceOriginal(const RegionSet& s, int region, int f);

// Returns the regions of `mesh`. With `reference`, the loops are matched to its ids
// (matchLoops) and each closed sharp curve is turned to run as the reference's does (the
// region on its left bounded by the same loops); error naming what differs.
Result<RegionSet> regionSet(TriMesh& mesh, const FeatureOptions& features, const RegionSet* reference);

}  // namespace isoquad::transport
