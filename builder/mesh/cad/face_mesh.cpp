#include "mesh/cad/face_mesh.h"

#include <algorithm>
#include <cmath>

namespace isoquad::cad::detail {
namespace {

std::pair<int, int> key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

double signedArea(const FaceMesh& m, const std::array<int, 3>& t) {
  const gp_Pnt2d &a = m.uv[size_t(t[0])], &b = m.uv[size_t(t[1])], &c = m.uv[size_t(t[2])];
  return (b.X() - a.X()) * (c.Y() - a.Y()) - (b.Y() - a.Y()) * (c.X() - a.X());
}

// The triangles on each edge (node pair).
using EdgeMap = std::map<std::pair<int, int>, std::vector<int>>;
EdgeMap edgeMap(const FaceMesh& m) {
  EdgeMap e;
  for (size_t t = 0; t < m.tris.size(); ++t)
    for (int k = 0; k < 3; ++k) e[key(m.tris[t][size_t(k)], m.tris[t][size_t((k + 1) % 3)])].push_back(int(t));
  return e;
}

// Returns the corner of triangle t that is neither a nor b, and whether t runs a -> b.
int opposite(const std::array<int, 3>& t, int a, int b, bool& a_to_b) {
  for (int k = 0; k < 3; ++k)
    if (t[size_t(k)] != a && t[size_t(k)] != b) {
      a_to_b = t[size_t((k + 1) % 3)] == a;
      return t[size_t(k)];
    }
  return -1;
}

gp_Vec normal(const gp_Pnt& a, const gp_Pnt& b, const gp_Pnt& c) { return gp_Vec(a, b).Crossed(gp_Vec(a, c)); }

double angleAt(const gp_Pnt& p, const gp_Pnt& a, const gp_Pnt& b) {
  gp_Vec u(p, a), v(p, b);
  if (u.Magnitude() <= 0 || v.Magnitude() <= 0) return 0;
  return u.Angle(v);
}

}  // namespace

int FaceMesh::addNode(const gp_Pnt2d& p, const gp_Pnt& x, int id) {
  uv.push_back(p);
  xyz.push_back(x);
  point.push_back(id);
  return int(uv.size()) - 1;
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
    on_edge.erase(key(a, b));
    for (size_t k = 0; k + 1 < chain.size(); ++k) on_edge[key(chain[k], chain[k + 1])] = 1;
    return true;
  }
  return false;
}

// Returns true if some edge was split; new points are evaluated on `surface`.
bool FaceMesh::splitLongEdges(const BRepAdaptor_Surface& surface, double max_edge) {
  const double limit2 = max_edge * max_edge;
  EdgeMap edges = edgeMap(*this);
  std::vector<std::pair<double, std::pair<int, int>>> longest;
  for (const auto& [e, ts] : edges) {
    const double d2 = xyz[size_t(e.first)].SquareDistance(xyz[size_t(e.second)]);
    if (d2 > limit2 && ts.size() == 2 && !on_edge.count(e)) longest.push_back({d2, e});
  }
  std::sort(longest.begin(), longest.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
  std::vector<char> touched(tris.size(), 0);
  bool split = false;
  for (const auto& [d2, e] : longest) {
    const std::vector<int>& ts = edges[e];
    if (touched[size_t(ts[0])] || touched[size_t(ts[1])]) continue;  // next pass
    const auto [a, b] = e;
    const gp_Pnt2d mid((uv[size_t(a)].X() + uv[size_t(b)].X()) / 2, (uv[size_t(a)].Y() + uv[size_t(b)].Y()) / 2);
    const int m = addNode(mid, surface.Value(mid.X(), mid.Y()), -1);
    for (int t : ts) {
      auto& tri = tris[size_t(t)];
      bool a_to_b = false;
      const int c = opposite(tri, a, b, a_to_b);
      const int from = a_to_b ? a : b, to = a_to_b ? b : a;
      tri = {from, m, c};
      tris.push_back({m, to, c});
        touched[size_t(t)] = 1;
    }
    split = true;
  }
  return split;
}

// Returns the number of interior edges flipped towards Delaunay (angles measured in space);
// no flip makes an edge longer than both `max_edge` (> 0) and the edge it replaces: near a pole,
// where (u, v) squeezes, such flips and the splits undoing them would otherwise go on forever.
size_t FaceMesh::flipTowardsDelaunay(double max_edge) {
  EdgeMap edges = edgeMap(*this);
  std::vector<char> touched(tris.size(), 0);
  size_t flips = 0;
  for (const auto& [e, ts] : edges) {
    if (ts.size() != 2 || on_edge.count(e) || touched[size_t(ts[0])] || touched[size_t(ts[1])]) continue;
    const auto [a, b] = e;
    bool ab0 = false, ab1 = false;
    const int c = opposite(tris[size_t(ts[0])], a, b, ab0), d = opposite(tris[size_t(ts[1])], a, b, ab1);
    if (c == d || ab0 == ab1) continue;
    const double sum = angleAt(xyz[size_t(c)], xyz[size_t(a)], xyz[size_t(b)]) +
                       angleAt(xyz[size_t(d)], xyz[size_t(a)], xyz[size_t(b)]);
    if (sum <= M_PI + 1e-9) continue;
    if (edges.count(key(c, d))) continue;  // c-d already an edge: the flip would duplicate it
    const int from = ab0 ? a : b, to = ab0 ? b : a;  // triangle 0 runs from -> to, then c
    const double cd = xyz[size_t(c)].Distance(xyz[size_t(d)]);
    if (max_edge > 0 && cd > max_edge && cd > xyz[size_t(a)].Distance(xyz[size_t(b)])) continue;
    // In space the two new triangles must face the way the old ones did (no fold where (u, v)
    // squeezes towards a pole).
    const gp_Vec n_old = normal(xyz[size_t(from)], xyz[size_t(to)], xyz[size_t(c)]) +
                         normal(xyz[size_t(to)], xyz[size_t(from)], xyz[size_t(d)]);
    const std::array<int, 3> t0{c, d, to}, t1{d, c, from};
    if (normal(xyz[size_t(c)], xyz[size_t(d)], xyz[size_t(to)]).Dot(n_old) <= 0 ||
        normal(xyz[size_t(d)], xyz[size_t(c)], xyz[size_t(from)]).Dot(n_old) <= 0)
      continue;
    // Both new triangles keep the orientation in (u, v), and neither is flat there: a split
    // point lies on its edge's (u, v) midpoint, and flipping it back onto that edge would make
    // a (u, v)-flat triangle that is a sliver in space.
    const double s0 = signedArea(*this, tris[size_t(ts[0])]), pair = std::abs(s0) + std::abs(signedArea(*this, tris[size_t(ts[1])]));
    constexpr double kFlat = 1e-6;  // of the pair's (u, v) area: far above rounding, far below any real triangle
    if (signedArea(*this, t0) * s0 <= kFlat * pair * std::abs(s0) || signedArea(*this, t1) * s0 <= kFlat * pair * std::abs(s0))
      continue;
    tris[size_t(ts[0])] = t0;
    tris[size_t(ts[1])] = t1;
    touched[size_t(ts[0])] = touched[size_t(ts[1])] = 1;
    ++flips;
  }
  return flips;
}

bool FaceMesh::sound(double min_area) const {
  for (const auto& t : tris)
    if (normal(xyz[size_t(t[0])], xyz[size_t(t[1])], xyz[size_t(t[2])]).Magnitude() / 2 <= min_area) return false;
  std::map<std::array<double, 3>, int> at;
  for (size_t k = 0; k < xyz.size(); ++k) {
    auto [it, fresh] = at.emplace(std::array<double, 3>{xyz[k].X(), xyz[k].Y(), xyz[k].Z()}, point[k]);
    if (!fresh && (it->second < 0 || it->second != point[k])) return false;
  }
  return true;
}

void FaceMesh::refine(const BRepAdaptor_Surface& surface, double max_edge) {
  // Split, then flip until (nearly) Delaunay, and again: flipping between the passes keeps the
  // splits from piling up at fan apexes, so edges end between half and all of max_edge.
  // Each pass halves the longest edges, so 64 passes cover any length ratio a double holds; the
  // bound only guards against a face whose parametrisation defeats the halving.
  constexpr int kSweeps = 8, kPasses = 64;
  for (int pass = 0; pass < kPasses; ++pass) {
    const bool split = max_edge > 0 && splitLongEdges(surface, max_edge);
    for (int sweep = 0; sweep < kSweeps && flipTowardsDelaunay(max_edge); ++sweep) {}
    if (!split) break;
  }
}

}  // namespace isoquad::cad::detail
