// The CGAL translation unit for curvature: jet fitting per vertex.
#include "mesh/curvature.h"

#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace isoquad {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Fitting = CGAL::Monge_via_jet_fitting<Kernel>;

// Collects the vertices within `rings` edges of `v` (breadth-first), `v` first.
void ringNeighbourhood(const TriMesh& mesh, TriMesh::VertexHandle v, int rings,
                       std::vector<int>& mark, int stamp, std::vector<TriMesh::VertexHandle>& out) {
  out.clear();
  out.push_back(v);
  mark[v.idx()] = stamp;
  size_t begin = 0;
  for (int r = 0; r < rings; ++r) {
    size_t end = out.size();
    for (size_t i = begin; i < end; ++i)
      for (auto w : mesh.vv_range(out[i]))
        if (mark[w.idx()] != stamp) {
          mark[w.idx()] = stamp;
          out.push_back(w);
        }
    begin = end;
  }
}

Vec3 toVec(const Kernel::Vector_3& v) { return Vec3(v.x(), v.y(), v.z()); }

}  // namespace

CurvatureSummary computePrincipalCurvatures(TriMesh& mesh, const CurvatureOptions& options) {
  OpenMesh::VPropHandleT<double> k1, k2;
  OpenMesh::VPropHandleT<Vec3> d1, d2;
  if (!mesh.get_property_handle(k1, kPropK1)) mesh.add_property(k1, kPropK1);
  if (!mesh.get_property_handle(k2, kPropK2)) mesh.add_property(k2, kPropK2);
  if (!mesh.get_property_handle(d1, kPropD1)) mesh.add_property(d1, kPropD1);
  if (!mesh.get_property_handle(d2, kPropD2)) mesh.add_property(d2, kPropD2);

  // Area-weighted vertex normals orient each fit, so signs agree across the mesh.
  std::vector<Vec3> normal(mesh.n_vertices(), Vec3(0, 0, 0));
  for (auto f : mesh.faces()) {
    auto h = mesh.halfedge_handle(f);
    const Vec3 &a = mesh.point(mesh.from_vertex_handle(h)),
               &b = mesh.point(mesh.to_vertex_handle(h)),
               &c = mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h)));
    Vec3 n = OpenMesh::cross(b - a, c - a);
    for (auto v : mesh.fv_range(f)) normal[v.idx()] += n;
  }

  CurvatureSummary s;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<int> mark(mesh.n_vertices(), -1);
  std::vector<TriMesh::VertexHandle> hood;
  std::vector<Kernel::Point_3> pts;
  double sum_gauss = 0;
  bool first = true;
  Fitting fitting;
  for (auto v : mesh.vertices()) {
    int rings = std::max(1, options.rings);
    do {
      ringNeighbourhood(mesh, v, rings, mark, v.idx() * 8 + rings, hood);
    } while (hood.size() < options.min_points && ++rings <= 4);
    bool ok = hood.size() >= 6 && normal[v.idx()].norm() > 0;
    if (ok) {
      pts.clear();
      for (auto w : hood) {
        const Vec3& p = mesh.point(w);
        pts.emplace_back(p[0], p[1], p[2]);
      }
      Fitting::Monge_form form = fitting(pts.begin(), pts.end(), 2, 2);
      const Vec3& n = normal[v.idx()];
      form.comply_wrt_given_normal(Kernel::Vector_3(n[0], n[1], n[2]));
      // CGAL's Monge form z = (k_max x^2 + k_min y^2)/2 has z along the given (outward)
      // normal, where a convex surface bends away: negate so convex is positive.
      double a = -form.principal_curvatures(0), b = -form.principal_curvatures(1);
      Vec3 da = toVec(form.maximal_principal_direction()), db = toVec(form.minimal_principal_direction());
      if (a < b) std::swap(a, b), std::swap(da, db);
      ok = std::isfinite(a) && std::isfinite(b);
      if (ok) {
        mesh.property(k1, v) = a;
        mesh.property(k2, v) = b;
        mesh.property(d1, v) = da.normalized();
        mesh.property(d2, v) = db.normalized();
        ++s.fitted;
        sum_gauss += std::abs(a * b);
        if (first) s.k1_min = s.k1_max = a, s.k2_min = s.k2_max = b, first = false;
        s.k1_min = std::min(s.k1_min, a);
        s.k1_max = std::max(s.k1_max, a);
        s.k2_min = std::min(s.k2_min, b);
        s.k2_max = std::max(s.k2_max, b);
      }
    }
    if (!ok) {
      ++s.failed;
      mesh.property(k1, v) = mesh.property(k2, v) = nan;
      mesh.property(d1, v) = mesh.property(d2, v) = Vec3(nan, nan, nan);
    }
  }
  if (s.fitted) s.mean_abs_gaussian = sum_gauss / double(s.fitted);
  return s;
}

}  // namespace isoquad
