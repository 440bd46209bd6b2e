#include "support/shapes_genus.h"

#include <cmath>
#include <stdexcept>

#include "support/shapes.h"

namespace isoquad::test {

TriMesh makeHoledSlab(int holes, int n) {
  std::set<std::array<int, 3>> voxels;
  for (int i = 0; i < (2 * holes + 1) * n; ++i)
    for (int j = 0; j < 3 * n; ++j) {
      bool hole = j >= n && j < 2 * n && (i / n) % 2 == 1;
      if (hole) continue;
      for (int k = 0; k < n; ++k) voxels.insert({i, j, k});
    }
  return makeVoxelSolid(voxels, 1.0 / n);
}

TriMesh makePunchedTorus(int nu, int nv) {
  TriMesh m = makeTorus(nu, nv);
  // The outer equator is where the tube's angle v is 0: points with z = 0 at radius > 1.
  // Remove the two faces of the quad just above it at u in the first cell.
  int removed = 0;
  for (auto f : m.faces()) {
    Vec3 c(0, 0, 0);
    for (auto v : m.fv_range(f)) c += m.point(v) / 3.0;
    double u = std::atan2(c[1], c[0]);
    if (u > 0 && u < 2 * M_PI / nu && c[2] > 0 && c[2] < 0.35 * std::sin(2 * M_PI / nv) &&
        std::hypot(c[0], c[1]) > 1.0) {
      m.delete_face(f, true);
      ++removed;
    }
  }
  if (removed != 2) throw std::logic_error("shapes: punched torus removed " + std::to_string(removed) + " faces");
  m.garbage_collection();
  return m;
}

}  // namespace isoquad::test
