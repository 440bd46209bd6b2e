#pragma once
// One layout for the family (design brief, decision 8): the layout curves chosen on the
// reference are carried to an instance by a region-wise cross-parameterization instead of
// re-running the layout rules there.
//
// Per feature region (the surface cut along its sharp curves, regions paired by the loops
// that bound them and the side they lie on), the reference and the instance region are cut
// the same way into a disk: the reference's cut paths (shortest edge paths joining its loops
// into a tree) are replayed between matched end points on the instance. Both disks are mapped
// onto the unit circle by mean value coordinates with corresponding boundary points: loops
// correspond by normalised arc length between anchors (corners, cut end points), a loop
// without corners by a rotation (the cyclic shift that best aligns its shape with the
// reference loop's); cut sides by normalised arc length. Cut paths are exact geodesics where
// they open the region into a disk (shortest edge paths otherwise). The composition
// reference -> circle -> instance is bijective (Floater: convex boundary, positive weights).
// Nodes and arcs are pushed through it: an arc's straight pieces in each reference face are
// pulled back exactly across the instance's triangles (UvLocator::inverse_segment), an arc
// along a loop becomes the instance's loop between the transported nodes.
//
// The instance's disk map is then made as rigid as possible against the reference's (ARAP
// local/global, boundary kept; a step that would flip a triangle is not taken).
//
// Scope and simplifications (said where they are made): regions of genus 0 with at least one
// loop; the boundary correspondence (loops and cut sides) is fixed, only the interior is
// relaxed: the cut does not move, so a twisting region does not carry its interior along; a
// loop without corners takes its rotation from its shape alone, not from the map's energy (a
// search of the symmetric Dirichlet energy round it was tried: it followed a twisting cup
// better but made non-twisting families worse, docs/layout.md).
#include <memory>
#include <string>
#include <vector>

#include "decompose/decompose.h"
#include "mesh/tri_mesh.h"
#include "surface/result.h"

namespace isoquad {

struct TransportSource;  // the reference side: its regions, cut paths and disk maps

// Per instance: what the map did, for the build report.
struct TransportReport {
  size_t regions = 0;
  size_t flipped = 0;                 // flipped triangles over all region maps (0 when bijective)
  std::vector<double> loop_rotation;  // per loop: the rotation chosen (turns), 0 for loops with corners
  std::vector<double> ring_turn;      // per region: the largest turn of its rings (ring_twist.h; turns, 0 when none)
  double energy = 0;                  // area-weighted mean symmetric Dirichlet energy of the final maps (4 = isometry)
  int relax_iterations = 0;           // ARAP iterations taken, over all regions
  size_t unfaired = 0;                // faired arcs put back as transported: they crossed another arc
  size_t moved = 0;                   // arcs the fairing moved (kept, not put back); 0: the map was affine along every arc
  bool faired = true;                 // false: the instance's layout as transported (its faired one did not mesh)
  double seconds = 0;
};

// Returns the reference side of the transport for `curves` (the reference's layout curves on
// `reference`, as decomposeReference returned them); error naming the region when a region
// cannot be mapped (its kind is not handled, or it cannot be cut into a disk).
// How the instance maps may measure strain: "l2" (plain ARAP) or "l1" (chart_relax.h).
inline bool knownMapStrain(const std::string& s) { return s == "l2" || s == "l1"; }
// How a loop without corners turns (loop_map.h): "position" (its points keep their world
// directions) or "shape" (by its shape where that tells a turn; a disk bounded by it also turns
// section by section, ring_twist.h).
inline bool knownLoopTurn(const std::string& s) { return s == "position" || s == "shape"; }

// `map_strain`: one of knownMapStrain's; `loop_turn`: one of knownLoopTurn's.
Result<std::shared_ptr<const TransportSource>> prepareTransport(TriMesh& reference, const LayoutCurves& curves,
                                                                const DecomposeOptions& options, const std::string& map_strain = "l2",
                                                                const std::string& loop_turn = "position");
// Returns the reference's layout curves carried onto `instance`, its arcs faired where the
// map is not affine (`fair`, arc_fairing.h); error naming the region or loop and the reason
// when the instance's feature regions differ from the reference's or a map is not bijective.
Result<LayoutCurves> transportLayout(const TransportSource& source, TriMesh& instance, TransportReport* report = nullptr,
                                     bool fair = true);
// Returns the images on `instance` of points of the reference surface (`reference`, the mesh
// the source was prepared on) through the same maps as the layout: the map reference ->
// instance itself, for measuring it and for carrying the reference's quads. Error naming the
// point and region when a point has no image.
Result<std::vector<SurfacePoint>> transportPoints(const TransportSource& source, const TriMesh& reference, TriMesh& instance,
                                                  const std::vector<SurfacePoint>& points, TransportReport* report = nullptr);

}  // namespace isoquad
