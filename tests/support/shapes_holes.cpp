// Genus-0 surfaces with several holes made of whole grid cells.
#include "support/shapes_holes.h"

#include <cmath>
#include <map>
#include <tuple>

namespace isoquad::test {

namespace {

using Key = std::tuple<int, int, int>;

// Vertices shared by lattice key, so cells of neighbouring cube faces join.
struct KeyedMesh {
  TriMesh mesh;
  std::map<Key, OpenMesh::VertexHandle> ids;
  OpenMesh::VertexHandle at(const Key& k, const Vec3& p) {
    auto it = ids.find(k);
    if (it != ids.end()) return it->second;
    return ids[k] = mesh.add_vertex(p);
  }
  // Adds quad a-b-c-d (counter-clockwise seen from outside) as two triangles.
  void quad(OpenMesh::VertexHandle a, OpenMesh::VertexHandle b, OpenMesh::VertexHandle c, OpenMesh::VertexHandle d) {
    mesh.add_face(a, b, c);
    mesh.add_face(a, c, d);
  }
};

bool inHole(const std::vector<SphereHole>& holes, int face, int u, int w) {
  for (const auto& h : holes)
    if (h.face == face && u >= h.u0 && u < h.u0 + h.size && w >= h.w0 && w < h.w0 + h.size) return true;
  return false;
}

}  // namespace

std::vector<SphereHole> centredHoles(int n, int k, int shift) {
  std::vector<SphereHole> out;
  for (int f = 0; f < k && f < 6; ++f) out.push_back({f, n / 4 + shift, n / 4, n / 2});
  return out;
}

TriMesh makeSphereWithHoles(int n, const std::vector<SphereHole>& holes, Vec3 scale) {
  KeyedMesh km;
  auto place = [&](const Key& k) {
    int c[3] = {std::get<0>(k), std::get<1>(k), std::get<2>(k)};
    Vec3 p;
    for (int a = 0; a < 3; ++a) p[a] = std::tan((2.0 * c[a] / n - 1.0) * M_PI / 4.0);
    p.normalize();
    for (int a = 0; a < 3; ++a) p[a] *= scale[a];
    return p;
  };
  for (int face = 0; face < 6; ++face) {
    const int axis = face % 3, sign = face < 3 ? 1 : -1;
    auto key = [&](int u, int w) {
      int c[3];
      c[axis] = sign > 0 ? n : 0;
      c[(axis + 1) % 3] = u;
      c[(axis + 2) % 3] = w;
      Key k{c[0], c[1], c[2]};
      return km.at(k, place(k));
    };
    for (int u = 0; u < n; ++u)
      for (int w = 0; w < n; ++w) {
        if (inHole(holes, face, u, w)) continue;
        auto a = key(u, w), b = key(u + 1, w), c = key(u + 1, w + 1), d = key(u, w + 1);
        // e_(axis+1) x e_(axis+2) = e_axis: (u, w) order faces +axis; reverse on the - side.
        if (sign > 0) km.quad(a, b, c, d);
        else km.quad(a, d, c, b);
      }
  }
  return km.mesh;
}

TriMesh makeFlatPlateSixLoops(int n) {
  if (n < 10) n = 10;
  n += n % 2;
  // Bore: the central n/5 block; holes: n/10 blocks centred at 1/4 and 3/4 of each side.
  const int b = std::max(2, n / 5), h = std::max(1, n / 10);
  auto blocked = [&](int i, int j) {
    auto inBlock = [](int x, int lo, int size) { return x >= lo && x < lo + size; };
    if (inBlock(i, (n - b) / 2, b) && inBlock(j, (n - b) / 2, b)) return true;
    for (int ci : {n / 4, 3 * n / 4})
      for (int cj : {n / 4, 3 * n / 4})
        if (inBlock(i, ci - h / 2 - 1, h + 1) && inBlock(j, cj - h / 2 - 1, h + 1)) return true;
    return false;
  };
  KeyedMesh km;
  auto v = [&](int i, int j) {
    return km.at({i, j, 0}, Vec3(2.0 * i / n - 1.0, 2.0 * j / n - 1.0, 0.0));
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (!blocked(i, j)) km.quad(v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1));
  return km.mesh;
}

}  // namespace isoquad::test
