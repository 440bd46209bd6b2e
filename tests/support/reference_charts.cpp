#include "support/reference_charts.h"

#include <cmath>

namespace isoquad::test {

std::vector<ChartPoint> cornerCharts(const TriMesh& m, const FaceChart& chart) {
  std::vector<ChartPoint> uv(m.n_halfedges(), ChartPoint{0, 0});
  for (auto f : m.faces()) {
    std::vector<Vec3> p;
    for (auto h : m.fh_range(f)) p.push_back(m.point(m.from_vertex_handle(h)));
    int i = 0;
    for (auto h : m.fh_range(f)) uv[size_t(h.idx())] = chart(f, p, i++);
  }
  return uv;
}

std::vector<ChartPoint> boxCharts(const TriMesh& m, double scale) {
  return cornerCharts(m, [&](OpenMesh::FaceHandle f, const std::vector<Vec3>& p, int i) {
    const Vec3 n = m.calc_face_normal(f);
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (std::abs(n[a]) > std::abs(n[axis])) axis = a;
    int a = (axis + 1) % 3, b = (axis + 2) % 3;
    if (n[axis] < 0) std::swap(a, b);
    return ChartPoint{scale * p[size_t(i)][a], scale * p[size_t(i)][b]};
  });
}

std::vector<ChartPoint> torusCharts(const TriMesh& m, int nu, int nv) {
  return cornerCharts(m, [&](OpenMesh::FaceHandle, const std::vector<Vec3>& p, int i) {
    auto angles = [](const Vec3& x) {
      return std::array<double, 2>{std::atan2(x[1], x[0]), std::atan2(x[2], std::hypot(x[0], x[1]) - 1.0)};
    };
    const auto a0 = angles(p[0]);
    auto a = angles(p[size_t(i)]);
    for (int c = 0; c < 2; ++c) a[size_t(c)] -= 2 * M_PI * std::round((a[size_t(c)] - a0[size_t(c)]) / (2 * M_PI));
    return ChartPoint{nu * a[0] / (2 * M_PI), nv * a[1] / (2 * M_PI)};
  });
}

}  // namespace isoquad::test
