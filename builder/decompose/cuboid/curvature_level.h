#pragma once
// The smooth hub's junction square proposed from curvature (templates.h `hub_square`:
// "curvature"): the level of f3 (0 on the hub, 1 on the pant's other loops) about which the
// pant's Gaussian curvature is most negative. A sharp T's junction is a crease that holds the
// pant's negative curvature, and the four-cuboid takes that crease as its hub square; a
// filleted junction spreads the same curvature over the fillet band, and this puts the square
// in the band. It is the paper's rule for irregular nodes ("placed onto relevant areas with
// high concentrated Gaussian curvature"): the square's 4 corners are the pant's valence-5 nodes.
#include <cmath>
#include <vector>

#include "mesh/tri_mesh.h"
#include "surface/result.h"

namespace isoquad {

struct CurvatureLevel {
  double level = 0;      // the f3 value of the square
  double curvature = 0;  // the angle-defect sum in the band about it (negative)
};

struct CurvatureLevelOptions {
  double band = 0.03;                 // Gaussian kernel width in f3 of the band sums
  double lo = 0.05, hi = 0.9;         // levels searched (room for the cuboid on both sides)
  double min_curvature = 0.5 * M_PI;  // |band sum| needed to call the curvature concentrated
};

// Returns the level c in [lo, hi] minimising S(c) = sum over interior vertices of
// K_v exp(-(f3_v - c)^2 / (2 band^2)), K_v the angle defect (signed sums: the noise of single
// defects cancels, mesh/angle_defects.h), refined between grid points by a parabola so that it
// moves continuously with the geometry. Error when S stays above -min_curvature (no band of
// concentrated negative curvature, e.g. a sphere with holes).
Result<CurvatureLevel> curvatureHubLevel(const TriMesh& pant, const std::vector<double>& f3,
                                         const CurvatureLevelOptions& options = {});

}  // namespace isoquad
