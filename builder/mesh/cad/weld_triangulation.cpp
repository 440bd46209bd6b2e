// BRepMesh per face, then one point set: B-Rep vertices first, each edge's polygon once (split
// where longer than the edge's size, new points on the exact curve), each face's own nodes.
// Every face's triangles are re-indexed through its edges' polygons on its triangulation
// (BRep_Tool::PolygonOnTriangulation), which is what makes the faces share their edge points
// exactly and a seam close on itself.
#include <cmath>

#include <BRepAdaptor_Curve.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Tool.hxx>
#include <Poly_PolygonOnTriangulation.hxx>
#include <Poly_Triangulation.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>

#include "mesh/cad/brep_shape.h"
#include "mesh/cad/face_mesh.h"
#include "mesh/mesh_error.h"

namespace isoquad::cad::detail {
namespace {

int addPoint(CadMesh& out, const gp_Pnt& p, int vertex) {
  out.points.push_back({p.X(), p.Y(), p.Z()});
  out.point_vertex.push_back(vertex);
  return int(out.points.size()) - 1;
}

gp_Pnt pointOf(const CadMesh& out, int id) {
  const auto& a = out.points[size_t(id)];
  return gp_Pnt(a[0], a[1], a[2]);
}

// True when the polygon runs from the edge's first parameter to its last.
bool runsForward(const Poly_PolygonOnTriangulation& poly, const Poly_Triangulation& tri, const TopLoc_Location& loc,
                 const CadMesh& out, const CadEdge& c) {
  const int n = poly.NbNodes();
  if (poly.HasParameters()) return poly.Parameter(1) <= poly.Parameter(n);
  // Without parameters: the end nearer the first vertex.
  const gp_Pnt v = pointOf(out, c.vertices[0]);
  return tri.Node(poly.Node(1)).Transformed(loc).SquareDistance(v) <=
         tri.Node(poly.Node(n)).Transformed(loc).SquareDistance(v);
}

// An edge's samples: the parameter of every polyline point and where the polygon's own nodes
// are among them (the rest were inserted to bound the segment length).
struct EdgeSamples {
  std::vector<double> t;
  std::vector<size_t> polygon_at;
};

}  // namespace

void meshFaces(const std::string& name, const TopoDS_Shape& surface, double deflection, double angle_rad) {
  BRepMesh_IncrementalMesh mesher(surface, deflection, /*isRelative=*/false, angle_rad, /*isInParallel=*/false);
  if (!mesher.IsDone()) throw MeshError(name, "BRepMesh could not triangulate the B-Rep");
}

void weldTriangulation(const std::string& name, const BrepIndex& index, const std::vector<double>& edge_size,
                       CadMesh& out) {
  for (int v = 1; v <= index.vertices.Extent(); ++v) addPoint(out, BRep_Tool::Pnt(TopoDS::Vertex(index.vertices(v))), v - 1);

  // Each edge's polyline, from the polygon on its first face's triangulation.
  std::vector<EdgeSamples> samples(size_t(index.edges.Extent()));
  for (int i = 1; i <= index.edges.Extent(); ++i) {
    const TopoDS_Edge& e = TopoDS::Edge(index.edges(i));
    CadEdge& c = out.edges[size_t(i - 1)];
    EdgeSamples& s = samples[size_t(i - 1)];
    const TopoDS_Face& f = TopoDS::Face(index.edge_faces.FindFromKey(e).First());
    TopLoc_Location loc;
    const Handle(Poly_Triangulation)& tri = BRep_Tool::Triangulation(f, loc);
    if (tri.IsNull())
      throw MeshError(name, "BRepMesh left face " + std::to_string(index.faces.FindIndex(f) - 1) + " without triangles");
    const Handle(Poly_PolygonOnTriangulation)& poly = BRep_Tool::PolygonOnTriangulation(e, tri, loc);
    if (poly.IsNull() || poly->NbNodes() < 2 || c.vertices[0] < 0 || c.vertices[1] < 0)
      throw MeshError(name, "BRepMesh left edge " + std::to_string(i - 1) + " without a polygon on its face");
    const int n = poly->NbNodes();
    const bool forward = runsForward(*poly, *tri, loc, out, c);
    const double max_edge = edge_size[size_t(i - 1)];
    const bool split = max_edge > 0 && poly->HasParameters() && c.kind != EdgeKind::kDegenerate;
    BRepAdaptor_Curve curve(e);
    c.points = {c.vertices[0]};
    s.t.clear();
    for (int k = 0; k < n; ++k) {
      const int at = forward ? k + 1 : n - k;
      const double t = poly->HasParameters() ? poly->Parameter(at) : 0.0;
      if (k > 0 && split) {
        // Equal parameter steps: a segment this short is near enough to uniform in length.
        const double t0 = s.t.back();
        const double len = pointOf(out, c.points.back()).Distance(
            k + 1 == n ? pointOf(out, c.vertices[1]) : tri->Node(poly->Node(at)).Transformed(loc));
        const int pieces = int(std::ceil(len / max_edge));
        for (int j = 1; j < pieces; ++j) {
          const double tj = t0 + (t - t0) * j / pieces;
          s.t.push_back(tj);
          c.points.push_back(addPoint(out, curve.Value(tj), -1));
        }
      }
      if (k > 0 && k + 1 < n)
        c.points.push_back(c.kind == EdgeKind::kDegenerate ? c.vertices[0]
                                                           : addPoint(out, tri->Node(poly->Node(at)).Transformed(loc), -1));
      if (k + 1 == n) c.points.push_back(c.vertices[1]);
      s.polygon_at.push_back(c.points.size() - 1);
      s.t.push_back(t);
    }
  }

  // Each face: its edges' polylines give its boundary nodes' points, the rest are new points.
  for (int fi = 1; fi <= index.faces.Extent(); ++fi) {
    const TopoDS_Face& f = TopoDS::Face(index.faces(fi));
    TopLoc_Location loc;
    const Handle(Poly_Triangulation)& tri = BRep_Tool::Triangulation(f, loc);
    if (tri.IsNull()) throw MeshError(name, "BRepMesh left face " + std::to_string(fi - 1) + " without triangles");
    FaceMesh fm;
    for (int k = 1; k <= tri->NbNodes(); ++k)
      fm.addNode(tri->Node(k).Transformed(loc), -1);
    for (int t = 1; t <= tri->NbTriangles(); ++t) {
      int a, b, c;
      tri->Triangle(t).Get(a, b, c);
      fm.tris.push_back({a - 1, b - 1, c - 1});
    }
    const auto fail = [&](int edge, const std::string& what) {
      return MeshError(name, "face " + std::to_string(fi - 1) + ", edge " + std::to_string(edge) + ": " + what);
    };
    for (TopExp_Explorer x(f, TopAbs_EDGE); x.More(); x.Next()) {
      const TopoDS_Edge& e = TopoDS::Edge(x.Current());  // oriented: a seam's two sides in turn
      const int ei = index.edges.FindIndex(e) - 1;
      const CadEdge& c = out.edges[size_t(ei)];
      const EdgeSamples& s = samples[size_t(ei)];
      const Handle(Poly_PolygonOnTriangulation)& poly = BRep_Tool::PolygonOnTriangulation(e, tri, loc);
      if (poly.IsNull() || size_t(poly->NbNodes()) != s.polygon_at.size())
        throw fail(ei, "the faces' triangulations disagree on the edge's points (" +
                           (poly.IsNull() ? std::string("none") : std::to_string(poly->NbNodes())) + " here, " +
                           std::to_string(s.polygon_at.size()) + " on its first face)");
      const int n = poly->NbNodes();
      const bool forward = runsForward(*poly, *tri, loc, out, c);
      std::vector<int> nodes(static_cast<size_t>(n));
      for (int k = 0; k < n; ++k) {
        const int node = poly->Node(forward ? k + 1 : n - k) - 1;
        const int id = c.points[s.polygon_at[size_t(k)]];
        if (fm.point[size_t(node)] >= 0 && fm.point[size_t(node)] != id)
          throw fail(ei, "a triangulation node lies on two B-Rep edges at different points");
        fm.point[size_t(node)] = id;
        nodes[size_t(k)] = node;
      }
      for (int k = 0; k + 1 < n; ++k) {
        const int a = nodes[size_t(k)], b = nodes[size_t(k + 1)];
        std::vector<int> between;
        for (size_t j = s.polygon_at[size_t(k)] + 1; j < s.polygon_at[size_t(k + 1)]; ++j)
          between.push_back(fm.addNode(pointOf(out, c.points[j]), c.points[j]));
        if (!between.empty() && !fm.splitBoundary(a, b, between))
          throw fail(ei, "no triangle of the face lies along the edge's polygon");
      }
    }
    for (size_t k = 0; k < fm.point.size(); ++k)
      if (fm.point[k] < 0) fm.point[k] = addPoint(out, fm.xyz[k], -1);
    const bool reversed = f.Orientation() == TopAbs_REVERSED;
    for (const auto& t : fm.tris) {
      std::array<int, 3> g{fm.point[size_t(t[0])], fm.point[size_t(t[1])], fm.point[size_t(t[2])]};
      if (reversed) std::swap(g[1], g[2]);
      // Two corners on one point: a sliver against a degenerate edge (a pole), dropped.
      if (g[0] == g[1] || g[1] == g[2] || g[0] == g[2]) continue;
      out.triangles.push_back(g);
      out.triangle_face.push_back(fi - 1);
    }
  }
}

}  // namespace isoquad::cad::detail
