// Points put back on their exact B-Rep face or edge (for the remeshing): the nearest point of the
// face's surface within its (u, v) bounds (GeomAPI_ProjectPointOnSurf, initialised once per
// face: analytic for elementary surfaces, a grid built once then Newton for the others) or of
// the edge's curve (ShapeAnalysis_Curve).
#include <memory>

#include <BRepAdaptor_Curve.hxx>
#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <GeomAPI_ProjectPointOnSurf.hxx>
#include <ShapeAnalysis_Curve.hxx>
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
    std::vector<std::unique_ptr<GeomAPI_ProjectPointOnSurf>> surface;
    std::vector<double> size;
  };
  auto faces = std::make_shared<Faces>();
  faces->size = face_size;
  for (int i = 1; i <= index.faces.Extent(); ++i) {
    const TopoDS_Face& f = TopoDS::Face(index.faces(i));
    double u0, u1, v0, v1;
    BRepTools::UVBounds(f, u0, u1, v0, v1);
    faces->surface.push_back(std::make_unique<GeomAPI_ProjectPointOnSurf>());
    // BRep_Tool::Surface(face) applies the face's location: the surface is in the shape's space.
    faces->surface.back()->Init(BRep_Tool::Surface(f), u0, u1, v0, v1, kPrecision * face_size[size_t(i - 1)],
                                Extrema_ExtAlgo_Tree);
  }
  return [faces](int face, const std::array<double, 3>& p) {
    GeomAPI_ProjectPointOnSurf& s = *faces->surface[size_t(face)];
    const gp_Pnt x(p[0], p[1], p[2]);
    s.Perform(x);
    if (!s.IsDone() || s.NbPoints() == 0) return p;
    return nearOrSame(s.NearestPoint(), x, faces->size[size_t(face)], p);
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
