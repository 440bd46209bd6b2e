#pragma once
// The four-cuboid pant (pant_four_cuboid.h) when the hub is a corner loop with 4 corners (a
// B-Rep face with two holes, the plate's top and bottom): the hub square is that loop, its
// corners are the cuboid's hub corners, so the box's side faces meet the face at its corners only.
//
// Built in the MVC map of the pant with both holes filled (hole_fill.h) onto the unit square,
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

#include "decompose/pant_four_cuboid.h"
#include "mesh/tri_mesh.h"
#include "surface/result.h"

namespace isoquad {

// Returns the central cuboid on `pant` whose hub loop has the 4 corner vertices `corners` (in
// loop order), b1 and b2 its other loops: nodes as FourCuboid (0-3 = the corners), arcs = the
// 3 + 3 square sides and 2 bottom edges (the hub pieces are the corner loop's sides, made by
// the caller). Error when the filled pant is not a disk, the map flips, the holes' images
// overlap in both directions or touch the square's sides, or a segment leaves the domain.
Result<FourCuboid> cornerHubCuboid(const TriMesh& pant, const std::array<int, 4>& corners, const std::vector<int>& b1,
                                   const std::vector<int>& b2);

}  // namespace isoquad
