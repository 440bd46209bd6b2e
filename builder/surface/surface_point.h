#pragma once
// Points and polylines that live on a triangle mesh rather than on its vertices (design
// decision 1): a vertex, a point on an edge, or a point inside a face. Every later stage
// (cut curves, iso-curves, layout arcs) is built from these.
#include <array>
#include <vector>

#include "mesh/tri_mesh.h"

namespace isoquad {

struct SurfacePoint {
  enum class Kind { Vertex, Edge, Face };
  Kind kind = Kind::Vertex;
  // Vertex: the vertex. Edge: the edge, with t measured from from_vertex(halfedge(e, 0))
  // towards its to_vertex. Face: the face, with barycentrics w.r.t. face_corners(mesh, f).
  int index = -1;
  double t = 0.0;
  std::array<double, 3> bary{1.0, 0.0, 0.0};

  // Returns the point at vertex v.
  static SurfacePoint at_vertex(OpenMesh::VertexHandle v);
  // Returns the point at parameter t along edge e (see `t` above).
  static SurfacePoint on_edge(OpenMesh::EdgeHandle e, double t);
  // Returns the point in face f with barycentrics b (in face_corners order).
  static SurfacePoint in_face(OpenMesh::FaceHandle f, std::array<double, 3> b);

  bool is_vertex() const { return kind == Kind::Vertex; }
  bool is_edge() const { return kind == Kind::Edge; }
  bool is_face() const { return kind == Kind::Face; }
};

// A polyline of surface points; consecutive points share a face (or an edge) of the mesh.
struct SurfaceCurve {
  std::vector<SurfacePoint> points;
  bool closed = false;  // last point connects back to the first
};

// Returns the three corners of face f in the order barycentrics refer to.
std::array<OpenMesh::VertexHandle, 3> face_corners(const TriMesh& mesh, OpenMesh::FaceHandle f);
// Returns true if p names an existing, non-deleted element and its parameters are finite.
bool is_valid(const TriMesh& mesh, const SurfacePoint& p);
// Returns the 3D position of p (p must be is_valid on this mesh).
Vec3 position(const TriMesh& mesh, const SurfacePoint& p);
// Returns the value at p of the piecewise-linear function with vertex values `f` (one per vertex).
double interpolate(const TriMesh& mesh, const std::vector<double>& f, const SurfacePoint& p);
// Returns p moved to the lowest-dimensional element it lies on within eps (in t/barycentric units).
SurfacePoint canonical(const TriMesh& mesh, const SurfacePoint& p, double eps = 1e-9);
// Returns the faces that contain p (1 for a face point, 1-2 for an edge, the fan for a vertex).
std::vector<OpenMesh::FaceHandle> incident_faces(const TriMesh& mesh, const SurfacePoint& p);
// Returns p's barycentrics in face f, or false if p does not lie on f's closure.
bool barycentric_in_face(const TriMesh& mesh, const SurfacePoint& p, OpenMesh::FaceHandle f,
                         std::array<double, 3>& out);
// Returns the point with barycentrics b in face f, reduced to an edge or vertex point when it lies there.
SurfacePoint from_barycentric(const TriMesh& mesh, OpenMesh::FaceHandle f, std::array<double, 3> b,
                              double eps = 1e-9);
// Returns the point of the given faces nearest to x (invalid when `faces` is empty).
SurfacePoint nearest_in_faces(const TriMesh& mesh, const Vec3& x, const std::vector<OpenMesh::FaceHandle>& faces);
// Returns a face whose closure holds both a and b, or an invalid handle if there is none.
OpenMesh::FaceHandle common_face(const TriMesh& mesh, const SurfacePoint& a, const SurfacePoint& b);
// Returns true if a and b denote the same point (same element after canonical(), close parameters).
bool same_point(const TriMesh& mesh, const SurfacePoint& a, const SurfacePoint& b, double eps = 1e-9);
// Returns the 3D polyline of the curve (closed curves repeat the first point at the end).
std::vector<Vec3> positions(const TriMesh& mesh, const SurfaceCurve& c);
// Returns the 3D length of the curve.
double length(const TriMesh& mesh, const SurfaceCurve& c);
// Returns the curve through the given vertices (an edge path, or any vertices that pairwise share a face).
SurfaceCurve curve_from_vertices(const std::vector<int>& vertices, bool closed);
// Returns the index of the first pair of consecutive points with no common face, or -1 if every segment lies in a face.
int first_broken_segment(const TriMesh& mesh, const SurfaceCurve& c);

}  // namespace isoquad
