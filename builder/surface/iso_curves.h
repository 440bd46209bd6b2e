#pragma once
// Level sets of a piecewise-linear vertex function as surface curves.
#include <vector>

#include "mesh/tri_mesh.h"
#include "surface/result.h"
#include "surface/surface_point.h"

namespace isoquad {

struct IsoCurveOptions {
  // Vertex values within eps * (max f - min f) of the iso-value are snapped onto it, so the
  // curve passes through the vertex instead of cutting a sliver off a triangle.
  double snap_eps = 1e-6;
};

// Returns the curves where f == value: closed loops and open curves ending on the boundary
// (or at a saddle vertex lying exactly on the level, where curves are split). Each segment
// lies in one face or along one edge. Error if f has the wrong size or is not finite.
Result<std::vector<SurfaceCurve>> iso_curves(const TriMesh& mesh, const std::vector<double>& f, double value,
                                             const IsoCurveOptions& options = {});

}  // namespace isoquad
