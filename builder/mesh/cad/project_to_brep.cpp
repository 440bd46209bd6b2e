// Points put back on their exact B-Rep face or edge (for the remeshing): the nearest point of the
// face's surface (ShapeAnalysis_Surface: analytic for elementary surfaces, a cached grid then
// Newton for B-splines; periodic and singular surfaces handled) or of the edge's curve
// (ShapeAnalysis_Curve).
#include <memory>

#include <BRepAdaptor_Curve.hxx>
#include <BRep_Tool.hxx>
#include <ShapeAnalysis_Curve.hxx>
#include <ShapeAnalysis_Surface.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>

#include "mesh/cad/brep_shape.h"

namespace isoquad::cad::detail {
namespace {

// A move longer than half the local triangle size is a jump to another sheet of the surface or
// another stretch of the curve (the face or edge is a trimmed piece of it), not a return onto
// it: the point then stays where it is.
std::array<double, 3> nearOrSame(const gp_Pnt& q, const gp_Pnt& x, double size, const std::array<double, 3>& p) {
  if (!(q.Distance(x) < 0.5 * size)) return p;
  return {q.X(), q.Y(), q.Z()};
}

// Precision of the nearest-point searches, in space: far below any deflection a part is met to.
constexpr double kPrecision = 1e-4;

}  // namespace

Projector faceProjector(const BrepIndex& index, const std::vector<double>& face_size) {
  struct Faces {
    std::vector<Handle(ShapeAnalysis_Surface)> surface;
    std::vector<double> size;
  };
  auto faces = std::make_shared<Faces>();
  faces->size = face_size;
  for (int i = 1; i <= index.faces.Extent(); ++i)
    // BRep_Tool::Surface(face) applies the face's location: the surface is in the shape's space.
    faces->surface.push_back(new ShapeAnalysis_Surface(BRep_Tool::Surface(TopoDS::Face(index.faces(i)))));
  return [faces](int face, const std::array<double, 3>& p) {
    ShapeAnalysis_Surface& s = *faces->surface[size_t(face)];
    const gp_Pnt x(p[0], p[1], p[2]);
    const double h = faces->size[size_t(face)];
    return nearOrSame(s.Value(s.ValueOfUV(x, kPrecision * h)), x, h, p);
  };
}

Projector edgeProjector(const BrepIndex& index, const std::vector<double>& edge_size) {
  struct Edges {
    std::vector<BRepAdaptor_Curve> curve;  // in the shape's space (the edge's location applied)
    std::vector<double> size;
  };
  auto edges = std::make_shared<Edges>();
  edges->size = edge_size;
  for (int i = 1; i <= index.edges.Extent(); ++i) {
    const TopoDS_Edge& e = TopoDS::Edge(index.edges(i));
    edges->curve.emplace_back();
    if (!BRep_Tool::Degenerated(e)) edges->curve.back().Initialize(e);
  }
  return [edges](int edge, const std::array<double, 3>& p) {
    const double h = edges->size[size_t(edge)];
    const gp_Pnt x(p[0], p[1], p[2]);
    gp_Pnt q;
    double t = 0;
    ShapeAnalysis_Curve().Project(edges->curve[size_t(edge)], x, kPrecision * h, q, t);
    return nearOrSame(q, x, h, p);
  };
}

}  // namespace isoquad::cad::detail
