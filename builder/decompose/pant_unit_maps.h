#pragma once
// The paper's temporary cylinder and unit-square map of one pant branch ("Feature-aware
// cuboid decomposition", Step 1 [C]-[E]), for the branch beyond the hub square: P_T3 is the
// pant's core (pant minus the hub branch) with the hub hole filled, u is harmonic on it (0 on
// B1, 1 on B2), the seeds s_T13 / s_T23 are the ends on B1 / B2 of the gradient line of u
// through the fill (it "intersects the filled boundary B3"), and U_T3 is P_T3 cut along that
// line and mapped onto the unit square.
//
// With the feature points C on the hub square, W_T3 (iso-curve of f3 at its min over C) is the
// hub square itself, so P_T3 = P_3 and U_T3 = U_3 (Step 2 for k = 3 changes nothing).
// Replaced / not done: the seed is found by descending u from the fill's centre instead of
// selecting among all iso-v curves; U_T3 is the convex-boundary MVC square map (AnnulusMap::map,
// bijective by Tutte/Floater), not the free-boundary harmonic_map; the fill triangles are
// kept in the solve and excluded afterwards (curves entering them are refused).
// branchCylinderMap does Step 1 [A]-[E] for a leg branch k = 1, 2 (f_k, W_Tk, P_Tk, U_Tk) on
// the pant with a smooth hub, where C lies inside the pant. It is computed and tested but the
// four-cuboid layout does not use U_T1 / U_T2 yet: W_S1, W_S2 still come from U_3
// (pant_feature_curves.h), and Step 2 (P_1, P_2, U_1, U_2) is not done.
#include <Eigen/Core>
#include <vector>

#include "mesh/tri_mesh.h"
#include "surface/cut.h"
#include "surface/hole_fill.h"
#include "surface/result.h"
#include "surface/square_map.h"
#include "surface/surface_point.h"

namespace isoquad {

struct HubCylinderMap {
  TriMesh cylinder;  // P_T3: the core with the hub hole filled (core handles unchanged)
  HoleFill fill;     // the fill's centre and faces (the last elements of `cylinder`)
  size_t core_faces = 0, core_vertices = 0, core_edges = 0;
  SurfacePoint seed_b1, seed_b2;  // s_T13 on B1 and s_T23 on B2 (points of `cylinder`)
  AnnulusMap map;                 // U_T3 = map.map on map.cut.patches[0]
};

// Returns P_Tk and U_Tk for a mesh with loops `hub` (the hole to fill), `b1` (u = 0), `b2` (u = 1);
// error naming P_Tk's step that fails (fill, not a cylinder, seed line missing the fill, flips).
Result<HubCylinderMap> hubCylinderMap(const TriMesh& core, const std::vector<int>& hub, const std::vector<int>& b1,
                                      const std::vector<int>& b2, int k = 3);
struct BranchCylinderMap {
  double level = 0;    // f_k's minimum over C: W_Tk is the iso-curve f_k = level
  SurfaceCurve w_t;    // W_Tk on the pant
  CutMesh pieces;      // the pant cut along W_Tk
  int piece = -1;      // the piece without B_k (P_Tk before its hole is filled)
  HubCylinderMap map;  // P_Tk filled at W_Tk, seeds on B_i / B_j, U_Tk (u: 0 on B_i, 1 on B_j)
};

// Returns Step 1 [A]-[E] for branch k (1 or 2: names in errors) of `pant` (loops bk, bi, bj) with feature
// points C (points of `pant`); error naming the step (f_k, C on a loop, W_Tk not one closed curve, P_Tk).
Result<BranchCylinderMap> branchCylinderMap(const TriMesh& pant, const std::vector<int>& bk, const std::vector<int>& bi,
                                            const std::vector<int>& bj, const std::vector<SurfacePoint>& C, int k);
// Returns the U_Tk image of c, a point of the pant on a vertex or edge on P_Tk's side of W_Tk (Step 1 [F]'s input).
Result<Eigen::Vector2d> branchSquareImage(const TriMesh& pant, const BranchCylinderMap& m, const SurfacePoint& c);
// Returns true if p (a point of m.cylinder) lies on the core, i.e. not inside the fill.
bool onCore(const HubCylinderMap& m, const SurfacePoint& p);
// Returns the U_T3 image of a core point lying on a vertex or an edge not crossed by the seam; error otherwise.
Result<Eigen::Vector2d> unitSquareImage(const HubCylinderMap& m, const SurfacePoint& p);

}  // namespace isoquad
