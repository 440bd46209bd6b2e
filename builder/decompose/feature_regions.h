#pragma once
// Feature regions (design brief, decision 7): the surface cut along curves (its sharp
// curves, later also layout arcs) into connected regions, each classified by its topology:
// a disk, an annulus, a pant (three loops) or more loops.
#include <string>
#include <vector>

#include "decompose/loops.h"
#include "decompose/region_kind.h"
#include "surface/cut.h"
#include "util/result.h"

namespace isoquad {

struct RegionLoop {
  std::vector<int> vertices;  // region-patch vertices in boundary-halfedge order
  int mesh_loop = -1;         // the MeshLoop it runs along, or -1 when it is made of cut arcs
};

struct Region {
  int patch = -1;                 // index into the cut's patches
  std::vector<RegionLoop> loops;  // its boundary loops
  long euler = 0;
  RegionKind kind;
};

struct FeatureRegions {
  CutMesh cut;
  std::vector<Region> regions;  // one per patch of the cut
};

// Returns `mesh` cut along `curves` into regions, their loops identified with `loops` (a loop
// lies along MeshLoop k when k is the only loop through every one of its vertices: corner
// loops share their sides).
Result<FeatureRegions> featureRegions(const TriMesh& mesh, const std::vector<MeshLoop>& loops,
                                      const std::vector<SurfaceCurve>& curves);
// Returns one line per region: its kind and the loops bounding it.
std::vector<std::string> describeRegions(const FeatureRegions& r, const std::vector<MeshLoop>& loops);

}  // namespace isoquad
