#include "surface/square_map.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "surface/harmonic.h"
#include "surface/trace.h"

namespace isoquad {

using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;

namespace {

int count_components(const TriMesh& m) {
  std::vector<int> comp(m.n_faces(), -1);
  int n = 0;
  for (FaceHandle f0 : m.faces()) {
    if (comp[f0.idx()] >= 0) continue;
    std::vector<FaceHandle> stack{f0};
    comp[f0.idx()] = n;
    while (!stack.empty()) {
      FaceHandle f = stack.back();
      stack.pop_back();
      for (FaceHandle g : m.ff_range(f))
        if (comp[g.idx()] < 0) comp[g.idx()] = n, stack.push_back(g);
    }
    ++n;
  }
  return n;
}

long euler(const TriMesh& m) { return long(m.n_vertices()) - long(m.n_edges()) + long(m.n_faces()); }

// The boundary loop in the faces' counter-clockwise direction (boundary halfedges run clockwise).
std::vector<int> ccw_loop(const TriMesh& m) {
  std::vector<int> loop = boundary_loops(m).front();
  std::reverse(loop.begin(), loop.end());
  return loop;
}

// Dirichlet data for the loop traversed from loop[0]: vertex at arc-length fraction s gets place(s, side).
template <class Place>
DirichletValues boundary_by_arc_length(const TriMesh& m, const std::vector<int>& loop, const std::vector<int>& breaks,
                                       Place place) {
  DirichletValues d;
  d.vertices = loop;
  d.values.resize(Eigen::Index(loop.size()), 2);
  const size_t n = loop.size();
  for (size_t side = 0; side < breaks.size(); ++side) {
    size_t a = size_t(breaks[side]), b = side + 1 < breaks.size() ? size_t(breaks[side + 1]) : n;
    std::vector<double> acc{0.0};
    for (size_t i = a; i < b; ++i)
      acc.push_back(acc.back() + (m.point(VertexHandle(loop[(i + 1) % n])) - m.point(VertexHandle(loop[i]))).norm());
    for (size_t i = a; i < b; ++i) {
      Eigen::Vector2d p = place((acc.back() > 0 ? acc[i - a] / acc.back() : 0.0), int(side));
      d.values.row(Eigen::Index(i)) = p.transpose();
    }
  }
  return d;
}

Result<PlanarMap> solve_map(const TriMesh& m, const DirichletValues& d, bool reversed) {
  auto sol = solve_harmonic(m, d);
  if (!sol) return Result<PlanarMap>::failure(sol.error);
  PlanarMap map;
  map.reversed = reversed;
  map.uv.resize(m.n_vertices());
  for (size_t v = 0; v < m.n_vertices(); ++v) map.uv[v] = sol.value.row(Eigen::Index(v)).transpose();
  map.flipped = flipped_faces(m, map.uv, reversed);
  return Result<PlanarMap>::success(std::move(map));
}

}  // namespace

Result<bool> check_disk(const TriMesh& mesh) {
  if (mesh.n_faces() == 0) return Result<bool>::failure("patch has no faces");
  int comps = count_components(mesh);
  if (comps != 1) return Result<bool>::failure("patch is not connected (" + std::to_string(comps) + " components)");
  size_t loops = boundary_loops(mesh).size();
  long chi = euler(mesh);
  if (loops != 1 || chi != 1)
    return Result<bool>::failure("patch is not a disk (" + std::to_string(loops) + " boundary loops, Euler characteristic " +
                                 std::to_string(chi) + ")");
  return Result<bool>::success(true);
}

int corner_order(const TriMesh& disk, const std::array<int, 4>& corners) {
  auto loops = boundary_loops(disk);
  if (loops.size() != 1) return 0;
  std::vector<int> loop = ccw_loop(disk);
  const long n = long(loop.size());
  long pos[4];
  for (int k = 0; k < 4; ++k) {
    auto it = std::find(loop.begin(), loop.end(), corners[k]);
    if (it == loop.end()) return 0;
    pos[k] = it - loop.begin();
  }
  auto fwd = [&](int k) { return ((pos[k] - pos[0]) % n + n) % n; };
  if (fwd(1) > 0 && fwd(1) < fwd(2) && fwd(2) < fwd(3)) return 1;
  if (fwd(3) > 0 && fwd(3) < fwd(2) && fwd(2) < fwd(1)) return -1;
  return 0;
}

std::vector<int> flipped_faces(const TriMesh& mesh, const std::vector<Eigen::Vector2d>& uv, bool reversed) {
  std::vector<int> out;
  for (FaceHandle f : mesh.faces()) {
    auto c = face_corners(mesh, f);
    Eigen::Vector2d a = uv[c[1].idx()] - uv[c[0].idx()], b = uv[c[2].idx()] - uv[c[0].idx()];
    double area = a.x() * b.y() - a.y() * b.x();
    if (reversed) area = -area;
    if (!(area > 0.0)) out.push_back(f.idx());
  }
  return out;
}

Result<PlanarMap> map_to_square(const TriMesh& disk, const std::array<int, 4>& corners) {
  using R = Result<PlanarMap>;
  auto ok = check_disk(disk);
  if (!ok) return R::failure(ok.error);
  int order = corner_order(disk, corners);
  if (order == 0) return R::failure("the four corners are not distinct boundary vertices in boundary order");
  std::vector<int> loop = ccw_loop(disk);
  if (order < 0) std::reverse(loop.begin(), loop.end());
  std::rotate(loop.begin(), std::find(loop.begin(), loop.end(), corners[0]), loop.end());
  std::vector<int> breaks;
  for (int k = 0; k < 4; ++k) breaks.push_back(int(std::find(loop.begin(), loop.end(), corners[k]) - loop.begin()));
  auto d = boundary_by_arc_length(disk, loop, breaks, [](double s, int side) {
    switch (side) {
      case 0: return Eigen::Vector2d(s, 0.0);
      case 1: return Eigen::Vector2d(1.0, s);
      case 2: return Eigen::Vector2d(1.0 - s, 1.0);
      default: return Eigen::Vector2d(0.0, 1.0 - s);
    }
  });
  return solve_map(disk, d, order < 0);
}

Result<PlanarMap> map_to_circle(const TriMesh& disk, int start) {
  using R = Result<PlanarMap>;
  auto ok = check_disk(disk);
  if (!ok) return R::failure(ok.error);
  std::vector<int> loop = ccw_loop(disk);
  auto it = std::find(loop.begin(), loop.end(), start);
  if (it == loop.end()) return R::failure("start vertex " + std::to_string(start) + " is not on the boundary");
  std::rotate(loop.begin(), it, loop.end());
  auto d = boundary_by_arc_length(disk, loop, {0}, [](double s, int) {
    return Eigen::Vector2d(std::cos(2 * M_PI * s), std::sin(2 * M_PI * s));
  });
  return solve_map(disk, d, false);
}

Result<PlanarMap> map_to_circle_sides(const TriMesh& disk, const std::vector<int>& breaks) {
  using R = Result<PlanarMap>;
  auto ok = check_disk(disk);
  if (!ok) return R::failure(ok.error);
  if (breaks.empty()) return R::failure("no side break on the boundary");
  std::vector<int> loop = ccw_loop(disk);
  auto first = std::find(loop.begin(), loop.end(), breaks.front());
  if (first == loop.end()) return R::failure("break vertex " + std::to_string(breaks.front()) + " is not on the boundary");
  std::rotate(loop.begin(), first, loop.end());
  std::vector<int> at;
  for (int b : breaks) {
    const long i = std::find(loop.begin(), loop.end(), b) - loop.begin();
    if (i == long(loop.size()) || (!at.empty() && i <= at.back()))
      return R::failure("break vertex " + std::to_string(b) + " is not on the boundary after the previous one");
    at.push_back(int(i));
  }
  const double k = double(at.size());
  auto d = boundary_by_arc_length(disk, loop, at, [k](double s, int side) {
    const double a = 2 * M_PI * (side + s) / k;
    return Eigen::Vector2d(std::cos(a), std::sin(a));
  });
  return solve_map(disk, d, false);
}

Result<AnnulusMap> map_annulus(const TriMesh& cylinder, int seed) {
  if (seed < 0 || seed >= int(cylinder.n_vertices()))
    return Result<AnnulusMap>::failure("seed vertex " + std::to_string(seed) + " does not exist");
  return map_annulus(cylinder, SurfacePoint::at_vertex(VertexHandle(seed)));
}

Result<AnnulusMap> map_annulus(const TriMesh& cylinder, const SurfacePoint& seed_point) {
  using R = Result<AnnulusMap>;
  if (!is_valid(cylinder, seed_point)) return R::failure("seed is not a valid surface point");
  SurfacePoint start = canonical(cylinder, seed_point);
  if (start.is_face() || (start.is_edge() && !cylinder.is_boundary(OpenMesh::EdgeHandle(start.index))))
    return R::failure("seed does not lie on the boundary");
  // A vertex of the seed's rim: the seed itself, or an end of its boundary edge.
  int seed = start.is_vertex() ? start.index
                               : cylinder.from_vertex_handle(cylinder.halfedge_handle(OpenMesh::EdgeHandle(start.index), 0)).idx();
  if (cylinder.n_faces() == 0 || count_components(cylinder) != 1) return R::failure("mesh is not connected");
  auto loops = boundary_loops(cylinder);
  long chi = euler(cylinder);
  if (loops.size() != 2 || chi != 0)
    return R::failure("mesh is not a cylinder (" + std::to_string(loops.size()) + " boundary loops, Euler characteristic " +
                      std::to_string(chi) + ")");
  int rim0 = std::find(loops[0].begin(), loops[0].end(), seed) != loops[0].end()   ? 0
             : std::find(loops[1].begin(), loops[1].end(), seed) != loops[1].end() ? 1
                                                                                    : -1;
  if (rim0 < 0) return R::failure("seed vertex " + std::to_string(seed) + " is not on a boundary");
  AnnulusMap out;
  auto u = harmonic_function(cylinder, loops[rim0], loops[1 - rim0]);
  if (!u) return R::failure(u.error);
  out.u = std::move(u.value);
  TraceOptions topt;
  auto tr = trace_gradient(cylinder, out.u, start, topt);
  if (!tr) return R::failure(tr.error);
  if (tr.value.stop != TraceStop::Boundary || interpolate(cylinder, out.u, tr.value.curve.points.back()) < 0.5)
    return R::failure("the gradient curve from the seed did not reach the other rim");
  out.seam = tr.value.curve;
  auto cut = cut_along(cylinder, {out.seam});
  if (!cut) return R::failure(cut.error);
  out.cut = std::move(cut.value);
  if (out.cut.patches.size() != 1) return R::failure("cutting along the seam did not give one patch");
  const Patch& P = out.cut.patches[0];
  int s_id = out.cut.refined.curve_vertices[0].front(), e_id = out.cut.refined.curve_vertices[0].back();
  int sl = -1, sr = -1, el = -1, er = -1;
  for (size_t v = 0; v < P.vertex_refined.size(); ++v) {
    int r = P.vertex_refined[v], side = P.cut_side[v];
    if (r == s_id) (side == 1 ? sl : sr) = int(v);
    if (r == e_id) (side == 1 ? el : er) = int(v);
  }
  if (sl < 0 || sr < 0 || el < 0 || er < 0) return R::failure("the opened cylinder lacks the seam's corner copies");
  std::array<int, 4> corners{sl, el, er, sr};
  bool left_first = corner_order(P.mesh, corners) > 0;
  if (!left_first) corners = {sr, er, el, sl};
  auto map = map_to_square(P.mesh, corners);
  if (!map) return R::failure(map.error);
  out.map = std::move(map.value);

  // The paper's variant: the seam copy that the square map puts at y = 0 gets v = 0.
  DirichletValues d;
  for (size_t v = 0; v < P.vertex_refined.size(); ++v) {
    int side = P.cut_side[v];
    if (side != 1 && side != -1) continue;
    d.vertices.push_back(int(v));
  }
  d.values.resize(Eigen::Index(d.vertices.size()), 1);
  for (size_t i = 0; i < d.vertices.size(); ++i)
    d.values(Eigen::Index(i), 0) = (P.cut_side[d.vertices[i]] == 1) == left_first ? 0.0 : 1.0;
  auto v = solve_harmonic(P.mesh, d);
  if (!v) return R::failure("harmonic v on the opened cylinder: " + v.error);
  out.harmonic_map.uv.resize(P.mesh.n_vertices());
  for (size_t i = 0; i < P.mesh.n_vertices(); ++i)
    out.harmonic_map.uv[i] = Eigen::Vector2d(
        interpolate(cylinder, out.u, out.cut.refined.vertex_origin[P.vertex_refined[i]]), v.value(Eigen::Index(i), 0));
  out.harmonic_map.flipped = flipped_faces(P.mesh, out.harmonic_map.uv, false);
  return R::success(std::move(out));
}

}  // namespace isoquad
