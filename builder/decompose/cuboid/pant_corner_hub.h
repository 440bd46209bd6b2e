#pragma once
// A pant whose hub is a corner loop with 4 corners (a B-Rep face with two holes, the plate's
// top and bottom), two schemes (templates.h "corner_hub"):
// - "corner-grid" (cornerHubGrid): in the map below, the lines u = a1, c1 (round leg B1),
//   u = a2, c2 (round B2) and v = lo, hi (round both) cut the face into 5 x 3 blocks: the two
//   blocks [a_k, c_k] x [lo, hi] hold the legs, each an annulus that the annulus template
//   O-grids from its four corners; the other 13 are rectangles, one patch each. A block's sides
//   lie 0.4 of the way from its leg's box to the square's sides and a third of the way across
//   the gap between the legs (rows from the boxes' mean extent). The lines' ends are nodes on the rim, so
//   the side faces there are split too (decompose_corners.cpp splitCornerPatch). Beyond the
//   paper (which cuts every pant into 4 cuboids): on a flat face the map is affine (MVC has
//   linear precision; the fills lie in the face's plane), so the 13 blocks are true rectangles,
//   and only the O-grids' corners bend quads (the four-cuboid's long trapezoids between the hub
//   sides and the bottom edges gave the plate SJ mean 0.78-0.81).
// - "four-cuboid" (cornerHubCuboid): the four-cuboid pant (pant_four_cuboid.h) whose hub
//   square is that loop, its corners the cuboid's hub corners, so the box's side faces meet
//   the face at its corners only.
//
// Both built in the MVC map of the pant with both holes filled (hole_fill.h) onto the unit square,
// corners at the square's corners and B1's image on the u = 0 side of B2's. With the holes'
// images inside [a1,b1] x [c1,d1] and [a2,b2] x [c2,d2] (b1 < a2), gap = a2 - b1:
// sA = b1 + gap / 4, sB = a2 - gap / 4, vlo = 4/5 min(c1, c2), vhi = max(d1, d2) + (1 - max(d1, d2)) / 5;
// the X- square's free side is (0,1) -> (sA,vhi) -> (sA,vlo) -> (0,0), the X+ one mirrored at
// sB, the bottom edges (sA,vhi) -> (sB,vhi) and (sA,vlo) -> (sB,vlo); each straight segment is
// pulled back onto the surface (UvLocator::inverse_segment: the paper's partial line inverse
// mapping). No segment meets a hole's box, so none crosses a filled hole.
// Simplified with respect to the paper: the corners under the cuboid come from the holes'
// bounding boxes in this map (fixed fractions above), not from user-picked feature points.
#include <array>
#include <vector>

#include "decompose/cuboid/pant_four_cuboid.h"
#include "mesh/tri_mesh.h"
#include "surface/result.h"

namespace isoquad {

struct CornerGrid {
  std::vector<SurfacePoint> nodes;  // the grid's crossings, row by row from v = 0, along u in each row
  std::vector<int> corner;          // per node: its index in `corners` (the square's corners), else -1
  std::vector<char> on_rim;         // per node: on the hub loop
  std::vector<FourCuboidArc> arcs;  // the rows' and columns' pieces between crossings, inside the square
};

// Returns the grid of `pant` (hub loop with the 4 corner vertices `corners` in loop order, legs
// b1, b2); errors as cornerHubCuboid's, or when a node or a piece leaves the pant.
Result<CornerGrid> cornerHubGrid(const TriMesh& pant, const std::array<int, 4>& corners, const std::vector<int>& b1,
                                 const std::vector<int>& b2);

// Returns the central cuboid on `pant` whose hub loop has the 4 corner vertices `corners` (in
// loop order), b1 and b2 its other loops: nodes as FourCuboid (0-3 = the corners), arcs = the
// 3 + 3 square sides and 2 bottom edges (the hub pieces are the corner loop's sides, made by
// the caller). Error when the filled pant is not a disk, the map flips, the holes' images
// overlap in both directions or touch the square's sides, or a segment leaves the domain.
Result<FourCuboid> cornerHubCuboid(const TriMesh& pant, const std::array<int, 4>& corners, const std::vector<int>& b1,
                                   const std::vector<int>& b2);

}  // namespace isoquad
