#include "mesh/cad/face_mesh.h"

#include <algorithm>

namespace isoquad::cad::detail {
namespace {

// Returns the corner of triangle t that is neither a nor b, and whether t runs a -> b.
int opposite(const std::array<int, 3>& t, int a, int b, bool& a_to_b) {
  for (int k = 0; k < 3; ++k)
    if (t[size_t(k)] != a && t[size_t(k)] != b) {
      a_to_b = t[size_t((k + 1) % 3)] == a;
      return t[size_t(k)];
    }
  return -1;
}

}  // namespace

int FaceMesh::addNode(const gp_Pnt& x, int id) {
  xyz.push_back(x);
  point.push_back(id);
  return int(xyz.size()) - 1;
}

bool FaceMesh::splitBoundary(int a, int b, const std::vector<int>& between) {
  for (size_t t = 0; t < tris.size(); ++t) {
    const auto tri = tris[t];
    bool a_to_b = false;
    const int c = opposite(tri, a, b, a_to_b);
    if (c < 0 || std::count(tri.begin(), tri.end(), a) == 0 || std::count(tri.begin(), tri.end(), b) == 0) continue;
    std::vector<int> chain{a};
    chain.insert(chain.end(), between.begin(), between.end());
    chain.push_back(b);
    if (!a_to_b) std::reverse(chain.begin(), chain.end());
    tris[t] = {chain[0], chain[1], c};
    for (size_t k = 1; k + 1 < chain.size(); ++k) tris.push_back({chain[k], chain[k + 1], c});
    return true;
  }
  return false;
}

}  // namespace isoquad::cad::detail
