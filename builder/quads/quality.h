#pragma once
// Element quality of a quad mesh (design brief, "Quality measures").
//
// Scaled Jacobian of a quad: for each corner k, with unit edge vectors e1 (to the next corner)
// and e2 (to the previous one), J_k = (e1 x e2) . n, n the quad's unit normal (the cross
// product of its diagonals, i.e. the direction of its vector area). The quad's value is the
// minimum over its corners: 1 for a rectangle, sin(theta) for a parallelogram of angle theta,
// <= 0 when a corner folds over (a non-convex or bow-tie quad). A quad flipped as a whole
// against its neighbours keeps J > 0: that shows as misoriented edges in QuadTopology.
//
// Irregular vertices: an interior vertex whose valence is not 4, a boundary vertex whose
// valence is not 3 -- except the boundary corners the caller names (layout nodes of valence
// 2 on the boundary, where a one-patch corner is intended: layoutBoundaryCorners gives them).
#include "layout/quad_layout.h"
#include "quads/quad_mesh.h"

#include <array>
#include <cstdint>
#include <vector>

namespace isoquad {

// The quad's scaled Jacobian (minimum over its corners, see above); 0 for a degenerate quad.
double quadScaledJacobian(const std::array<Vec3, 4>& corners);

// The quad's four corner angles in degrees (signed against the quad normal, so a reflex
// corner reads above 180).
std::array<double, 4> quadCornerAngles(const std::array<Vec3, 4>& corners);

struct ElementQuality {
  size_t quads = 0, triangles = 0;
  double pure_quad_ratio = 0;     // quads / (quads + triangles); 0 for an empty mesh
  double sj_min = 0, sj_mean = 0; // per-quad scaled Jacobian, minimum and mean
  size_t inverted = 0;            // quads with scaled Jacobian <= 0
  double angle_dev_max = 0;       // largest |corner angle - 90| in degrees
  double angle_dev_mean = 0;      // mean over all quad corners
};

// Quality of every quad of the mesh (triangles count only in the pure-quad ratio).
ElementQuality elementQuality(const QuadMesh& mesh);

struct IrregularVertices {
  std::vector<uint32_t> interior;  // interior vertices with valence != 4
  std::vector<uint32_t> boundary;  // boundary vertices with valence != 3, not exempt
};

// Irregular vertices of the mesh; `boundary_corners` are exempt when their valence is 2.
IrregularVertices irregularVertices(const QuadMesh& mesh,
                                    const std::vector<uint32_t>& boundary_corners = {});

// Boundary nodes of valence 2, as vertex indices of the mesh extractQuads makes (node n is
// vertex n).
std::vector<uint32_t> layoutBoundaryCorners(const QuadLayout& layout);

}  // namespace isoquad
