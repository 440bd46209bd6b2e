#include "field/connection.h"

#include <algorithm>
#include <cmath>

namespace isoquad::field {

Connection levelCivitaConnection(const TriMesh& mesh) {
  Connection c;
  const size_t nf = mesh.n_faces();
  c.x.resize(nf), c.y.resize(nf), c.n.resize(nf);
  std::vector<Vec3> centroid(nf);
  for (auto f : mesh.faces()) {
    const auto h = mesh.halfedge_handle(f);
    const Vec3 p0 = mesh.point(mesh.from_vertex_handle(h)), p1 = mesh.point(mesh.to_vertex_handle(h)),
               p2 = mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h)));
    Vec3 n = OpenMesh::cross(p1 - p0, p2 - p0), x = p1 - p0;
    const double ln = n.norm(), lx = x.norm();
    const size_t i = size_t(f.idx());
    c.n[i] = ln > 0 ? n / ln : Vec3(0, 0, 1);
    c.x[i] = lx > 0 ? x / lx : Vec3(1, 0, 0);
    c.y[i] = OpenMesh::cross(c.n[i], c.x[i]);
    centroid[i] = (p0 + p1 + p2) / 3.0;
  }
  c.kappa.assign(mesh.n_edges(), 0.0);
  c.weight.assign(mesh.n_edges(), 0.0);
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) continue;
    const auto h0 = mesh.halfedge_handle(e, 0);
    const int b = mesh.face_handle(h0).idx(), a = mesh.face_handle(mesh.opposite_halfedge_handle(h0)).idx();
    const Vec3 p = mesh.point(mesh.from_vertex_handle(h0)), q = mesh.point(mesh.to_vertex_handle(h0));
    const Vec3 d = q - p, mid = (p + q) / 2.0;
    c.kappa[size_t(e.idx())] = wrapAngle(angleInFace(c, b, d) - angleInFace(c, a, d), 2 * kPi);
    const double dual = (centroid[size_t(a)] - mid).norm() + (mid - centroid[size_t(b)]).norm();
    c.weight[size_t(e.idx())] = dual > 0 ? d.norm() / dual : 0.0;
  }
  return c;
}

double angleInFace(const Connection& c, int f, const Vec3& v) {
  return std::atan2(OpenMesh::dot(v, c.y[size_t(f)]), OpenMesh::dot(v, c.x[size_t(f)]));
}

Vec3 vectorInFace(const Connection& c, int f, double t) {
  return std::cos(t) * c.x[size_t(f)] + std::sin(t) * c.y[size_t(f)];
}

double wrapAngle(double t, double period) {
  double r = t - period * std::round(t / period);
  if (r <= -period / 2) r += period;
  return r;
}

double cornerAngleAtStart(const TriMesh& m, OpenMesh::HalfedgeHandle h) {
  const Vec3 o = m.point(m.from_vertex_handle(h));
  const Vec3 a = m.point(m.to_vertex_handle(h)) - o, b = m.point(m.from_vertex_handle(m.prev_halfedge_handle(h))) - o;
  const double la = a.norm(), lb = b.norm();
  if (!(la > 0 && lb > 0)) return 0;
  return std::atan2(OpenMesh::cross(a, b).norm(), OpenMesh::dot(a, b));
}

}  // namespace isoquad::field
