#include "surface/surface_point.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace isoquad {

using OpenMesh::EdgeHandle;
using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;

SurfacePoint SurfacePoint::at_vertex(VertexHandle v) {
  SurfacePoint p;
  p.kind = Kind::Vertex;
  p.index = v.idx();
  return p;
}

SurfacePoint SurfacePoint::on_edge(EdgeHandle e, double t) {
  SurfacePoint p;
  p.kind = Kind::Edge;
  p.index = e.idx();
  p.t = t;
  return p;
}

SurfacePoint SurfacePoint::in_face(FaceHandle f, std::array<double, 3> b) {
  SurfacePoint p;
  p.kind = Kind::Face;
  p.index = f.idx();
  p.bary = b;
  return p;
}

std::array<VertexHandle, 3> face_corners(const TriMesh& mesh, FaceHandle f) {
  HalfedgeHandle h0 = mesh.halfedge_handle(f);
  HalfedgeHandle h1 = mesh.next_halfedge_handle(h0);
  return {mesh.from_vertex_handle(h0), mesh.to_vertex_handle(h0), mesh.to_vertex_handle(h1)};
}

bool is_valid(const TriMesh& mesh, const SurfacePoint& p) {
  if (p.index < 0) return false;
  switch (p.kind) {
    case SurfacePoint::Kind::Vertex:
      return p.index < int(mesh.n_vertices()) && !mesh.status(VertexHandle(p.index)).deleted();
    case SurfacePoint::Kind::Edge:
      return p.index < int(mesh.n_edges()) && !mesh.status(EdgeHandle(p.index)).deleted() &&
             std::isfinite(p.t) && p.t >= 0.0 && p.t <= 1.0;
    case SurfacePoint::Kind::Face:
      if (p.index >= int(mesh.n_faces()) || mesh.status(FaceHandle(p.index)).deleted()) return false;
      for (double b : p.bary)
        if (!std::isfinite(b) || b < -1e-12) return false;
      return std::abs(p.bary[0] + p.bary[1] + p.bary[2] - 1.0) < 1e-9;
  }
  return false;
}

Vec3 position(const TriMesh& mesh, const SurfacePoint& p) {
  switch (p.kind) {
    case SurfacePoint::Kind::Vertex:
      return mesh.point(VertexHandle(p.index));
    case SurfacePoint::Kind::Edge: {
      HalfedgeHandle h = mesh.halfedge_handle(EdgeHandle(p.index), 0);
      return (1.0 - p.t) * mesh.point(mesh.from_vertex_handle(h)) + p.t * mesh.point(mesh.to_vertex_handle(h));
    }
    case SurfacePoint::Kind::Face: {
      auto c = face_corners(mesh, FaceHandle(p.index));
      return p.bary[0] * mesh.point(c[0]) + p.bary[1] * mesh.point(c[1]) + p.bary[2] * mesh.point(c[2]);
    }
  }
  return Vec3(0, 0, 0);
}

double interpolate(const TriMesh& mesh, const std::vector<double>& f, const SurfacePoint& p) {
  switch (p.kind) {
    case SurfacePoint::Kind::Vertex:
      return f[p.index];
    case SurfacePoint::Kind::Edge: {
      HalfedgeHandle h = mesh.halfedge_handle(EdgeHandle(p.index), 0);
      return (1.0 - p.t) * f[mesh.from_vertex_handle(h).idx()] + p.t * f[mesh.to_vertex_handle(h).idx()];
    }
    case SurfacePoint::Kind::Face: {
      auto c = face_corners(mesh, FaceHandle(p.index));
      return p.bary[0] * f[c[0].idx()] + p.bary[1] * f[c[1].idx()] + p.bary[2] * f[c[2].idx()];
    }
  }
  return 0.0;
}

// Edge between corners i and (i+1)%3 of face f, and whether its halfedge 0 runs the same way.
static EdgeHandle face_edge(const TriMesh& mesh, FaceHandle f, int i, bool& forward) {
  HalfedgeHandle h = mesh.halfedge_handle(f);
  for (int k = 0; k < i; ++k) h = mesh.next_halfedge_handle(h);
  EdgeHandle e = mesh.edge_handle(h);
  forward = (mesh.halfedge_handle(e, 0) == h);
  return e;
}

SurfacePoint from_barycentric(const TriMesh& mesh, FaceHandle f, std::array<double, 3> b, double eps) {
  for (double& x : b) x = std::max(0.0, x);
  double s = b[0] + b[1] + b[2];
  if (s <= 0.0) return SurfacePoint::at_vertex(face_corners(mesh, f)[0]);
  for (double& x : b) x /= s;
  auto c = face_corners(mesh, f);
  for (int i = 0; i < 3; ++i)
    if (b[i] >= 1.0 - eps) return SurfacePoint::at_vertex(c[i]);
  for (int i = 0; i < 3; ++i) {
    int opp = (i + 2) % 3;  // corner opposite edge (i, i+1)
    if (b[opp] <= eps) {
      bool fwd;
      EdgeHandle e = face_edge(mesh, f, i, fwd);
      double t = b[(i + 1) % 3] / (b[i] + b[(i + 1) % 3]);
      return SurfacePoint::on_edge(e, fwd ? t : 1.0 - t);
    }
  }
  return SurfacePoint::in_face(f, b);
}

SurfacePoint canonical(const TriMesh& mesh, const SurfacePoint& p, double eps) {
  switch (p.kind) {
    case SurfacePoint::Kind::Vertex:
      return p;
    case SurfacePoint::Kind::Edge: {
      HalfedgeHandle h = mesh.halfedge_handle(EdgeHandle(p.index), 0);
      if (p.t <= eps) return SurfacePoint::at_vertex(mesh.from_vertex_handle(h));
      if (p.t >= 1.0 - eps) return SurfacePoint::at_vertex(mesh.to_vertex_handle(h));
      return p;
    }
    case SurfacePoint::Kind::Face:
      return from_barycentric(mesh, FaceHandle(p.index), p.bary, eps);
  }
  return p;
}

std::vector<FaceHandle> incident_faces(const TriMesh& mesh, const SurfacePoint& p) {
  std::vector<FaceHandle> out;
  switch (p.kind) {
    case SurfacePoint::Kind::Vertex:
      for (FaceHandle f : mesh.vf_range(VertexHandle(p.index))) out.push_back(f);
      break;
    case SurfacePoint::Kind::Edge:
      for (int i = 0; i < 2; ++i) {
        FaceHandle f = mesh.face_handle(mesh.halfedge_handle(EdgeHandle(p.index), i));
        if (f.is_valid()) out.push_back(f);
      }
      break;
    case SurfacePoint::Kind::Face:
      out.push_back(FaceHandle(p.index));
      break;
  }
  return out;
}

bool barycentric_in_face(const TriMesh& mesh, const SurfacePoint& p, FaceHandle f, std::array<double, 3>& out) {
  auto c = face_corners(mesh, f);
  switch (p.kind) {
    case SurfacePoint::Kind::Vertex:
      for (int i = 0; i < 3; ++i)
        if (c[i].idx() == p.index) {
          out = {0, 0, 0};
          out[i] = 1.0;
          return true;
        }
      return false;
    case SurfacePoint::Kind::Edge: {
      HalfedgeHandle h = mesh.halfedge_handle(EdgeHandle(p.index), 0);
      VertexHandle a = mesh.from_vertex_handle(h), b = mesh.to_vertex_handle(h);
      int ia = -1, ib = -1;
      for (int i = 0; i < 3; ++i) {
        if (c[i] == a) ia = i;
        if (c[i] == b) ib = i;
      }
      if (ia < 0 || ib < 0) return false;
      out = {0, 0, 0};
      out[ia] = 1.0 - p.t;
      out[ib] = p.t;
      return true;
    }
    case SurfacePoint::Kind::Face:
      if (p.index != f.idx()) return false;
      out = p.bary;
      return true;
  }
  return false;
}

namespace {

// Barycentrics of the point of triangle abc nearest to x (Ericson, Real-Time Collision
// Detection 5.1.5: the Voronoi region of x among the triangle's vertices, edges and face).
std::array<double, 3> nearestBarycentrics(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = x - a;
  const double d1 = OpenMesh::dot(ab, ap), d2 = OpenMesh::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return {1, 0, 0};
  const Vec3 bp = x - b;
  const double d3 = OpenMesh::dot(ab, bp), d4 = OpenMesh::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return {0, 1, 0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return {1 - v, v, 0};
  }
  const Vec3 cp = x - c;
  const double d5 = OpenMesh::dot(ab, cp), d6 = OpenMesh::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return {0, 0, 1};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return {1 - w, 0, w};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0, 1 - w, w};
  }
  const double denom = va + vb + vc;
  if (!(std::abs(denom) > 0)) return {1, 0, 0};  // a degenerate triangle: its first corner
  const double v = vb / denom, w = vc / denom;
  return {1 - v - w, v, w};
}

}  // namespace

SurfacePoint nearest_in_faces(const TriMesh& mesh, const Vec3& x, const std::vector<FaceHandle>& faces) {
  SurfacePoint best;
  best.index = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (FaceHandle f : faces) {
    const auto v = face_corners(mesh, f);
    const auto b = nearestBarycentrics(x, mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]));
    const Vec3 y = b[0] * mesh.point(v[0]) + b[1] * mesh.point(v[1]) + b[2] * mesh.point(v[2]);
    const double d = (y - x).sqrnorm();
    if (d < best_d) best_d = d, best = from_barycentric(mesh, f, b);
  }
  return best;
}

FaceHandle common_face(const TriMesh& mesh, const SurfacePoint& a, const SurfacePoint& b) {
  std::array<double, 3> tmp;
  for (FaceHandle f : incident_faces(mesh, a))
    if (barycentric_in_face(mesh, b, f, tmp)) return f;
  return FaceHandle();
}

bool same_point(const TriMesh& mesh, const SurfacePoint& a, const SurfacePoint& b, double eps) {
  SurfacePoint ca = canonical(mesh, a, eps), cb = canonical(mesh, b, eps);
  if (ca.kind != cb.kind || ca.index != cb.index) return false;
  if (ca.is_edge()) return std::abs(ca.t - cb.t) <= eps;
  if (ca.is_face())
    return std::abs(ca.bary[0] - cb.bary[0]) <= eps && std::abs(ca.bary[1] - cb.bary[1]) <= eps;
  return true;
}

std::vector<Vec3> positions(const TriMesh& mesh, const SurfaceCurve& c) {
  std::vector<Vec3> out;
  out.reserve(c.points.size() + 1);
  for (const SurfacePoint& p : c.points) out.push_back(position(mesh, p));
  if (c.closed && !out.empty()) out.push_back(out.front());
  return out;
}

double length(const TriMesh& mesh, const SurfaceCurve& c) {
  std::vector<Vec3> pts = positions(mesh, c);
  double len = 0.0;
  for (size_t i = 1; i < pts.size(); ++i) len += (pts[i] - pts[i - 1]).norm();
  return len;
}

SurfaceCurve curve_from_vertices(const std::vector<int>& vertices, bool closed) {
  SurfaceCurve c;
  c.closed = closed;
  for (int v : vertices) c.points.push_back(SurfacePoint::at_vertex(VertexHandle(v)));
  return c;
}

int first_broken_segment(const TriMesh& mesh, const SurfaceCurve& c) {
  size_t n = c.points.size();
  size_t segs = c.closed ? n : (n == 0 ? 0 : n - 1);
  for (size_t i = 0; i < segs; ++i)
    if (!common_face(mesh, c.points[i], c.points[(i + 1) % n]).is_valid()) return int(i);
  return -1;
}

}  // namespace isoquad
