// Frames across the cut, point location and segment tracing in a seamless parameterization.
#include "param/global/seamless_walk.h"

#include <algorithm>
#include <cmath>
#include <deque>

namespace isoquad {

namespace {

using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;

UV add(UV a, UV b) { return {a[0] + b[0], a[1] + b[1]}; }
UV sub(UV a, UV b) { return {a[0] - b[0], a[1] - b[1]}; }
double cross(UV a, UV b) { return a[0] * b[1] - a[1] * b[0]; }

// Barycentrics of x in the triangle p (counter-clockwise), small negatives clamped.
std::array<double, 3> barycentric(const std::array<UV, 3>& p, UV x) {
  const double A = cross(sub(p[1], p[0]), sub(p[2], p[0]));
  std::array<double, 3> b{};
  for (int i = 0; i < 3; ++i) b[size_t(i)] = cross(sub(p[size_t((i + 1) % 3)], x), sub(p[size_t((i + 2) % 3)], x)) / A;
  double s = 0;
  for (double& v : b) v = std::max(v, 0.0), s += v;
  for (double& v : b) v /= s;
  return b;
}

// The part [t0, t1] of the segment a + t (b - a), t in [0, 1], inside triangle p (counter-
// clockwise), each side moved out by `tol` parameter units; t0 > t1 when it misses.
std::pair<double, double> inside(const std::array<UV, 3>& p, UV a, UV b, double tol) {
  const UV d = sub(b, a);
  double t0 = 0, t1 = 1;
  for (int i = 0; i < 3; ++i) {
    const UV e = sub(p[size_t((i + 1) % 3)], p[size_t(i)]);
    const double len = std::hypot(e[0], e[1]);
    const double alpha = cross(e, sub(a, p[size_t(i)])) + tol * len, beta = cross(e, d);
    if (beta == 0) {
      if (alpha < 0) return {1, 0};
    } else if (beta > 0) {
      t0 = std::max(t0, -alpha / beta);
    } else {
      t1 = std::min(t1, -alpha / beta);
    }
  }
  return {t0, t1};
}

}  // namespace

UV SheetMap::operator()(UV x) const { return add(rotateQuarter(q, x), tau); }
SheetMap SheetMap::inverse() const {
  const UV t = rotateQuarter(-q, tau);
  return {((-q % 4) + 4) % 4, {-t[0], -t[1]}};
}
SheetMap SheetMap::after(const SheetMap& first) const { return {(q + first.q) % 4, add(rotateQuarter(q, first.tau), tau)}; }

SeamlessWalk::SeamlessWalk(const TriMesh& mesh, const CutGraph& cut, const std::vector<std::array<int, 2>>& translation,
                           const std::vector<UV>& uv)
    : mesh_(mesh), cut_(cut), translation_(translation), uv_(uv) {}

SheetMap SeamlessWalk::across(HalfedgeHandle h) const {
  const int e = mesh_.edge_handle(h).idx();
  const int a = cut_.arc_of_edge[size_t(e)];
  if (a < 0) return {};
  const CutArc& arc = cut_.arcs[size_t(a)];
  const UV t{double(translation_[size_t(a)][0]), double(translation_[size_t(a)][1])};
  // uv(right) = R^k uv(left) + t, left = the faces of the arc's halfedges.
  const bool left = std::find(arc.halfedges.begin(), arc.halfedges.end(), h.idx()) != arc.halfedges.end();
  const SheetMap left_to_right{arc.k, t};
  return left ? left_to_right.inverse() : left_to_right;
}

std::array<UV, 3> SeamlessWalk::corners(int f) const {
  std::array<UV, 3> p{};
  int i = 0;
  for (auto h : mesh_.fh_range(FaceHandle(f))) p[size_t(i++)] = uv_[size_t(cut_.corner_wedge[size_t(h.idx())])];
  return p;
}

std::vector<std::optional<SheetMap>> SeamlessWalk::unfold(int start, size_t max_faces) const {
  std::vector<std::optional<SheetMap>> map(mesh_.n_faces());
  std::deque<int> queue{start};
  map[size_t(start)] = SheetMap{};
  size_t reached = 1;
  while (!queue.empty() && reached < max_faces) {
    const int f = queue.front();
    queue.pop_front();
    for (auto h : mesh_.fh_range(FaceHandle(f))) {
      const auto o = mesh_.opposite_halfedge_handle(h);
      if (mesh_.is_boundary(o)) continue;
      const int g = mesh_.face_handle(o).idx();
      if (map[size_t(g)]) continue;
      map[size_t(g)] = map[size_t(f)]->after(across(h));
      queue.push_back(g), ++reached;
      if (reached >= max_faces) break;
    }
  }
  return map;
}

std::optional<std::pair<FacePoint, SheetMap>> SeamlessWalk::locate(int start, UV target, size_t max_faces, double tol) const {
  std::vector<char> seen(mesh_.n_faces(), 0);
  std::deque<std::pair<int, SheetMap>> queue{{start, SheetMap{}}};
  seen[size_t(start)] = 1;
  size_t reached = 1;
  while (!queue.empty()) {
    const auto [f, m] = queue.front();
    queue.pop_front();
    std::array<UV, 3> p = corners(f);
    for (UV& x : p) x = m(x);
    if (cross(sub(p[1], p[0]), sub(p[2], p[0])) > 0) {
      const auto [t0, t1] = inside(p, target, target, tol);
      if (t0 <= t1) return std::pair{FacePoint{f, barycentric(p, target)}, m};
    }
    for (auto h : mesh_.fh_range(FaceHandle(f))) {
      const auto o = mesh_.opposite_halfedge_handle(h);
      if (mesh_.is_boundary(o) || reached >= max_faces) continue;
      const int g = mesh_.face_handle(o).idx();
      if (seen[size_t(g)]) continue;
      seen[size_t(g)] = 1, ++reached;
      queue.emplace_back(g, m.after(across(h)));
    }
  }
  return std::nullopt;
}

std::vector<FacePoint> SeamlessWalk::trace(int start, UV a, UV b) const {
  const double tol = 1e-9, step_tol = 1e-12;
  std::vector<FacePoint> out;
  int cur = start;
  SheetMap cur_map{};
  auto image = [&](int f, const SheetMap& m) {
    std::array<UV, 3> p = corners(f);
    for (UV& x : p) x = m(x);
    return p;
  };
  {
    const auto p = image(cur, cur_map);
    out.push_back({cur, barycentric(p, a)});
  }
  double t = 0;
  for (size_t steps = 0; steps < 4 * mesh_.n_faces() + 8; ++steps) {
    const auto p = image(cur, cur_map);
    auto [t0, t1] = inside(p, a, b, tol);
    if (t0 > t + 1e-9 || t1 < t) t1 = t;  // the segment only touches this face where it is
    if (t1 >= 1 - step_tol) {
      out.push_back({cur, barycentric(p, b)});
      return out;
    }
    if (t1 > t) {
      const UV x{a[0] + t1 * (b[0] - a[0]), a[1] + t1 * (b[1] - a[1])};
      out.push_back({cur, barycentric(p, x)});
      t = t1;
    }
    // The next face: of those sharing a corner with this one (their frames carried through the
    // corners' fans), the one the segment stays in longest from t on.
    std::vector<std::pair<int, SheetMap>> near{{cur, cur_map}};
    std::vector<char> seen(mesh_.n_faces(), 0);
    seen[size_t(cur)] = 1;
    std::array<int, 3> corner_v{};
    {
      int i = 0;
      for (auto h : mesh_.fh_range(FaceHandle(cur))) corner_v[size_t(i++)] = mesh_.from_vertex_handle(h).idx();
    }
    auto touches = [&](int g) {
      for (auto v : mesh_.fv_range(FaceHandle(g)))
        if (v.idx() == corner_v[0] || v.idx() == corner_v[1] || v.idx() == corner_v[2]) return true;
      return false;
    };
    int best = -1;
    SheetMap best_map{};
    double best_t = t + step_tol;
    for (size_t i = 0; i < near.size(); ++i) {
      const auto [f, m] = near[i];
      if (f != cur) {
        const auto q = image(f, m);
        if (cross(sub(q[1], q[0]), sub(q[2], q[0])) <= 0) continue;  // folded: no straight path through it
        const auto [s0, s1] = inside(q, a, b, tol);
        if (s0 <= t + 1e-9 && s1 > best_t) best = f, best_map = m, best_t = s1;
      }
      for (auto h : mesh_.fh_range(FaceHandle(f))) {
        const auto o = mesh_.opposite_halfedge_handle(h);
        if (mesh_.is_boundary(o)) continue;
        const int g = mesh_.face_handle(o).idx();
        if (seen[size_t(g)] || !touches(g)) continue;
        seen[size_t(g)] = 1;
        near.emplace_back(g, m.after(across(h)));
      }
    }
    if (best < 0) return {};
    cur = best, cur_map = best_map;
  }
  return {};
}

}  // namespace isoquad
