// The one CGAL translation unit of isoquad_quads (CGAL TUs are slow and memory hungry).
#include "quads/surface_distance.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace isoquad {
namespace {

using K = CGAL::Simple_cartesian<double>;
using Point = K::Point_3;
using Triangle = K::Triangle_3;
using Primitive = CGAL::AABB_triangle_primitive<K, std::vector<Triangle>::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

std::vector<Triangle> quadTriangles(const QuadMesh& m) {
  auto pt = [&](uint32_t v) { return Point(m.positions[v][0], m.positions[v][1], m.positions[v][2]); };
  std::vector<Triangle> out;
  out.reserve(4 * m.quads.size() + m.triangles.size());
  for (const auto& q : m.quads) {
    Point c = CGAL::centroid(pt(q[0]), pt(q[1]), pt(q[2]), pt(q[3]));
    for (int k = 0; k < 4; ++k) out.emplace_back(pt(q[k]), pt(q[(k + 1) % 4]), c);
  }
  for (const auto& t : m.triangles) out.emplace_back(pt(t[0]), pt(t[1]), pt(t[2]));
  return out;
}

std::vector<Triangle> meshTriangles(const TriMesh& m) {
  std::vector<Triangle> out;
  out.reserve(m.n_faces());
  for (auto f : m.faces()) {
    Point p[3];
    int k = 0;
    for (auto v : m.fv_range(f)) {
      if (k == 3) break;
      const auto& x = m.point(v);
      p[k++] = Point(x[0], x[1], x[2]);
    }
    if (k == 3) out.emplace_back(p[0], p[1], p[2]);
  }
  return out;
}

struct OneSided {
  double max = 0, mean = 0;
};

// Samples `from` and measures against `tree`: grid points feed the max, sub-triangle
// centroids (weighted by their area) feed both.
OneSided measure(const std::vector<Triangle>& from, const Tree& tree, int n) {
  OneSided r;
  double weighted = 0, area = 0;
  for (const Triangle& t : from) {
    const Point &a = t[0], &b = t[1], &c = t[2];
    auto at = [&](double i, double j) {
      double u = i / n, v = j / n, w = 1.0 - u - v;
      return Point(w * a.x() + u * b.x() + v * c.x(), w * a.y() + u * b.y() + v * c.y(),
                   w * a.z() + u * b.z() + v * c.z());
    };
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j)
        r.max = std::max(r.max, std::sqrt(tree.squared_distance(at(i, j))));
    const double sub_area = std::sqrt(t.squared_area()) / (double(n) * n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; i + j < n; ++j) {
        double d = std::sqrt(tree.squared_distance(at(i + 1.0 / 3, j + 1.0 / 3)));
        r.max = std::max(r.max, d);
        weighted += d * sub_area;
        if (i + j + 1 < n) {  // the upside-down sub-triangle next to it
          double e = std::sqrt(tree.squared_distance(at(i + 2.0 / 3, j + 2.0 / 3)));
          r.max = std::max(r.max, e);
          weighted += e * sub_area;
        }
      }
    area += sub_area * n * n;
  }
  r.mean = area > 0 ? weighted / area : 0.0;
  return r;
}

}  // namespace

SurfaceDistance twoSidedDistance(const QuadMesh& quads, const TriMesh& input, int subdivisions) {
  if (subdivisions < 1) throw std::invalid_argument("twoSidedDistance: subdivisions must be >= 1");
  const std::vector<Triangle> q = quadTriangles(quads), t = meshTriangles(input);
  if (q.empty()) throw std::invalid_argument("twoSidedDistance: the quad mesh has no faces");
  if (t.empty()) throw std::invalid_argument("twoSidedDistance: the input mesh has no faces");
  Tree qtree(q.begin(), q.end()), ttree(t.begin(), t.end());
  qtree.accelerate_distance_queries();
  ttree.accelerate_distance_queries();
  CGAL::Bbox_3 box;
  for (const Triangle& tri : t) box += tri.bbox();
  SurfaceDistance r;
  r.diagonal = std::sqrt((box.xmax() - box.xmin()) * (box.xmax() - box.xmin()) +
                         (box.ymax() - box.ymin()) * (box.ymax() - box.ymin()) +
                         (box.zmax() - box.zmin()) * (box.zmax() - box.zmin()));
  const double scale = r.diagonal > 0 ? 1.0 / r.diagonal : 1.0;
  OneSided a = measure(q, ttree, subdivisions), b = measure(t, qtree, subdivisions);
  r.quads_to_input_max = a.max * scale;
  r.quads_to_input_mean = a.mean * scale;
  r.input_to_quads_max = b.max * scale;
  r.input_to_quads_mean = b.mean * scale;
  r.max = std::max(r.quads_to_input_max, r.input_to_quads_max);
  r.mean = 0.5 * (r.quads_to_input_mean + r.input_to_quads_mean);
  return r;
}

}  // namespace isoquad
