#pragma once
// Bijective maps of patches onto convex domains (design decision 2): mean value coordinate
// harmonic maps (Floater) with the boundary fixed by arc length on the unit square or unit
// circle. Tutte/Floater: positive weights + convex boundary => injective, so every flipped
// triangle found by the check signals bad input (or numerical trouble) and is reported.
//
// Own MVC solve rather than CGAL's Mean_value_coordinates_parameterizer_3: it reuses
// harmonic.h (same weights, a direct SparseLU instead of CGAL's default iterative solver)
// and needs no CGAL graph-traits adaptor over our OpenMesh traits (one less CGAL TU).
#include <array>
#include <vector>

#include <Eigen/Core>

#include "mesh/tri_mesh.h"
#include "surface/cut.h"
#include "surface/result.h"

namespace isoquad {

struct PlanarMap {
  std::vector<Eigen::Vector2d> uv;  // per vertex
  std::vector<int> flipped;         // faces whose image has the wrong orientation or zero area
  bool reversed = false;            // the corners run clockwise w.r.t. the faces: the map mirrors
};

// Returns an error unless the mesh is one connected disk (chi = 1, one boundary loop).
Result<bool> check_disk(const TriMesh& mesh);
// Returns +1 if the four boundary vertices run counter-clockwise (with the faces), -1 clockwise, 0 if they are not in boundary order.
int corner_order(const TriMesh& disk, const std::array<int, 4>& corners);
// Returns the MVC map of the disk onto [0,1]^2 with corners[k] at (0,0), (1,0), (1,1), (0,1), sides by arc length.
Result<PlanarMap> map_to_square(const TriMesh& disk, const std::array<int, 4>& corners);
// Returns the MVC map of the disk onto the unit circle, `start` at (1,0), boundary by arc length, counter-clockwise.
Result<PlanarMap> map_to_circle(const TriMesh& disk, int start);
// Returns the MVC map of the disk onto the unit circle with its boundary cut into sides at the
// boundary vertices `breaks` (counter-clockwise, the first at (1,0)): each side an equal arc of
// the circle, by arc length within it (a region opened along cut paths: loops and cut sides
// alike, so that a short cut is not squeezed into a sliver of the circle).
Result<PlanarMap> map_to_circle_sides(const TriMesh& disk, const std::vector<int>& breaks);
// Returns the faces whose uv image is not positively oriented (negatively if `reversed`).
std::vector<int> flipped_faces(const TriMesh& mesh, const std::vector<Eigen::Vector2d>& uv, bool reversed);

// A cylinder opened into a square: u is harmonic (0 on the seed's rim, 1 on the other), the
// seam is the steepest-ascent curve of u from the seed, and the cut disk is mapped onto the
// unit square with the seam's two copies as the sides v = 0 and v = 1.
struct AnnulusMap {
  std::vector<double> u;  // harmonic u on the input's vertices
  SurfaceCurve seam;      // on the input mesh, from the seed (rim u=0) to rim u=1
  CutMesh cut;            // one patch: the opened disk
  PlanarMap map;          // on cut.patches[0]; map.uv[i].x() runs rim to rim, .y() around
  // The paper's U_Tk (close to Zeng et al.): x = u, y harmonic with 0 / 1 on the seam's two
  // copies and free (natural boundary) on the rims. No convex-boundary guarantee, so it may
  // fold on strongly curved patches: its flipped faces are reported like the square map's.
  PlanarMap harmonic_map;
};

// Returns the annulus map of a topological cylinder; `seed` is a boundary point (vertex or edge point) on the rim that gets u = 0.
Result<AnnulusMap> map_annulus(const TriMesh& cylinder, const SurfacePoint& seed);
// Returns map_annulus with the seed at vertex `seed`.
Result<AnnulusMap> map_annulus(const TriMesh& cylinder, int seed);

}  // namespace isoquad
