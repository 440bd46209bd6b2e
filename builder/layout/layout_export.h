#pragma once
// The layout as lines a person can look at over the surface: arcs as polylines, nodes as
// points. Sharp, boundary and other arcs are kept apart (OBJ groups, glTF materials) so a
// viewer can colour them.
#include "layout/quad_layout.h"

#include <string>

namespace isoquad {

// Writes an OBJ with one `l` polyline per arc (group "sharp", "boundary" or "arcs", object
// name arc<i>_n<count>) and one `p` point per node; throws LayoutError on a write failure.
void writeLayoutObj(const QuadLayout& layout, const std::string& path);

// Writes glTF 2.0 with LINES primitives for the arcs (red sharp, blue boundary, black others)
// and a POINTS primitive for the nodes (irregular ones orange); binary GLB when the path ends
// in ".glb", else .gltf with an embedded buffer. Throws LayoutError on a write failure.
void writeLayoutGltf(const QuadLayout& layout, const std::string& path);

// Writes the layout as OBJ when the path ends in ".obj", else as glTF (.gltf or .glb).
void writeLayoutLines(const QuadLayout& layout, const std::string& path);

}  // namespace isoquad
