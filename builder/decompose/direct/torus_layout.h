#pragma once
// Direct layout of a closed smooth torus (issue 7, item 5; the paper's pants step does not
// apply to chi = 0) with zero irregular nodes: one node, two loop arcs through it (a meridian
// M and a longitude L), one quad patch whose four corners are that node (valence 4).
//
// M: the tree-cotree generators (homology.h) give a non-separating edge loop M0 (the shorter
// generator). An edge loop zigzags with the triangulation, so M is not M0 but an iso-curve of
// the harmonic function u that is 0 and 1 on the two sides of M0 (cut open to a cylinder).
// L: the torus cut along M is a cylinder; its convex square map (square_map.h map_annulus,
// seam seeded opposite the base node) holds the base node's two copies on the two rims, and
// L is the straight segment between them pulled back (UvLocator::inverse_segment): it meets M
// only at the base node, so cutting along M and L leaves one disk with four corners.
#include <optional>

#include "mesh/tri_mesh.h"
#include "surface/result.h"
#include "surface/surface_point.h"

namespace isoquad {

// What a family records so every instance places M, L and the node alike: the base node's
// world position (M is the u-level through the point nearest it) and the directions M and L
// leave it in (world vectors; an instance's curves are reversed to agree with them).
struct TorusFrame {
  Vec3 base{0, 0, 0};
  Vec3 meridian_dir{0, 0, 0}, longitude_dir{0, 0, 0};
};

struct TorusCurves {
  SurfacePoint base;       // the one node
  SurfaceCurve meridian;   // open curve from base to base
  SurfaceCurve longitude;  // open curve from base to base
  TorusFrame frame;        // the frame used (chosen when none was given)
};

// Returns the meridian and longitude of a closed genus-1 mesh; with no `recorded` frame it
// chooses one (M at the harmonic mid-level, the base node on M farthest from the centroid).
// Error when the mesh is not a closed torus, the two generators are too alike in length to
// tell the meridian, or a map or pull-back fails.
Result<TorusCurves> torusLayout(const TriMesh& torus, const std::optional<TorusFrame>& recorded);

}  // namespace isoquad
