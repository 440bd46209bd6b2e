#pragma once
// Geometric criteria that rank the pants decomposition's candidate cycles besides length and
// balance (pants_decomposition.h PantsCriterion; the paper: cycles "of minimum curvature,
// minimum length or symmetry"). Both measure a cycle as a space curve, so an edge path's
// zig-zag at the scale of one edge is resampled away first.
#include <vector>

#include "mesh/tri_mesh.h"

namespace isoquad {

// A plane the whole surface is mirror-symmetric about.
struct MirrorPlane {
  Vec3 point{0, 0, 0}, normal{0, 0, 1};
  double error = 0;  // mean distance of mirrored vertices to the surface, in mean edge lengths
};

// Returns the closed polyline resampled at equal arc-length steps of about `spacing` (at least 8 points).
std::vector<Vec3> resampleClosed(const std::vector<Vec3>& closed, double spacing);
// Total absolute curvature of a closed polyline (the sum of its turning angles) after
// smoothing away wiggles shorter than `spacing`: at least 2 pi, exactly 2 pi for a planar
// convex curve (Fenchel).
double totalTurning(const std::vector<Vec3>& closed, double spacing);
// The mesh's mirror planes: candidates through its area centroid normal to the coordinate axes
// (CAD parts are modelled along them) and to the principal axes of its area distribution; a
// candidate is kept when its mirrored vertices lie on average within `tolerance` mean edge
// lengths of the surface (an irregular triangulation of a symmetric part does not mirror onto
// its own vertices, but onto its surface up to the chordal error). Planes within 1 degree of
// a kept one are dropped.
std::vector<MirrorPlane> mirrorPlanes(const TriMesh& mesh, double tolerance = 0.05);
// The mean distance from each mirrored point of the closed polyline (resampled at `spacing`)
// to the nearest point of the polyline itself: 0 for a curve the plane maps onto itself.
double mirrorAsymmetry(const std::vector<Vec3>& closed, const MirrorPlane& plane, double spacing);

}  // namespace isoquad
