#pragma once
// A layout embedded on a mesh: the mesh cut along the layout curves into patches (each a disk
// with four corner nodes), the QuadLayout read off the cut (arcs = patch sides between corner
// nodes, boundary arcs included), and per patch the MVC map onto the unit square (corner k
// at the k-th square corner, sides by arc length) with its inverse by point location.
//
// Numbering is fixed by the node numbering alone, so every instance whose curves have the
// same nodes gets the same layout graph: arcs sorted by (smaller node, larger node), directed
// from the smaller; patches sorted by their corner nodes, corner 0 the smallest node.
#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "decompose/decompose.h"
#include "layout/quad_layout.h"
#include "surface/cut.h"
#include "surface/point_location.h"
#include "surface/result.h"
#include "surface/square_map.h"

namespace isoquad {

struct EmbeddedLayout {
  QuadLayout layout;                    // counts not set
  CutMesh cut;
  std::vector<int> cut_patch;           // layout patch -> patch of the cut
  std::vector<int> node_refined;        // layout node -> its vertex of cut.refined
  std::vector<PlanarMap> maps;          // per layout patch
  std::vector<std::unique_ptr<UvLocator>> locators;  // per layout patch, over cut.patches[cut_patch[p]]
  size_t flipped = 0;                   // flipped triangles over all patch maps (0 for a bijective map)

  // Returns patch p's inverse map (u, v) -> 3D point; it throws LayoutError outside the domain.
  std::function<Vec3(double, double)> patchMap(int p) const;
};

// Returns the layout of `curves` on `mesh` with its patch maps; error naming the patch when a
// patch is not a disk with four corners, two arcs join the same two nodes, or a map fails.
Result<std::shared_ptr<EmbeddedLayout>> embedLayout(const TriMesh& mesh, const LayoutCurves& curves);

}  // namespace isoquad
