#include "surface/trace.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace isoquad {

using OpenMesh::EdgeHandle;
using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;

namespace {

constexpr double kSnap = 1e-10;

// Gradients of the three barycentric coordinates of face f (zero if the face is degenerate).
std::array<Vec3, 3> bary_gradients(const TriMesh& m, FaceHandle f) {
  auto c = face_corners(m, f);
  Vec3 x[3] = {m.point(c[0]), m.point(c[1]), m.point(c[2])};
  Vec3 n = (x[1] - x[0]).cross(x[2] - x[0]);
  double a2 = n.norm();
  std::array<Vec3, 3> g;
  if (!(a2 > 0.0)) {
    g.fill(Vec3(0, 0, 0));
    return g;
  }
  n /= a2;
  for (int k = 0; k < 3; ++k) g[k] = n.cross(x[(k + 2) % 3] - x[(k + 1) % 3]) / a2;
  return g;
}

Vec3 tangent(const TriMesh& m, FaceHandle f, const Vec3& v) {
  auto c = face_corners(m, f);
  Vec3 n = (m.point(c[1]) - m.point(c[0])).cross(m.point(c[2]) - m.point(c[0]));
  double l = n.norm();
  if (!(l > 0.0)) return Vec3(0, 0, 0);
  n /= l;
  return v - v.dot(n) * n;
}

struct Tracer {
  const TriMesh& m;
  const std::vector<Vec3>& field;
  const std::vector<double>* f;  // null for a plain field
  TraceOptions opt;
  double sign = 1.0;
  Trace out;

  bool on_boundary(const SurfacePoint& p) const {
    if (p.is_vertex()) return m.is_boundary(VertexHandle(p.index));
    if (p.is_edge()) return m.is_boundary(EdgeHandle(p.index));
    return false;
  }
  double value(const SurfacePoint& p) const { return f ? sign * interpolate(m, *f, p) : 0.0; }
  Vec3 dir(FaceHandle fh) const { return tangent(m, fh, sign * field[fh.idx()]); }

  // Moves from barycentrics b inside face fh along d to the face's border; returns the new point.
  SurfacePoint cross_face(FaceHandle fh, std::array<double, 3> b, const Vec3& d, bool& hit_target) {
    auto g = bary_gradients(m, fh);
    double s = std::numeric_limits<double>::infinity();
    std::array<double, 3> db;
    for (int k = 0; k < 3; ++k) {
      db[k] = g[k].dot(d);
      if (db[k] < 0) s = std::min(s, -b[k] / db[k]);
    }
    if (!std::isfinite(s)) s = 0.0;
    hit_target = false;
    if (f && std::isfinite(opt.target)) {
      double f0 = 0, f1 = 0;
      auto c = face_corners(m, fh);
      for (int k = 0; k < 3; ++k) {
        f0 += b[k] * sign * (*f)[c[k].idx()];
        f1 += (b[k] + s * db[k]) * sign * (*f)[c[k].idx()];
      }
      double tgt = sign * opt.target;
      if (f0 <= tgt && f1 >= tgt && f1 > f0) {
        s *= (tgt - f0) / (f1 - f0);
        hit_target = true;
      }
    }
    std::array<double, 3> nb;
    for (int k = 0; k < 3; ++k) nb[k] = b[k] + s * db[k];
    return from_barycentric(m, fh, nb, kSnap);
  }

  // Moves along edge a->b to b (or to the target value on the way).
  SurfacePoint slide(VertexHandle a, VertexHandle b, bool& hit_target) {
    hit_target = false;
    SurfacePoint end = SurfacePoint::at_vertex(b);
    if (f && std::isfinite(opt.target)) {
      double fa = sign * (*f)[a.idx()], fb = sign * (*f)[b.idx()], tgt = sign * opt.target;
      if (fa <= tgt && fb >= tgt && fb > fa) {
        double t = (tgt - fa) / (fb - fa);
        HalfedgeHandle h = m.find_halfedge(a, b);
        EdgeHandle e = m.edge_handle(h);
        hit_target = true;
        return canonical(m, SurfacePoint::on_edge(e, m.halfedge_handle(e, 0) == h ? t : 1.0 - t), kSnap);
      }
    }
    return end;
  }

  // Rate of increase along edge a->b: the function's slope, or the mean field's component.
  double edge_rate(HalfedgeHandle h) const {
    VertexHandle a = m.from_vertex_handle(h), b = m.to_vertex_handle(h);
    Vec3 e = m.point(b) - m.point(a);
    double l = e.norm();
    if (!(l > 0.0)) return 0.0;
    if (f) return sign * ((*f)[b.idx()] - (*f)[a.idx()]) / l;
    Vec3 sum(0, 0, 0);
    int n = 0;
    for (HalfedgeHandle x : {h, m.opposite_halfedge_handle(h)})
      if (!m.is_boundary(x)) {
        sum += dir(m.face_handle(x));
        ++n;
      }
    return n ? sum.dot(e) / (n * l) : 0.0;
  }

  SurfacePoint step(const SurfacePoint& p, bool& ok, bool& hit_target) {
    ok = true;
    if (p.is_face()) {
      FaceHandle fh(p.index);
      Vec3 d = dir(fh);
      if (!(d.norm() > 0.0)) return ok = false, p;
      return cross_face(fh, p.bary, d, hit_target);
    }
    if (p.is_edge()) {
      EdgeHandle e(p.index);
      FaceHandle best;
      double best_rate = 0.0;
      std::array<double, 3> best_b{};
      for (int i = 0; i < 2; ++i) {
        HalfedgeHandle h = m.halfedge_handle(e, i);
        FaceHandle fh = m.face_handle(h);
        if (!fh.is_valid()) continue;
        std::array<double, 3> b;
        barycentric_in_face(m, p, fh, b);
        auto c = face_corners(m, fh);
        VertexHandle opp = m.to_vertex_handle(m.next_halfedge_handle(h));
        int k = c[0] == opp ? 0 : c[1] == opp ? 1 : 2;
        Vec3 d = dir(fh);
        double rate = bary_gradients(m, fh)[k].dot(d);  // > 0: the field enters this face
        if (rate > best_rate) best_rate = rate, best = fh, best_b = b;
      }
      if (best.is_valid()) return cross_face(best, best_b, dir(best), hit_target);
      // Both faces push into the edge: follow it in the direction the field favours.
      HalfedgeHandle h0 = m.halfedge_handle(e, 0);
      double r = edge_rate(h0);
      if (r > 0) return slide(m.from_vertex_handle(h0), m.to_vertex_handle(h0), hit_target);
      if (r < 0) return slide(m.to_vertex_handle(h0), m.from_vertex_handle(h0), hit_target);
      return ok = false, p;
    }
    // Vertex: enter the face whose field points into its corner wedge, else follow the best edge.
    VertexHandle v(p.index);
    FaceHandle best;
    double best_rate = 0.0;
    for (HalfedgeHandle h : m.voh_range(v)) {
      FaceHandle fh = m.face_handle(h);
      if (!fh.is_valid()) continue;
      Vec3 d = dir(fh);
      Vec3 ea = m.point(m.to_vertex_handle(h)) - m.point(v);
      Vec3 eb = m.point(m.to_vertex_handle(m.next_halfedge_handle(h))) - m.point(v);
      // d = alpha ea + beta eb in the face plane; inside the wedge iff alpha, beta > 0.
      double aa = ea.dot(ea), ab = ea.dot(eb), bb = eb.dot(eb), da = d.dot(ea), dbb = d.dot(eb);
      double det = aa * bb - ab * ab;
      if (!(det > 0.0)) continue;
      double alpha = (da * bb - dbb * ab) / det, beta = (dbb * aa - da * ab) / det;
      double rate = d.norm();
      // Strictly inside: each edge's share of d longer than 1e-12 of |d| (alpha, beta carry
      // 1/length^2, so they are measured against d's own length, not against a fixed number).
      const double inside = 1e-12 * rate;
      if (alpha * std::sqrt(aa) > inside && beta * std::sqrt(bb) > inside && rate > best_rate) best_rate = rate, best = fh;
    }
    HalfedgeHandle best_edge;
    double best_edge_rate = 0.0;
    for (HalfedgeHandle h : m.voh_range(v)) {
      double r = edge_rate(h);
      if (r > best_edge_rate) best_edge_rate = r, best_edge = h;
    }
    if (best.is_valid() && (!f || best_rate >= best_edge_rate)) {
      std::array<double, 3> b;
      barycentric_in_face(m, p, best, b);
      return cross_face(best, b, dir(best), hit_target);
    }
    if (best_edge.is_valid()) return slide(v, m.to_vertex_handle(best_edge), hit_target);
    return ok = false, p;
  }

  void run(SurfacePoint p) {
    p = canonical(m, p, kSnap);
    out.curve.points.push_back(p);
    if (f && std::isfinite(opt.target) && value(p) >= sign * opt.target) {
      out.stop = TraceStop::Target;
      return;
    }
    for (int i = 0; i < opt.max_steps; ++i) {
      bool ok, hit_target = false;
      SurfacePoint q = step(p, ok, hit_target);
      if (!ok || same_point(m, p, q, kSnap)) {
        out.stop = TraceStop::Critical;
        return;
      }
      out.curve.points.push_back(q);
      p = q;
      if (hit_target) {
        out.stop = TraceStop::Target;
        return;
      }
      if (opt.stop_at_boundary && on_boundary(q)) {
        out.stop = TraceStop::Boundary;
        return;
      }
    }
    out.stop = TraceStop::StepLimit;
  }
};

}  // namespace

std::vector<Vec3> face_gradients(const TriMesh& mesh, const std::vector<double>& f) {
  std::vector<Vec3> g(mesh.n_faces(), Vec3(0, 0, 0));
  for (FaceHandle fh : mesh.faces()) {
    auto gb = bary_gradients(mesh, fh);
    auto c = face_corners(mesh, fh);
    g[fh.idx()] = f[c[0].idx()] * gb[0] + f[c[1].idx()] * gb[1] + f[c[2].idx()] * gb[2];
  }
  return g;
}

Result<Trace> trace_gradient(const TriMesh& mesh, const std::vector<double>& f, const SurfacePoint& start,
                             const TraceOptions& options) {
  if (f.size() != mesh.n_vertices()) return Result<Trace>::failure("function size does not match the mesh");
  for (double x : f)
    if (!std::isfinite(x)) return Result<Trace>::failure("function has a non-finite value");
  if (!is_valid(mesh, start)) return Result<Trace>::failure("start is not a valid surface point");
  std::vector<Vec3> g = face_gradients(mesh, f);
  Tracer t{mesh, g, &f, options, options.descend ? -1.0 : 1.0, {}};
  t.run(start);
  return Result<Trace>::success(std::move(t.out));
}

Result<Trace> trace_field(const TriMesh& mesh, const std::vector<Vec3>& field, const SurfacePoint& start,
                          const TraceOptions& options) {
  if (field.size() != mesh.n_faces()) return Result<Trace>::failure("field size does not match the face count");
  for (const Vec3& v : field)
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
      return Result<Trace>::failure("field has a non-finite vector");
  if (!is_valid(mesh, start)) return Result<Trace>::failure("start is not a valid surface point");
  TraceOptions o = options;
  o.target = NAN;
  o.descend = false;
  Tracer t{mesh, field, nullptr, o, 1.0, {}};
  t.run(start);
  return Result<Trace>::success(std::move(t.out));
}

}  // namespace isoquad
