#pragma once
// The discrete Levi-Civita connection of a triangle mesh on its dual edges: a tangent frame per
// face and, per edge, the angle by which unfolding across the edge turns one frame into the
// other. Angles of tangent vectors are measured in these frames throughout builder/field.
#include <vector>

#include "mesh/tri_mesh.h"

namespace isoquad::field {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kQuarter = kPi / 2;

struct Connection {
  std::vector<Vec3> x, y, n;   // per face: unit frame (x along its first halfedge, y = n x x)
  // Per edge e (h0 = halfedge(e, 0), A = face(opposite(h0)), B = face(h0)): a direction at
  // angle t in A's frame is at t + kappa[e] in B's after unfolding across e. 0 on boundary edges.
  std::vector<double> kappa;
  // Per edge: |e| / |e*| (|e*| = face centroid to edge midpoint to face centroid), the weight of
  // an angle change across e in the field's Dirichlet energy; 0 on boundary edges.
  std::vector<double> weight;
};

Connection levelCivitaConnection(const TriMesh& mesh);

// Angle of vector v in face f's frame (v need not lie in the plane).
double angleInFace(const Connection& c, int f, const Vec3& v);
// The unit vector at angle t in face f's frame.
Vec3 vectorInFace(const Connection& c, int f, double t);
// t reduced to (-period/2, period/2].
double wrapAngle(double t, double period);
// +1 when crossing h's edge from face(opposite(h)) to face(h) runs along edge orientation
// (h is halfedge 0 of its edge), -1 otherwise.
inline int crossingSign(const TriMesh& m, OpenMesh::HalfedgeHandle h) {
  return m.halfedge_handle(m.edge_handle(h), 0) == h ? 1 : -1;
}
// The interior angle of h's face at h's start vertex (between h and the previous halfedge).
double cornerAngleAtStart(const TriMesh& m, OpenMesh::HalfedgeHandle h);
// The next outgoing halfedge counter-clockwise round from_vertex(h); h must have a face.
inline OpenMesh::HalfedgeHandle ccwOutgoing(const TriMesh& m, OpenMesh::HalfedgeHandle h) {
  return m.opposite_halfedge_handle(m.prev_halfedge_handle(h));
}

}  // namespace isoquad::field
