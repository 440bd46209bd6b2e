// How the faces of each B-Rep edge meet: the angle between their normals sampled along the
// edge (exact surfaces, no triangulation), with OpenCASCADE's stored continuity as an override.
#include <algorithm>
#include <cmath>

#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepLProp_SLProps.hxx>
#include <BRep_Tool.hxx>
#include <Geom2d_Curve.hxx>
#include <Precision.hxx>
#include <TopExp.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Vertex.hxx>

#include "mesh/cad/brep_shape.h"
#include "mesh/mesh_error.h"

namespace isoquad::cad::detail {
namespace {

// Normals are compared at this many parameters along each edge (at the midpoints of equal
// parameter steps, so no sample sits on an end vertex, where a face may be singular).
constexpr int kSamples = 24;

// Returns the outward normal of `face` at edge parameter t (false where it is undefined).
bool normalAt(const TopoDS_Edge& e, const TopoDS_Face& face, const BRepAdaptor_Surface& s, double t, gp_Dir& n) {
  double a, b;
  Handle(Geom2d_Curve) pc = BRep_Tool::CurveOnSurface(e, face, a, b);
  if (pc.IsNull()) return false;
  gp_Pnt2d uv = pc->Value(t);
  BRepLProp_SLProps props(s, uv.X(), uv.Y(), 1, Precision::Confusion());
  if (!props.IsNormalDefined()) return false;
  n = props.Normal();
  if (face.Orientation() == TopAbs_REVERSED) n.Reverse();
  return true;
}

double creaseDeg(const TopoDS_Edge& e, const TopoDS_Face& f1, const TopoDS_Face& f2) {
  BRepAdaptor_Surface s1(f1), s2(f2);
  double a, b;
  BRep_Tool::Range(e, a, b);
  double worst = 0;
  for (int k = 0; k < kSamples; ++k) {
    const double t = a + (k + 0.5) / kSamples * (b - a);
    gp_Dir n1, n2;
    if (!normalAt(e, f1, s1, t, n1) || !normalAt(e, f2, s2, t, n2)) continue;
    worst = std::max(worst, n1.Angle(n2) * 180.0 / M_PI);
  }
  return worst;
}

std::array<double, 3> unit(const gp_Vec& v) {
  const double m = v.Magnitude();
  if (m <= gp::Resolution()) return {0, 0, 0};
  return {v.X() / m, v.Y() / m, v.Z() / m};
}

}  // namespace

void classifyEdges(const std::string& name, const BrepIndex& index, CadMesh& out) {
  out.edges.assign(size_t(index.edges.Extent()), CadEdge{});
  for (int i = 1; i <= index.edges.Extent(); ++i) {
    const TopoDS_Edge& e = TopoDS::Edge(index.edges(i));
    CadEdge& c = out.edges[size_t(i - 1)];
    TopoDS_Vertex v1, v2;
    TopExp::Vertices(e, v1, v2);  // v1 at the first parameter, v2 at the last
    c.vertices = {v1.IsNull() ? -1 : index.vertices.FindIndex(v1) - 1, v2.IsNull() ? -1 : index.vertices.FindIndex(v2) - 1};
    const auto& faces = index.edge_faces.FindFromKey(e);
    if (BRep_Tool::Degenerated(e)) {
      c.kind = EdgeKind::kDegenerate;
      continue;
    }
    BRepAdaptor_Curve curve(e);
    gp_Pnt p;
    gp_Vec d;
    curve.D1(curve.FirstParameter(), p, d);
    c.out_tangent[0] = unit(d);
    curve.D1(curve.LastParameter(), p, d);
    c.out_tangent[1] = unit(-d);
    if (faces.Extent() > 2)
      throw MeshError(name, "edge " + std::to_string(i - 1) + " is shared by " + std::to_string(faces.Extent()) +
                                " faces (a non-manifold B-Rep)");
    const TopoDS_Face& f1 = TopoDS::Face(faces.First());
    if (faces.Extent() == 1) {
      c.kind = BRep_Tool::IsClosed(e, f1) ? EdgeKind::kSeam : EdgeKind::kFree;
      continue;
    }
    const TopoDS_Face& f2 = TopoDS::Face(faces.Last());
    c.crease_deg = creaseDeg(e, f1, f2);
    const bool stored_smooth = BRep_Tool::Continuity(e, f1, f2) >= GeomAbs_G1;
    c.kind = stored_smooth || c.crease_deg <= kTangentDeg ? EdgeKind::kTangent : EdgeKind::kCrease;
  }
}

}  // namespace isoquad::cad::detail
