#pragma once
// The leg branches' arcs of the four-cuboid by the paper's Step 3 [B] ("Feature-aware cuboid
// decomposition"): the set D of feature boundary points (4 on each leg's loop B1, B2) mapped
// into U_3, paired there with the junction squares' corners by v, and each arc the pulled-back
// straight segment (partial line inverse mapping). Used by the "paper-maps" construction
// (pant_feature_curves.h); the harmonic-lines route leaves these arcs to the annulus template.
//
// Which map: P_k removes branch k, so B1's branch lies in P_2 and P_3, B2's in P_1 and P_3.
// U_3 holds both legs (u: 0 on B1, 1 on B2) and its seam runs B1 -> hub square -> B2, so it
// crosses W_S1 and W_S2 on their hub pieces only: the X- square's corners c0, n4, n5, c3 (and
// the X+ square's c1, n6, n7, c2) lie on one side of it, in order along v (checked). U_1's seam
// starts on W_S1's filled hole and meets W_S2 wherever it reaches it: on the T-shape it leaves
// the hole under the cuboid, between the bottom edges' ends (pant_feature_curves.h), so it would
// cross W_S2's free side and split the X+ corners between the square's two sides; U_2 alike for
// B1. So U_3 alone is used and U_2 still feeds nothing (not tried: reasoning, not measured).
//
// D: no feature point lies on an arm end or a smooth leg, so D comes from a rule. On the
// reference D_i is where the iso-v line of U_3 through its corner meets the loop (the point of
// B_k at the corner's v: the arcs are then gradient lines of u near the legs, like the annulus
// template's gradient arcs); each D_i is recorded as a world direction from the loop's centroid
// (loop_nodes.h, the annulus template's loop-node rule), and every instance (the reference too)
// places D at the recorded directions, so D lands on corresponding points across a CAD family.
// Replaced / not done: U_3 keeps the fill triangles in its solve (the hub square's corners lie
// on the fill's rim; with the fill removed they would sit on the square's sides y = 0, 1 and the
// iso-v rule would put c0's and c3's D points both at the seam's start); an arc entering the
// fill is refused, not rerouted.
#include <array>
#include <string>
#include <vector>

#include "decompose/pant_four_cuboid.h"
#include "decompose/pant_unit_maps.h"
#include "mesh/tri_mesh.h"
#include "surface/result.h"
#include "surface/surface_point.h"

namespace isoquad {

// The cuboid nodes each leg's branch arcs start from: the X- square's (B1), the X+ square's (B2).
constexpr std::array<std::array<int, 4>, 2> kLegCorners{{{0, 4, 5, 3}, {1, 6, 7, 2}}};

struct LegBranchArcs {
  std::array<std::array<SurfacePoint, 4>, 2> d;     // D on B1, B2: d[k][i] pairs with node kLegCorners[k][i]
  std::array<std::array<SurfaceCurve, 4>, 2> arcs;  // from node kLegCorners[k][i] to d[k][i], on the pant
  std::array<std::vector<Vec3>, 2> directions;      // D's world directions (loop-node rule), to record
};

// Returns the legs' branch arcs of `cuboid` (nodes 0-7, on `pant`) in U_3 = `u3` (hubCylinderMap of the pant
// itself: sharp hub); `recorded` (per leg 4 directions, or empty on the reference) places D; error naming the
// leg and the check that fails (corner or D order along v, D off its side, an arc entering the fill or crossing).
Result<LegBranchArcs> legBranchArcs(const TriMesh& pant, const HubCylinderMap& u3, const std::vector<int>& b1,
                                    const std::vector<int>& b2, const FourCuboid& cuboid,
                                    const std::array<std::vector<Vec3>, 2>& recorded);
// Returns legBranchArcs with U_3 on P_3 = `p3` (the pant cut along the hub square without the hub's branch:
// smooth hub; cylinderBeyond).
Result<LegBranchArcs> legBranchArcs(const TriMesh& pant, const BranchCylinderMap& p3, const std::vector<int>& b1,
                                    const std::vector<int>& b2, const FourCuboid& cuboid,
                                    const std::array<std::vector<Vec3>, 2>& recorded);
// Returns cuboid with the branch arcs appended: D as leg_nodes (node 8 + 4k + i), arcs kLegCorners[k][i] -> it,
// and D's directions in leg_directions.
FourCuboid withBranchArcs(FourCuboid cuboid, const LegBranchArcs& legs);

}  // namespace isoquad
