#pragma once
// The report's 3D pictures: a quad mesh with a colour per quad and its edges, and a quad
// layout (arcs and nodes) over a surface, framed by an automatic 3/4 view (raster.h).
#include <vector>

#include "layout/quad_layout.h"
#include "quads/quad_mesh.h"
#include "report/raster.h"

namespace isoquad::report {

// Returns the camera that frames the mesh's vertices (and `extra` points) in width x height.
Camera frameMesh(const QuadMesh& mesh, int width, int height, const ViewAngles& view = {});

// Returns the camera that looks straight at quad `q` from its outer side (the side its
// counter-clockwise normal points to), a little tilted toward the overview's viewer, framing
// a disc of `radius` around its centre.
Camera frameCloseUp(const QuadMesh& mesh, size_t q, double radius, int width, int height, const ViewAngles& view = {});
// Returns the quads with a corner within `radius` of quad q's centre (q among them).
std::vector<size_t> quadsNear(const QuadMesh& mesh, size_t q, double radius);

// The median edge length of the mesh's quads (0 without quads).
double medianEdgeLength(const QuadMesh& mesh);

// Returns the mesh shaded, quad q in quad_colours[q] (grey when the list is short), triangles
// grey, and its edges drawn in `edge_colour` (thinner when quads are small on screen, none
// when they are under two pixels wide); quad `highlight` (if >= 0) outlined in black.
Image drawQuadMesh(const QuadMesh& mesh, const std::vector<Rgb>& quad_colours, const Camera& camera,
                   long highlight = -1, Rgb edge_colour = {70, 75, 90});

// Returns `layout` over `surface` (a light grey shaded mesh without edges): arc a as a
// polyline in arc_colours[a] with a dark outline, nodes as dots (irregular ones larger).
Image drawLayout(const QuadMesh& surface, const QuadLayout& layout, const std::vector<Rgb>& arc_colours,
                 const Camera& camera);

}  // namespace isoquad::report
