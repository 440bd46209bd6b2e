#pragma once
// The pant's "four-cuboid" scheme (templates.h, docs/layout.md): a central cuboid glued to
// three branch cuboids at its faces X-, X+ (branches of the two non-hub loops B1, B2) and
// Z+ (branch of the hub). Computed on the pant region's own mesh, this returns the central
// cuboid's 8 corners and 12 edges; the branch cuboids' side arcs (junction square -> boundary
// loop) are the annulus template's gradient arcs, made afterwards by decompose.cpp, except for
// "paper-maps", which also returns the branch arcs and their nodes on B1, B2 and (smooth hub)
// the hub loop (pant_branch_arcs.h; a sharp hub's branch stays with the annulus template).
#include <array>
#include <string>
#include <vector>

#include "mesh/tri_mesh.h"
#include "decompose/schemes.h"
#include "util/result.h"
#include "surface/surface_point.h"

namespace isoquad {

struct FourCuboidOptions {
  // Smooth hub only: the hub's junction square is the iso-curve f3 = hub_square_level of the
  // harmonic f3 (0 on the hub, 1 on the other two loops). A sharp hub is the square itself.
  double hub_square_level = 0.25;
  // Level: that level; Curvature: the level where the pant's Gaussian curvature
  // concentrates (decompose/curvature_level.h), an error if it does not; Auto: curvature
  // where it concentrates, else the level (FourCuboid::square_from_curvature says which).
  HubSquare hub_square = HubSquare::Level;
  // Where the two edges under the central cuboid (Y+/Z- and Y-/Z-) leave the X- square's
  // free side, as fractions of that side's arc length.
  std::array<double, 2> strip_split{1.0 / 3.0, 2.0 / 3.0};
  // "harmonic-lines": the edges below are iso-curves and gradient lines of g; "paper-maps":
  // the same corners, the other edges by the paper's unit-square maps (pant_feature_curves.h).
  CuboidConstruction construction = CuboidConstruction::HarmonicLines;
  // The hub square's corners (the paper's set C): the square's pieces with g < lo and g > hi
  // are these fractions of its length (the quarter-length rule: 1/4 each; on a round junction
  // the corners sit 90 degrees apart). Given `corner_points` (4 world points, the family
  // config's feature points near this hub), lo and hi are instead the mean g at the hub-square
  // vertices nearest to the two points of lower and of higher g, and the fractions they give
  // are returned (FourCuboid::corner_fractions) for the record: every instance then takes the
  // reference's fractions, so its corners land at corresponding places.
  std::array<double, 2> corner_fractions{0.25, 0.25};
  std::vector<Vec3> corner_points;
  // paper-maps, sharp hub: the feature region across the hub loop (an annulus, not owned) and
  // its loop along the hub; the leg maps then run on the pant with this real branch glued on
  // (hubArm) instead of a flange standing in for it.
  const TriMesh* hub_branch = nullptr;
  std::vector<int> hub_branch_loop;
  // paper-maps, replay: the reference's world directions of the D points on B1, B2 and (smooth
  // hub) the hub loop, 4 each (loop_nodes.h); empty on the reference (pant_branch_arcs.h).
  std::array<std::vector<Vec3>, 3> branch_directions;
};

struct FourCuboidArc {
  SurfaceCurve curve;  // from nodes[from] to nodes[to]
  int from = -1, to = -1;
  bool on_hub = false;  // a piece of the hub's junction square (the hub loop itself when sharp)
};

struct FourCuboid {
  // 0-3: the hub square's corners in hub-loop order (X-/Y+, X+/Y+, X+/Y-, X-/Y-, all at Z+);
  // 4-5: the X- square's corners under the cuboid (Y+, Y-); 6-7: the X+ square's ones.
  std::array<SurfacePoint, 8> nodes;
  std::vector<FourCuboidArc> arcs;  // 4 hub-square pieces, 3 + 3 X-/X+ square sides, 2 bottom edges
  std::array<double, 2> corner_fractions{0.25, 0.25};  // the fractions the corners were placed at
  bool square_from_curvature = false;                   // smooth hub: its square's level from curvature
  // paper-maps only: the set D, nodes 8-11 on B1, 12-15 on B2 and (smooth hub) 16-19 on the
  // hub loop, the branch arcs to them (to = 8 + ...), and D's world directions per loop
  // (B1, B2, hub; empty if not made here), for the record.
  std::vector<SurfacePoint> branch_nodes;
  std::array<std::vector<Vec3>, 3> branch_directions;
};

// Returns the central cuboid's corners and edges on `pant`, whose loops are `hub`, `b1`, `b2`
// (vertex lists in boundary order; b1 becomes X-); `hub_sharp`: the hub is the junction square
// itself. Error when g (0 on b1, 1 on b2) is not unimodal on the hub square or an edge cannot be traced.
Result<FourCuboid> fourCuboid(const TriMesh& pant, const std::vector<int>& hub, const std::vector<int>& b1,
                              const std::vector<int>& b2, bool hub_sharp, const FourCuboidOptions& options = {});

}  // namespace isoquad
