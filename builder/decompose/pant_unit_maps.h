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
// kept in the solve and excluded afterwards (curves entering them are refused). P_T1, P_T2 and
// f1, f2 are not computed: the four-cuboid layout needs only U_3 (pant_feature_curves.h).
#include <Eigen/Core>
#include <vector>

#include "mesh/tri_mesh.h"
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

// Returns P_T3 and U_T3 for the core mesh with loops `hub`, `b1`, `b2`; error naming the step
// that fails (fill, not a cylinder, seed line missing the fill, flipped faces in U_T3).
Result<HubCylinderMap> hubCylinderMap(const TriMesh& core, const std::vector<int>& hub, const std::vector<int>& b1,
                                      const std::vector<int>& b2);
// Returns true if p (a point of m.cylinder) lies on the core, i.e. not inside the fill.
bool onCore(const HubCylinderMap& m, const SurfacePoint& p);
// Returns the U_T3 image of a core point lying on a vertex or an edge not crossed by the seam; error otherwise.
Result<Eigen::Vector2d> unitSquareImage(const HubCylinderMap& m, const SurfacePoint& p);

}  // namespace isoquad
