#pragma once
// The central cuboid's edges by the paper's partial line inverse mapping (Step 1 [F], Step 3
// [D] of "Feature-aware cuboid decomposition"). The feature points C are the hub square's 4
// corners (given: the four-cuboid's quarter-length rule).
// Smooth hub (C inside the pant): paperMapsLegs. W_S1's free side from U_T2, W_S2's from U_T1
// (the maps in which they are not cut by their own leg's hole), classified by the seam
// position and the order of C along v (pant_feature_curves.cpp says why that is sound), each
// two straight segments merged where they cross the seam; merged with the hub pieces into
// closed W_S1, W_S2. Nodes 4-7 at strip_split of the free sides' 3D length; bottom edges
// straight in U_1 (Step 2: the pant cut along W_S1 without B1's branch, open map).
// Step 3 [B] (the branch arcs from D, U_3 for the legs, U_2 for a smooth hub's branch):
// pant_branch_arcs.h, called by fourCuboid after these.
// Sharp hub (the T-shape: C on B3, where f1 = f2 = 1): paperMapsSharpHub. The same leg maps
// on the pant with its branch glued back on across the hub (pant_unit_maps.h hubArm: the
// branch our feature regions cut off, so C lies inside the pant as in the paper's T; a flange
// stands in where the region across is not an annulus), every curve
// checked to stay on the pant; the bottom edges straight in U_3 (the pant with the hub hole
// filled), whose seam runs above them (U_1's, on the T-shape, runs between their ends).
// Replaced / not done: a free side crosses the seam at the seam point where it turns least
// in 3D (not a feature point: the config's feature points are C, none is given for it; the other
// leg's W_Tj, tried first, overlaps W_Tk in the crotch on every generated pant); bottom
// edges join the nodes at equal length fractions, no line-line intersection; the sharp hub's
// bottom edges use U_3, not U_1; O is empty (Step 3 [C]); the flange, where used, is the hub
// loop scaled towards its centroid, not a real branch.
#include <array>
#include <vector>

#include "decompose/cuboid/pant_four_cuboid.h"
#include "decompose/cuboid/pant_unit_maps.h"
#include "mesh/tri_mesh.h"
#include "surface/result.h"
#include "surface/surface_point.h"

namespace isoquad {

// The leg branches' feature cutting curves W_S1 (round B1) and W_S2 (round B2), Step 1 [F].
struct LegFeatureCurves {
  SurfaceCurve w_s1, w_s2;              // closed: hub piece c3-c0 + free side c0-c3; hub piece c1-c2 + free side c2-c1
  std::array<SurfaceCurve, 3> x_minus;  // W_S1's free side from U_T2, split at n4, n5: c0-n4, n4-n5, n5-c3
  std::array<SurfaceCurve, 3> x_plus;   // W_S2's free side from U_T1, split at n6, n7: c1-n6, n6-n7, n7-c2
  SurfacePoint n4, n5, n6, n7;          // the X- and X+ squares' corners under the cuboid (nodes 4-7)
};

// Returns W_S1, W_S2 on `pant` (loops hub, b1, b2; smooth hub) for the hub-square corners c0-c3 (hub_part's nodes
// 0-3) and its pieces (hub_part's arcs); error naming the map or the classification that fails.
Result<LegFeatureCurves> legFeatureCurves(const TriMesh& pant, const std::vector<int>& hub, const std::vector<int>& b1,
                                          const std::vector<int>& b2, const FourCuboid& hub_part,
                                          const std::array<double, 2>& strip_split);
// Returns hub_part (nodes 0-3, the 4 hub-square pieces on `pant`) completed with nodes 4-7 and the 8 other edges:
// the free sides from legFeatureCurves, the bottom edges straight in U_1 (Step 2); error naming the step that fails.
// `curves`, if given, receives W_S1, W_S2 (for U_2 of pant_branch_arcs.h).
Result<FourCuboid> paperMapsLegs(const TriMesh& pant, const std::vector<int>& hub, const std::vector<int>& b1,
                                 const std::vector<int>& b2, FourCuboid hub_part, const std::array<double, 2>& strip_split,
                                 LegFeatureCurves* curves = nullptr);

// Returns paperMapsLegs for a sharp hub (hub_part's corners on the hub loop): run on the pant with its branch
// glued to the hub — `branch` (hubArm: the real one) if given, else a flange (hubFlange, a stand-in) — every node
// and edge checked to lie on `pant`; error naming the step or edge. `u3`, if given, receives U_3 (the pant with
// the hub hole filled), for the branch arcs (pant_branch_arcs.h).
Result<FourCuboid> paperMapsSharpHub(const TriMesh& pant, const std::vector<int>& hub, const std::vector<int>& b1,
                                     const std::vector<int>& b2, FourCuboid hub_part, const std::array<double, 2>& strip_split,
                                     HubCylinderMap* u3 = nullptr, const HubFlange* branch = nullptr);

}  // namespace isoquad
