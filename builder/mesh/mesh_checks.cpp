// Checks that need connectivity: connected components and self-intersections.
#include <cstdio>

#include "mesh/checks.h"
#include "mesh/components.h"
#include "mesh/topology.h"

namespace isoquad {

void checkMesh(const TriMesh& mesh, CheckReport& report, bool self_intersections) {
  std::vector<int> comp;
  const auto ranked = rankedComponents(mesh, comp);
  if (ranked.size() > 1)
    report.issues.push_back({"components", true, ranked.size(), "",
                             std::to_string(ranked.size()) +
                                 " connected components (one surface expected: a multi-solid or an assembly; choose one with "
                                 "--component largest|N, ranked by area): " + describeComponents(ranked)});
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
