#pragma once
// Internal to builder/mesh/cad (includes OpenCASCADE): the steps of readCad, one file each.
#include <string>

#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS_Shape.hxx>

#include "mesh/cad/read_cad.h"

namespace isoquad::cad::detail {

struct LoadedShape {
  TopoDS_Shape shape;      // as transferred, in the reader's unit (`reader_unit_mm` mm each)
  std::string format;      // "step", "iges", "brep"
  std::string file_unit;   // as the file names it, lower case ("" when the format has none)
  double file_unit_mm = 0; // millimetres per file unit (0: unknown)
  double reader_unit_mm = 1;  // millimetres per unit of `shape`
};

// Returns the shape in `bytes` (format from the extension of `name`); throws MeshError(name).
LoadedShape loadShape(const std::string& name, const std::string& bytes);

// Returns the one solid or shell of `shape` (loose faces sewn into a shell, `sewn` set);
// fills the solid/shell/face counts of `summary`; throws MeshError(name) for no faces, several
// solids, several shells, or a solid with free edges.
TopoDS_Shape pickSurface(const std::string& name, const TopoDS_Shape& shape, CadSummary& summary);

// The B-Rep's faces, edges and vertices numbered (0-based ids = OpenCASCADE's index - 1).
struct BrepIndex {
  TopTools_IndexedMapOfShape faces, edges, vertices;
  TopTools_IndexedDataMapOfShapeListOfShape edge_faces;  // each edge's faces, each face once
  explicit BrepIndex(const TopoDS_Shape& surface);
};

// Sets out.edges[e].kind, crease_deg, vertices and out_tangent for every edge; throws
// MeshError(name) for an edge with more than two faces.
void classifyEdges(const std::string& name, const BrepIndex& index, CadMesh& out);

// Triangulates `surface` (BRepMesh, absolute `deflection`, `angle_rad`; then no triangle edge
// longer than `max_edge`, 0: no limit) and fills out.points, triangles, triangle_face,
// point_vertex and the edges' polylines: the faces' triangulations joined through each edge's
// polygon on them, so neighbouring faces share their edge points exactly. Throws MeshError(name)
// when a face has no triangulation or two faces disagree on an edge.
void weldTriangulation(const std::string& name, const TopoDS_Shape& surface, const BrepIndex& index,
                       double deflection, double angle_rad, double max_edge, CadMesh& out);

// Returns the short name of the unit of `mm` millimetres ("mm", "m", "in", "cm", "ft", "um"),
// or "" when it is none of these.
std::string unitName(double mm);

// Returns the millimetres per unit named `unit` ("mm", "millimetre", "inch", "m", ...; 0 if unknown).
double millimetresPer(const std::string& unit);

}  // namespace isoquad::cad::detail
