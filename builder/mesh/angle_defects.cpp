#include "mesh/angle_defects.h"

#include <algorithm>
#include <cmath>

namespace isoquad {

std::vector<double> angleDefects(const TriMesh& mesh) {
  std::vector<double> defect(mesh.n_vertices(), 2.0 * M_PI);
  for (auto f : mesh.faces()) {
    TriMesh::VertexHandle v[3];
    int k = 0;
    for (auto w : mesh.fv_range(f)) v[k++] = w;
    for (int i = 0; i < 3; ++i) {
      const Vec3 a = mesh.point(v[(i + 1) % 3]) - mesh.point(v[i]), b = mesh.point(v[(i + 2) % 3]) - mesh.point(v[i]);
      const double na = a.norm(), nb = b.norm();
      if (na == 0 || nb == 0) continue;  // a degenerate corner adds no angle
      defect[size_t(v[i].idx())] -= std::acos(std::clamp(a.dot(b) / (na * nb), -1.0, 1.0));
    }
  }
  for (auto v : mesh.vertices())
    if (mesh.is_boundary(v)) defect[size_t(v.idx())] = 0;
  return defect;
}

}  // namespace isoquad
