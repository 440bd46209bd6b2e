#pragma once
// Two-sided distance between a quad mesh and the triangulation it was made from, relative to
// the triangulation's bounding-box diagonal. Both surfaces are sampled (each triangle on a
// barycentric grid; each quad as four triangles through its bilinear centre) and every sample
// is measured against a CGAL AABB tree of the other surface. The max is over all samples; the
// mean of one direction is area-weighted (midpoint rule on the sub-triangles), and the
// two-sided mean is the average of the two directions.
#include "mesh/tri_mesh.h"
#include "quads/quad_mesh.h"

namespace isoquad {

struct SurfaceDistance {
  double max = 0, mean = 0;                              // two-sided, relative
  double quads_to_input_max = 0, quads_to_input_mean = 0;  // one-sided, relative
  double input_to_quads_max = 0, input_to_quads_mean = 0;  // one-sided, relative
  double diagonal = 0;                                   // of the input, absolute
};

// The distances; `subdivisions` >= 1 splits every sampled triangle edge that many times.
// Throws std::invalid_argument when either mesh has no faces.
SurfaceDistance twoSidedDistance(const QuadMesh& quads, const TriMesh& input,
                                 int subdivisions = 3);

}  // namespace isoquad
