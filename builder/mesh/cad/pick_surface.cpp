// The one solid or shell a file must hold; loose faces sewn into a shell.
#include <cmath>

#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <Precision.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Shell.hxx>

#include "mesh/cad/brep_shape.h"
#include "mesh/mesh_error.h"

namespace isoquad::cad::detail {
namespace {

size_t count(const TopoDS_Shape& s, TopAbs_ShapeEnum type) {
  TopTools_IndexedMapOfShape m;
  TopExp::MapShapes(s, type, m);
  return size_t(m.Extent());
}

// Edges of `s` with one face that are neither seams nor degenerate: the shell's boundary.
size_t freeEdges(const TopoDS_Shape& s) {
  TopTools_IndexedDataMapOfShapeListOfShape edge_faces;
  TopExp::MapShapesAndUniqueAncestors(s, TopAbs_EDGE, TopAbs_FACE, edge_faces);
  size_t n = 0;
  for (int i = 1; i <= edge_faces.Extent(); ++i) {
    const TopoDS_Edge& e = TopoDS::Edge(edge_faces.FindKey(i));
    const auto& faces = edge_faces.FindFromIndex(i);
    if (faces.Extent() == 1 && !BRep_Tool::Degenerated(e) && !BRep_Tool::IsClosed(e, TopoDS::Face(faces.First()))) ++n;
  }
  return n;
}

// Loose faces within this fraction of the bounding-box diagonal of each other are joined by
// sewing: 1e-5 is 1 um on a 100 mm part, the order of the tolerances CAD exchange works to.
constexpr double kSewingGap = 1e-5;

TopoDS_Shape sew(const TopoDS_Shape& shape) {
  Bnd_Box box;
  BRepBndLib::Add(shape, box);
  const double diag = box.IsVoid() ? 0 : std::sqrt(box.SquareExtent());
  BRepBuilderAPI_Sewing sewing(std::max(kSewingGap * diag, Precision::Confusion()));
  for (TopExp_Explorer f(shape, TopAbs_FACE); f.More(); f.Next()) sewing.Add(f.Current());
  sewing.Perform();
  return sewing.SewedShape();
}

}  // namespace

TopoDS_Shape pickSurface(const std::string& name, const TopoDS_Shape& shape, CadSummary& summary) {
  const size_t faces = count(shape, TopAbs_FACE);
  summary.solids = count(shape, TopAbs_SOLID);
  summary.shells = count(shape, TopAbs_SHELL);
  if (faces == 0) throw MeshError(name, "no faces in the file (a CAD surface or solid is expected)");
  if (summary.solids > 1)
    throw MeshError(name, "an assembly of " + std::to_string(summary.solids) +
                              " solids (one solid or one shell expected: export the part alone)");
  TopoDS_Shape surface;
  if (summary.solids == 1) {
    TopExp_Explorer s(shape, TopAbs_SOLID);
    surface = s.Current();
    if (count(surface, TopAbs_FACE) != faces)
      throw MeshError(name, std::to_string(faces - count(surface, TopAbs_FACE)) +
                                " faces lie outside the file's solid (one solid or one shell expected)");
    if (size_t n = freeEdges(surface))
      throw MeshError(name, "open shell where a solid was expected: the solid's faces leave " + std::to_string(n) +
                                " edges with one face only");
  } else {
    TopExp_Explorer s(shape, TopAbs_SHELL);
    if (summary.shells == 1 && count(s.Current(), TopAbs_FACE) == faces) {
      surface = s.Current();
    } else {
      surface = sew(shape);
      summary.sewn = true;
      const size_t shells = count(surface, TopAbs_SHELL);
      if (shells > 1)
        throw MeshError(name, "the faces form " + std::to_string(shells) +
                                  " separate shells after sewing (one solid or one shell expected)");
      if (shells == 0) {  // a single face: a shell of one
        TopoDS_Shell shell;
        BRep_Builder b;
        b.MakeShell(shell);
        for (TopExp_Explorer f(surface, TopAbs_FACE); f.More(); f.Next()) b.Add(shell, f.Current());
        surface = shell;
      }
    }
  }
  summary.faces = count(surface, TopAbs_FACE);
  return surface;
}

}  // namespace isoquad::cad::detail
