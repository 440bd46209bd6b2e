#pragma once
// The branch cuboids' side arcs of the four-cuboid by the paper's Step 3 [B] ("Feature-aware
// cuboid decomposition"): the set D of feature boundary points (4 on a branch's loop) mapped
// into a map U_k whose patch holds that branch, paired there with the junction square's
// corners by v, each arc the pulled-back straight segment (partial line inverse mapping). Used
// by the "paper-maps" construction (pant_feature_curves.h); the harmonic-lines route leaves
// these arcs to the annulus template, and so does paper-maps for a sharp hub's branch (the
// T-shape's branch arm: another feature region, not part of the pant).
//
// Which map: P_k removes branch k, so B1's branch lies in P_2 and P_3, B2's in P_1 and P_3,
// the hub's in P_1 and P_2. The legs use U_3: it holds both (u: 0 on B1, 1 on B2) and its seam
// runs B1 -> hub square -> B2, so it crosses W_S1 and W_S2 on their hub pieces only and the
// X- square's corners c0, n4, n5, c3 (the X+ square's c1, n6, n7, c2) lie on one side of it, in
// order along v (checked). U_1's seam starts on W_S1's filled hole and meets W_S2 wherever it
// reaches it: on the T-shape it leaves the hole under the cuboid, between the bottom edges'
// ends (pant_feature_curves.h), so it would cross W_S2's free side and split the X+ corners
// (reasoning, not tried). A smooth hub's branch uses U_2 (u: 0 on the hub, 1 on B1): its seam
// runs hub -> W_S2's hole, whose rim holds the hub piece c1-c2, so c2, c3, c0, c1 lie in order
// along v (checked); U_1 would serve alike, U_2 is taken so that Step 2 for k = 2 feeds the
// layout (U_1 feeds the bottom edges, U_3 the legs).
//
// D: no feature point lies on an arm end or a smooth pant's loops, so D comes from a rule. On
// the reference D_i is where the iso-v line of the map through its corner meets the loop (the
// loop's point at the corner's v: near the loop the arc then follows a gradient line of u, like
// the annulus template's gradient arcs); each D_i is recorded as a world direction from the
// loop's centroid (loop_nodes.h, the annulus template's loop-node rule), and every instance (the
// reference too) places D at the recorded directions, so D lands on corresponding points across
// a CAD family. Tried and dropped: for n4-n7, D on the line of the bottom edge through the
// corner (line-line intersection): the same SJ on the T-shape, larger drift at the arm ends.
// Replaced / not done: the maps keep the fill triangles in their solve (the square's corners lie
// on the fill's rim; with the fill removed they would sit on the square's sides y = 0, 1 and the
// iso-v rule would put two D points at the seam's start); an arc entering the fill is refused,
// not rerouted.
#include <array>
#include <string>
#include <vector>

#include "decompose/cuboid/pant_four_cuboid.h"
#include "decompose/cuboid/pant_unit_maps.h"
#include "mesh/tri_mesh.h"
#include "surface/result.h"
#include "surface/surface_point.h"

namespace isoquad {

// The cuboid nodes each branch's arcs start from, in order along v: the X- square's (B1), the
// X+ square's (B2), the hub square's (the hub's branch).
constexpr std::array<std::array<int, 4>, 3> kBranchCorners{{{0, 4, 5, 3}, {1, 6, 7, 2}, {2, 3, 0, 1}}};

struct BranchArcs {
  int branch = 0;                      // 0: B1, 1: B2, 2: the hub (kBranchCorners)
  std::array<SurfacePoint, 4> d;       // D on the branch's loop: d[i] pairs with node kBranchCorners[branch][i]
  std::array<SurfaceCurve, 4> arcs;    // from node kBranchCorners[branch][i] to d[i], on the pant
  std::vector<Vec3> directions;        // D's world directions (loop-node rule), to record
};

// Returns the legs' branch arcs of `cuboid` (nodes 0-7 on `pant`) in U_3 = `u3` (hubCylinderMap of the pant itself:
// sharp hub); `recorded` (per leg 4 directions, or empty on the reference) places D; error naming the branch and
// the check that fails (corner or D order along v, D off its side, an arc entering the fill or crossing an edge).
Result<std::array<BranchArcs, 2>> legBranchArcs(const TriMesh& pant, const HubCylinderMap& u3, const std::vector<int>& b1,
                                                const std::vector<int>& b2, const FourCuboid& cuboid,
                                                const std::array<std::vector<Vec3>, 2>& recorded);
// Returns legBranchArcs with U_3 on P_3 = `p3` (the pant cut along the hub square, without the hub's branch:
// smooth hub; cylinderBeyond).
Result<std::array<BranchArcs, 2>> legBranchArcs(const TriMesh& pant, const BranchCylinderMap& p3, const std::vector<int>& b1,
                                                const std::vector<int>& b2, const FourCuboid& cuboid,
                                                const std::array<std::vector<Vec3>, 2>& recorded);
// Returns the smooth hub's branch arcs (hub square corners to D on the hub loop) in U_2 on P_2 = `p2` (the pant cut
// along W_S2 without B2's branch); `legs` are checked not to be crossed either.
Result<BranchArcs> hubBranchArcs(const TriMesh& pant, const BranchCylinderMap& p2, const std::vector<int>& hub,
                                 const FourCuboid& cuboid, const std::vector<BranchArcs>& legs, const std::vector<Vec3>& recorded);
// Returns cuboid with the branches' arcs appended: D as branch_nodes (node 8, 9, ... in the order given), the arcs
// kBranchCorners[b][i] -> them, D's directions in branch_directions[b].
FourCuboid withBranchArcs(FourCuboid cuboid, const std::vector<BranchArcs>& branches);

}  // namespace isoquad
