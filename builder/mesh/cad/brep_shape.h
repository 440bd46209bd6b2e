#pragma once
// Internal to builder/mesh/cad (includes OpenCASCADE): the steps of readCad, one file each.
#include <string>
#include <vector>

#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS_Shape.hxx>

#include "mesh/cad/read_cad.h"
#include "mesh/cad/remesh_faces.h"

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

// Triangulates every face of `surface` with BRepMesh (absolute linear `deflection`, angular
// `angle_rad`); throws MeshError(name) when it fails.
void meshFaces(const std::string& name, const TopoDS_Shape& surface, double deflection, double angle_rad);

// Fills out.points, triangles, triangle_face, point_vertex and the edges' polylines from the
// faces' BRepMesh triangulations, joined through each edge's polygon on them, so neighbouring
// faces share their edge points exactly; an edge's segments longer than edge_size[e] (> 0) are
// split at equal parameter steps, the new points on the exact curve. Throws MeshError(name) when
// a face has no triangulation or two faces disagree on an edge.
void weldTriangulation(const std::string& name, const BrepIndex& index, const std::vector<double>& edge_size,
                       CadMesh& out);

// Returns the triangle size each face is remeshed to (output of meshFaces needed): `max_edge`,
// shortened on a curved face so that an edge turns the normal by at most `angle_rad` and strays
// from the surface by at most `deflection` (all absolute, the shape's unit; max_edge 0: all 0).
std::vector<double> faceSizes(const BrepIndex& index, double max_edge, double deflection, double angle_rad);

// Returns each edge's longest segment: the smallest size of the faces beside it.
std::vector<double> edgeSizes(const BrepIndex& index, const std::vector<double>& face_size);

// Returns the projection onto the exact faces (edges) of `index`, by face (edge) id; it keeps
// their geometry. A point is left where it is when its nearest surface (curve) point is more
// than half the face's (edge's) size away.
Projector faceProjector(const BrepIndex& index, const std::vector<double>& face_size);
Projector edgeProjector(const BrepIndex& index, const std::vector<double>& edge_size);

// Returns the short name of the unit of `mm` millimetres ("mm", "m", "in", "cm", "ft", "um"),
// or "" when it is none of these.
std::string unitName(double mm);

// Returns the millimetres per unit named `unit` ("mm", "millimetre", "inch", "m", ...; 0 if unknown).
double millimetresPer(const std::string& unit);

}  // namespace isoquad::cad::detail
