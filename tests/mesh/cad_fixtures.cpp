// The OpenCASCADE side of cad_test.cpp (OpenCASCADE's Handle() macro and OpenMesh's headers
// cannot meet in one translation unit): shapes built and written as STEP or BREP.
#include "cad_fixtures.h"

#include <BRepAlgoAPI_Common.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Writer.hxx>
#include <Interface_Static.hxx>
#include <STEPControl_Writer.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>

#include <cmath>
#include <stdexcept>

namespace cad_fixtures {
namespace {

std::string tmp(const std::string& name) { return std::string(ISOQUAD_TEST_OUT) + "/cad_" + name; }

std::string writeStep(const TopoDS_Shape& shape, const std::string& name, const char* unit) {
  const std::string path = tmp(name);
  STEPControl_Writer w;
  Interface_Static::SetCVal("write.step.unit", unit);
  const bool ok = w.Transfer(shape, STEPControl_AsIs) == IFSelect_RetDone && w.Write(path.c_str()) == IFSelect_RetDone;
  Interface_Static::SetCVal("write.step.unit", "MM");
  if (!ok) throw std::runtime_error("cannot write " + path);
  return path;
}

std::string writeBrep(const TopoDS_Shape& shape, const std::string& name) {
  const std::string path = tmp(name);
  if (!BRepTools::Write(shape, path.c_str())) throw std::runtime_error("cannot write " + path);
  return path;
}

// IGES in its B-Rep mode (faces, edges and vertices as entities 510/504/502 in a 186 solid).
std::string writeIges(const TopoDS_Shape& shape, const std::string& name) {
  const std::string path = tmp(name);
  IGESControl_Controller::Init();
  IGESControl_Writer w("MM", /*modecr=BRep*/ 1);
  if (!w.AddShape(shape) || (w.ComputeModel(), !w.Write(path.c_str()))) throw std::runtime_error("cannot write " + path);
  return path;
}

TopoDS_Shape box(double x = 10, double y = 20, double z = 30) { return BRepPrimAPI_MakeBox(x, y, z).Shape(); }

// A box with its four vertical edges rounded (radius 3): the fillets meet the sides tangentially.
TopoDS_Shape filletedBox(double x = 10, double y = 20, double z = 30) {
  TopoDS_Shape b = box(x, y, z);
  BRepFilletAPI_MakeFillet fillet(b);
  TopTools_IndexedMapOfShape edges;
  TopExp::MapShapes(b, TopAbs_EDGE, edges);
  for (int i = 1; i <= edges.Extent(); ++i) {
    TopoDS_Vertex a, c;
    TopExp::Vertices(TopoDS::Edge(edges(i)), a, c);
    gp_Pnt p = BRep_Tool::Pnt(a), q = BRep_Tool::Pnt(c);
    if (std::abs(p.X() - q.X()) < 1e-9 && std::abs(p.Y() - q.Y()) < 1e-9) fillet.Add(3.0, TopoDS::Edge(edges(i)));
  }
  return fillet.Shape();
}

// An x by y by z box whose side y = y is replaced by a vertical cylinder of radius y round the
// middle of the side y = 0: six faces of four corners each, like the box, one of them curved.
TopoDS_Shape archedBox(double x, double y, double z) {
  const TopoDS_Shape round = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(x / 2, 0, -1), gp_Dir(0, 0, 1)), y, z + 2).Shape();
  return BRepAlgoAPI_Common(box(x, y, z), round).Shape();
}

// A tee: a cylinder of radius 10 along x (x from -30 to 30) with one of radius 5 along z fused on
// it (z up to 25). Their junction is a curved crease between faces of different sizes.
TopoDS_Shape tee() {
  const TopoDS_Shape main = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(-30, 0, 0), gp::DX()), 10, 60).Shape();
  const TopoDS_Shape branch = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 0), gp::DZ()), 5, 25).Shape();
  return BRepAlgoAPI_Fuse(main, branch).Shape();
}

TopoDS_Shell fiveFaces() {
  BRep_Builder b;
  TopoDS_Shell open;
  b.MakeShell(open);
  int k = 0;
  for (TopExp_Explorer f(box(), TopAbs_FACE); f.More(); f.Next())
    if (k++ < 5) b.Add(open, f.Current());
  return open;
}

}  // namespace

std::string boxStep(const std::string& name, const char* unit) { return writeStep(box(), name, unit); }
std::string filletedBoxStep(const std::string& name) { return writeStep(filletedBox(), name, "MM"); }
std::string filletedBoxStep(const std::string& name, double x, double y, double z) {
  return writeStep(filletedBox(x, y, z), name, "MM");
}
std::string archedBoxStep(const std::string& name, double x, double y, double z) {
  return writeStep(archedBox(x, y, z), name, "MM");
}
std::string archedBoxIges(const std::string& name, double x, double y, double z) {
  return writeIges(archedBox(x, y, z), name);
}
std::string filletedBoxIges(const std::string& name, double x, double y, double z) {
  return writeIges(filletedBox(x, y, z), name);
}
std::string teeStep(const std::string& name) { return writeStep(tee(), name, "MM"); }
std::string cylinderStep(const std::string& name) { return writeStep(BRepPrimAPI_MakeCylinder(5, 10).Shape(), name, "MM"); }
std::string boxBrep(const std::string& name) { return writeBrep(box(), name); }

std::string assemblyStep(const std::string& name) {
  TopoDS_Compound two;
  BRep_Builder b;
  b.MakeCompound(two);
  b.Add(two, box());
  b.Add(two, BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(50, 0, 0), gp::DZ()), 5, 10).Shape());
  return writeStep(two, name, "MM");
}

std::string openSolidBrep(const std::string& name) {
  BRep_Builder b;
  TopoDS_Solid solid;
  b.MakeSolid(solid);
  b.Add(solid, fiveFaces());
  return writeBrep(solid, name);
}

std::string openShellBrep(const std::string& name) { return writeBrep(fiveFaces(), name); }

std::string vertexBrep(const std::string& name) { return writeBrep(BRepBuilderAPI_MakeVertex(gp_Pnt(1, 2, 3)).Shape(), name); }

}  // namespace cad_fixtures
