// Sides of cut handle loops, and curves on a cut mesh taken back to the uncut one.
#include "decompose/handles/handle_sides.h"

#include <cmath>
#include <string>

namespace isoquad {

using OpenMesh::VertexHandle;

Vec3 vectorArea(const std::vector<Vec3>& p) {
  Vec3 a(0, 0, 0);
  for (size_t i = 0; i < p.size(); ++i) a += 0.5 * (p[i] % p[(i + 1) % p.size()]);
  return a;
}

Result<int> sideOfCurve(const TriMesh& patch, const std::vector<int>& loop, const Vec3& curve_area) {
  using R = Result<int>;
  if (loop.size() < 3) return R::failure("a loop of " + std::to_string(loop.size()) + " vertices has no side");
  std::vector<Vec3> p;
  for (int v : loop) p.push_back(patch.point(VertexHandle(v)));
  const Vec3 a = vectorArea(p);
  const double cosine = a.dot(curve_area) / std::max(a.norm() * curve_area.norm(), 1e-300);
  // The loop and the curve are the same polyline (up to inserted points): +-1 unless degenerate.
  if (std::abs(cosine) < 0.5)
    return R::failure("the loop's direction is undecided (vector areas at cosine " + std::to_string(cosine) + ")");
  const auto h = patch.find_halfedge(VertexHandle(loop[0]), VertexHandle(loop[1]));
  if (!h.is_valid()) return R::failure("consecutive loop vertices share no edge");
  const bool faces_left_of_loop = !patch.is_boundary(h);  // a face lies left of its halfedges
  const bool same_direction = cosine > 0;
  return R::success(faces_left_of_loop == same_direction ? 0 : 1);
}

Result<SurfaceCurve> curveOnUncut(const TriMesh& uncut, const TriMesh& cut, const std::vector<int>& cut_to_uncut,
                                  const SurfaceCurve& c) {
  using R = Result<SurfaceCurve>;
  SurfaceCurve out;
  out.closed = c.closed;
  for (const SurfacePoint& p : c.points) {
    if (p.is_vertex()) {
      out.points.push_back(SurfacePoint::at_vertex(VertexHandle(cut_to_uncut[size_t(p.index)])));
    } else if (p.is_edge()) {
      const auto h = cut.halfedge_handle(OpenMesh::EdgeHandle(p.index), 0);
      const auto a = VertexHandle(cut_to_uncut[size_t(cut.from_vertex_handle(h).idx())]);
      const auto b = VertexHandle(cut_to_uncut[size_t(cut.to_vertex_handle(h).idx())]);
      const auto u = uncut.find_halfedge(a, b);
      if (!u.is_valid()) return R::failure("cut edge " + std::to_string(p.index) + " has no edge on the uncut mesh");
      const auto e = uncut.edge_handle(u);
      out.points.push_back(SurfacePoint::on_edge(e, uncut.halfedge_handle(e, 0) == u ? p.t : 1 - p.t));
    } else {
      const OpenMesh::FaceHandle f(p.index);  // faces keep their indices through the cut
      const auto cc = face_corners(cut, f);
      const auto uc = face_corners(uncut, f);
      std::array<double, 3> b{0, 0, 0};
      for (int i = 0; i < 3; ++i) {
        int j = 0;
        while (j < 3 && uc[size_t(j)].idx() != cut_to_uncut[size_t(cc[size_t(i)].idx())]) ++j;
        if (j == 3) return R::failure("cut face " + std::to_string(p.index) + " is not the uncut mesh's face");
        b[size_t(j)] = p.bary[size_t(i)];
      }
      out.points.push_back(SurfacePoint::in_face(f, b));
    }
  }
  return R::success(std::move(out));
}

}  // namespace isoquad
