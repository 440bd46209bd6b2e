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
// kept in the solve and excluded afterwards (curves entering them are refused), and folds
// among them are not counted (a fan over a non-convex hole, e.g. a flanged pant's W_Tk, can
// hold slivers; added with the flange, not shown to be needed by any sample).
// Leg branches k = 1, 2 (smooth hub, C inside the pant): branchCylinderMap does Step 1
// [A]-[E] (f_k, W_Tk, P_Tk, seeds) and cylinderBeyond Step 2 [A]-[C] for a given cut (W_Sk ->
// P_k, U_k). Their square map `open` is the
// paper's "triangles from filling removed": the unfilled piece cut along the filled seam's two
// core pieces into a disk, convex MVC map (the hole's rim lands on the sides y = 0, 1). The
// fill is still used to find the seam. Zero-area ears of the flattened rim are not counted as
// folds. Used by the layout through pant_feature_curves.h (legFeatureCurves, paperMapsLegs,
// paperMapsSharpHub). hubCylinderMap on the pant itself (P_3 = U_3, sharp hub) serves the
// sharp hub's bottom edges and, like cylinderBeyond's fill-kept map, the branch arcs
// (pant_branch_arcs.h). hubArm glues a sharp hub's real branch (the feature region across it)
// back onto the pant, so that the leg maps, which need C inside the pant, apply to it as in
// the paper; hubFlange gives a stand-in branch (a ring of triangles from the hub loop to a
// copy scaled towards its centroid) where the region across is not an annulus.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "mesh/tri_mesh.h"
#include "surface/cut.h"
#include "surface/hole_fill.h"
#include "surface/point_location.h"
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
                                      const std::vector<int>& b2, const std::string& name = "T3");
// The paper's U_Tk / U_k for a leg branch with "triangles from filling removed": the core (the
// piece, unfilled) cut along the two core pieces of the filled cylinder's seam into a disk and
// mapped onto the unit square, x from B_i (0) to B_j (1), the seam's copies and the two halves
// of the hole's rim on y = 0 and y = 1 (convex boundary: MVC map bijective, straight segments
// between its points stay inside it).
struct OpenSquareMap {
  SurfaceCurve seam_in, seam_out;  // on the core: B_i -> the hole's rim, the hole's rim -> B_j
  CutMesh cut;                     // the core cut along both: one disk
  PlanarMap map;                   // on cut.patches[0]
};

// A leg branch removed from the pant: P_Tk (Step 1, cut along W_Tk) or P_k (Step 2, along W_Sk).
struct BranchCylinderMap {
  double level = 0;    // Step 1: f_k's minimum over C, W_Tk is the iso-curve f_k = level
  SurfaceCurve w_t;    // the cut on the pant: W_Tk, or W_Sk for P_k
  CutMesh pieces;      // the pant cut along w_t
  int piece = -1;      // the piece without B_k (P_Tk / P_k before its hole is filled)
  HubCylinderMap map;  // the piece filled at w_t, seeds on B_i / B_j, its seam (u: 0 on B_i, 1 on B_j)
  OpenSquareMap open;  // U_Tk / U_k: the piece opened along that seam, without the fill
};

// Returns Step 1 [A]-[E] for branch k (1 or 2: names in errors) of `pant` (loops bk, bi, bj) with feature
// points C (points of `pant`); error naming the step (f_k, C on a loop, W_Tk not one closed curve, P_Tk).
Result<BranchCylinderMap> branchCylinderMap(const TriMesh& pant, const std::vector<int>& bk, const std::vector<int>& bi,
                                            const std::vector<int>& bj, const std::vector<SurfacePoint>& C, int k);
// Returns the piece of `pant` cut along the closed curve w that is bounded by w, bi, bj, filled at w, with
// its seeds and square maps (Step 1 [C]-[E] / Step 2); `name` ("T1", "2") names P_name, U_name in errors;
// `open` false: without the open map (only the fill-kept one is used, U_3 of pant_branch_arcs.h).
Result<BranchCylinderMap> cylinderBeyond(const TriMesh& pant, const SurfaceCurve& w, const std::vector<int>& bi,
                                        const std::vector<int>& bj, const std::string& name, bool open = true);
// Returns the pant curve whose image in m.open's square (`locator` over it) is the chain of straight segments
// `parts`, parts i and i+1 joined at the pant point joints[i] (e.g. a seam point, at its two copies); error if
// a part leaves the square.
Result<SurfaceCurve> openSegments(const TriMesh& pant, const BranchCylinderMap& m, const UvLocator& locator,
                                  const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>& parts,
                                  const std::vector<SurfacePoint>& joints = {});
// Sets c's first (front) or last point to p when it is p up to rounding, else adds p at that end (an
// inverse-mapped end located at the far edge of a zero-area ear whose apex is p).
void pinEnd(const TriMesh& pant, SurfaceCurve& c, const SurfacePoint& p, bool front);
// Returns the images in m.open's square of a pant point on the piece (two for a point on the seam, else one).
Result<std::vector<Eigen::Vector2d>> openSquareImages(const TriMesh& pant, const BranchCylinderMap& m, const SurfacePoint& c);
// Returns the images in U_T3 (m.map) of a core point c (two for a point on the seam, else one); error if c is not on the core.
Result<std::vector<Eigen::Vector2d>> cylinderSquareImages(const HubCylinderMap& m, const SurfacePoint& c);
// Returns the U_Tk (or U_k) image of c, a point of the pant on P_Tk's side of W_Tk or on it (Step 1 [F]'s input).
Result<Eigen::Vector2d> branchSquareImage(const TriMesh& pant, const BranchCylinderMap& m, const SurfacePoint& c);
// Returns the images of c in U_Tk (or U_k; m.map, fill kept): two for a point on its seam, else one.
Result<std::vector<Eigen::Vector2d>> branchSquareImages(const TriMesh& pant, const BranchCylinderMap& m, const SurfacePoint& c);
// The sharp hub's stand-in branch (pant_feature_curves.h says why): the pant with an annular
// flange glued to its hub loop, the hub's vertices moved towards their centroid by `scale`, so
// the hub loop becomes an interior curve at the flange's foot. Appended elements only: every
// pant handle keeps its index, so a pant point or curve is one of `mesh` too.
struct HubFlange {
  TriMesh mesh;
  std::vector<int> rim;  // the flange's free loop (the stand-in hub), in the hub loop's order
  size_t pant_vertices = 0, pant_edges = 0, pant_faces = 0;
};

// The flange's inner loop: the hub loop scaled towards its centroid by this much. The smaller,
// the longer the stand-in branch (conformally) and the further C lies from the stand-in hub;
// on the full T-shape family (37 + 4) 0.1 lays out every instance, 0.15 / 0.2 / 0.25 fail on
// 2 / 3 / 7 (U_Tk's seam off the hub square's B_k quarter, flipped U_Tk), as the smooth hub
// does with its hub square too near the hub.
constexpr double kHubFlangeScale = 0.1;
// Returns the pant with the flange on its hub loop `hub` (boundary order); error if hub is not a boundary loop.
Result<HubFlange> hubFlange(const TriMesh& pant, const std::vector<int>& hub, double scale);
// Returns the pant with the real branch across its sharp hub glued on instead (`arm`: the
// feature region on the other side of the hub loop, an annulus; `arm_hub`: its loop along the
// hub, matched to `hub` by position): the paper's pant, whose third arm our feature regions
// cut off; `rim` is the arm's far loop. Same layout of elements as hubFlange (pant first).
// Error if the arm is not an annulus or its loop does not lie on the hub loop.
Result<HubFlange> hubArm(const TriMesh& pant, const std::vector<int>& hub, const TriMesh& arm, const std::vector<int>& arm_hub);
// Returns true if p (a point of f.mesh) lies on the pant, i.e. not strictly inside the flange.
bool onPant(const HubFlange& f, const SurfacePoint& p);
// Returns true if p (a point of m.cylinder) lies on the core, i.e. not inside the fill.
bool onCore(const HubCylinderMap& m, const SurfacePoint& p);

}  // namespace isoquad
