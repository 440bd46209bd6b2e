#pragma once
// Direct layout of a disk region without corners (issue 7, item 5; the paper's pants step
// does not apply to chi = 1): the O-grid. Four nodes on the boundary loop, four inner nodes,
// a central patch and four patches around it. The inner nodes have valence 3: they are the
// layout's irregular nodes (chi = 1 needs a valence deficit of 4 quarter turns).
//
// Built in the MVC map of the disk onto the unit circle (square_map.h), for a deep disk
// composed with the Moebius automorphism of the unit disk that moves its deepest point to the
// centre (so the central patch sits on a cup's apex on every instance): the inner nodes sit
// at radius `inner` on the rays through the rim nodes' images, the arcs are straight uv
// segments pulled back onto the surface (UvLocator::inverse_segment).
#include <array>
#include <optional>
#include <vector>

#include "mesh/tri_mesh.h"
#include "surface/result.h"
#include "surface/surface_point.h"

namespace isoquad {

// What a family records for one disk so every instance places its nodes alike: a world
// direction from the loop's centroid (projected onto the loop's plane on an instance) that
// gives the first rim node, the others at 90, 180, 270 degrees around the loop's normal; and
// the inner nodes' radius in the circle map; whether the circle map is recentred on the
// disk's deepest point (farthest from the rim's plane: a cup's apex).
// A disk whose rim has 4 corners (a B-Rep face) is one patch instead: `corners` holds their
// world positions (empty for an O-grid), an instance's corners are matched to them.
struct DiskFrame {
  Vec3 axis{0, 0, 0};
  double inner = 0;
  bool centre_deepest = false;
  std::vector<Vec3> corners;
};

struct OGrid {
  std::array<SurfacePoint, 4> rim;     // on the disk's boundary, in the loop's order
  std::array<SurfacePoint, 4> inner;   // corners of the central patch; inner[k] on rim[k]'s ray
  std::array<SurfaceCurve, 4> sides;   // inner[k] -> inner[k+1]
  std::array<SurfaceCurve, 4> spokes;  // inner[k] -> rim[k]
  DiskFrame frame;                     // the frame used (chosen when none was given)
};

// Returns the O-grid of `disk` (one boundary loop, `loop` its vertices in boundary order);
// with no `recorded` frame it chooses one (axis: the loop's longest principal direction;
// recentred when the disk is deeper than a quarter of the rim's mean radius; inner radius:
// the central patch gets about a fifth of the surface area); error when the
// mesh is not a disk, a rim ray misses the loop or a pulled-back segment leaves the domain.
Result<OGrid> oGridLayout(const TriMesh& disk, const std::vector<int>& loop, const std::optional<DiskFrame>& recorded);

// Returns the 4 corner vertices among `corners` that lie on `loop`, in the loop's order: from
// the first in loop order, or with `recorded` corner positions, corner k nearest recorded[k];
// error unless exactly 4 lie on the loop and (with a record) they match one to one in order.
Result<std::array<int, 4>> rimCorners(const TriMesh& mesh, const std::vector<int>& loop, const std::vector<int>& corners,
                                      const std::vector<Vec3>& recorded);

// Returns the points where the loop meets the rays from its centroid at 0, 90, 180, 270
// degrees from `axis` projected onto the loop's plane (normal: the loop's area vector, so the
// turn follows the loop's direction): the loop-node rule of decompose/loop_nodes.h with the
// four directions of one recorded axis. Error when the axis is (nearly) normal to the loop or
// the loop is not star-shaped around its centroid.
Result<std::array<SurfacePoint, 4>> loopFrameNodes(const TriMesh& mesh, const std::vector<int>& loop, const Vec3& axis);

}  // namespace isoquad
