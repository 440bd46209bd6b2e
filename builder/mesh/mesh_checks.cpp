// Checks that need connectivity: connected components and self-intersections.
#include <cstdio>

#include "mesh/checks.h"
#include "mesh/topology.h"

namespace isoquad {

void checkMesh(const TriMesh& mesh, CheckReport& report, bool self_intersections) {
  std::vector<int> comp;
  const int n = faceComponents(mesh, comp);
  if (n > 1) {
    std::vector<size_t> sizes(n, 0);
    for (int c : comp) ++sizes[c];
    size_t first_face = 0;
    while (first_face < comp.size() && comp[first_face] != 1) ++first_face;
    report.issues.push_back({"components", true, size_t(n),
                             "component 2 has " + std::to_string(sizes[1]) + " faces, e.g. face " +
                                 std::to_string(first_face) + " (component 1 has " + std::to_string(sizes[0]) + ")",
                             std::to_string(n) + " connected components (one surface expected)"});
  }
  if (!self_intersections) return;
  auto pairs = selfIntersections(mesh, 1000);
  if (!pairs.empty()) {
    auto f = TriMesh::FaceHandle(pairs.front().first);
    Vec3 c(0, 0, 0);
    for (auto v : mesh.fv_range(f)) c += mesh.point(v) / 3.0;
    char where[96];
    std::snprintf(where, sizeof where, "(%.6g, %.6g, %.6g)", c[0], c[1], c[2]);
    report.issues.push_back({"self_intersections", true, pairs.size(),
                             "faces " + std::to_string(pairs.front().first) + " and " +
                                 std::to_string(pairs.front().second) + " intersect near " + where,
                             (pairs.size() >= 1000 ? "at least " : "") + std::to_string(pairs.size()) +
                                 " pairs of self-intersecting faces"});
  }
}

}  // namespace isoquad
