// The one-patch torus layout: a harmonic meridian and a pulled-back straight longitude.
#include "decompose/direct/torus_layout.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "decompose/handles/homology.h"
#include "surface/cut.h"
#include "surface/harmonic.h"
#include "surface/iso_curves.h"
#include "surface/point_location.h"
#include "surface/square_map.h"

namespace isoquad {

namespace {

using OpenMesh::VertexHandle;

// The torus cut open along a closed curve: a cylinder and u, 0 on one rim and 1 on the other.
struct Opened {
  CutMesh cut;
  std::vector<double> u;
};

Result<Opened> openAlong(const TriMesh& torus, const SurfaceCurve& loop) {
  using R = Result<Opened>;
  auto cut = cut_along(torus, {loop});
  if (!cut) return R::failure("cutting along the loop: " + cut.error);
  if (cut.value.patches.size() != 1) return R::failure("the loop separates the surface (it is no generator)");
  const TriMesh& c = cut.value.patches[0].mesh;
  auto rims = boundary_loops(c);
  if (rims.size() != 2) return R::failure("cut along the loop the surface has " + std::to_string(rims.size()) + " rims, not 2");
  auto u = harmonic_function(c, rims[0], rims[1]);
  if (!u) return R::failure("harmonic function on the opened torus: " + u.error);
  return R::success(Opened{std::move(cut.value), std::move(u.value)});
}

// The level-`level` loop of u, as a closed curve on the torus (the longest, should the level
// set have more than one component).
Result<SurfaceCurve> levelLoop(const TriMesh& torus, const Opened& o, double level) {
  using R = Result<SurfaceCurve>;
  const TriMesh& c = o.cut.patches[0].mesh;
  auto curves = iso_curves(c, o.u, level);
  if (!curves) return R::failure("iso-curve: " + curves.error);
  const SurfaceCurve* best = nullptr;
  for (auto& k : curves.value)
    if (k.closed && (!best || length(c, k) > length(c, *best))) best = &k;
  if (!best) return R::failure("the harmonic function has no closed level curve at " + std::to_string(level));
  return R::success(to_original(torus, o.cut, 0, *best));
}

int nearestVertex(const TriMesh& m, const Vec3& q) {
  int best = -1;
  double d = std::numeric_limits<double>::max();
  for (auto v : m.vertices())
    if ((m.point(v) - q).sqrnorm() < d) d = (m.point(v) - q).sqrnorm(), best = v.idx();
  return best;
}

// Direction a curve leaves its start in: towards its first point at least 3% of its length away.
Vec3 leavingDirection(const TriMesh& m, const SurfaceCurve& c) {
  const double need = 0.03 * length(m, c);
  const Vec3 p = position(m, c.points.front());
  for (auto& q : c.points)
    if ((position(m, q) - p).norm() >= need) return (position(m, q) - p).normalized();
  return Vec3(0, 0, 0);
}

SurfaceCurve reversed(SurfaceCurve c) {
  std::reverse(c.points.begin(), c.points.end());
  return c;
}

}  // namespace

Result<TorusCurves> torusLayout(const TriMesh& torus, const std::optional<TorusFrame>& recorded) {
  using R = Result<TorusCurves>;
  const long chi = long(torus.n_vertices()) - long(torus.n_edges()) + long(torus.n_faces());
  if (chi != 0 || !boundary_loops(torus).empty())
    return R::failure("not a closed torus (chi " + std::to_string(chi) + ", " + std::to_string(boundary_loops(torus).size()) +
                      " boundary loops)");
  auto basis = homologyBasis(torus, 0);
  if (!basis) return R::failure("homology basis: " + basis.error);
  if (basis.value.genus != 1 || basis.value.curves.size() != 2)
    return R::failure("genus " + std::to_string(basis.value.genus) + ", a torus layout needs genus 1");
  const auto& len = basis.value.lengths;
  const int shorter = len[0] <= len[1] ? 0 : 1;
  if (len[shorter] > 0.9 * len[1 - shorter])
    return R::failure("the two generator loops are about equally long (" + std::to_string(len[0]) + ", " +
                      std::to_string(len[1]) + "): no rule tells the meridian from the longitude");

  // M: a level loop of u (cut along the generator M0). The reference takes the mid-level; an
  // instance the level through the recorded base point, opened along the mid-level loop
  // first when M0 itself passes near that point (its level would be at a rim).
  auto first = openAlong(torus, basis.value.curves[size_t(shorter)]);
  if (!first) return R::failure("meridian generator: " + first.error);
  auto mid = levelLoop(torus, first.value, 0.5);
  if (!mid) return R::failure("meridian: " + mid.error);
  SurfaceCurve meridian = mid.value;
  if (recorded) {
    const Opened* o = &first.value;
    auto level = [&](const Opened& x) {
      const TriMesh& c = x.cut.patches[0].mesh;
      return x.u[size_t(nearestVertex(c, recorded->base))];
    };
    Result<Opened> second;
    if (double l = level(*o); l < 0.1 || l > 0.9) {
      second = openAlong(torus, mid.value);
      if (!second) return R::failure("meridian: " + second.error);
      o = &second.value;
    }
    auto m = levelLoop(torus, *o, level(*o));
    if (!m) return R::failure("meridian through the recorded base: " + m.error);
    meridian = std::move(m.value);
  }

  // The base node: the meridian point farthest from the centroid, or nearest the recorded base.
  Vec3 centroid(0, 0, 0);
  for (auto v : torus.vertices()) centroid += torus.point(v);
  centroid /= double(std::max<size_t>(1, torus.n_vertices()));
  size_t at = 0;
  for (size_t i = 1; i < meridian.points.size(); ++i) {
    const Vec3 p = position(torus, meridian.points[i]), q = position(torus, meridian.points[at]);
    const bool better = recorded ? (p - recorded->base).norm() < (q - recorded->base).norm()
                                 : (p - centroid).norm() > (q - centroid).norm();
    if (better) at = i;
  }

  // L: open the torus along M; the base's copies p- and p+ lie on the two rims.
  auto cutM = cut_along(torus, {meridian});
  if (!cutM) return R::failure("cutting along the meridian: " + cutM.error);
  if (cutM.value.patches.size() != 1) return R::failure("the meridian separates the surface");
  const Patch& cyl = cutM.value.patches[0];
  const int base_refined = cutM.value.refined.curve_vertices[0][at];
  auto rims = boundary_loops(cyl.mesh);
  if (rims.size() != 2) return R::failure("cut along the meridian the torus has " + std::to_string(rims.size()) + " rims");
  std::array<int, 2> copy{-1, -1};
  std::array<size_t, 2> pos{0, 0};
  for (int r = 0; r < 2; ++r)
    for (size_t i = 0; i < rims[r].size(); ++i)
      if (cyl.vertex_refined[rims[r][i]] == base_refined) copy[r] = rims[r][i], pos[r] = i;
  if (copy[0] < 0 || copy[1] < 0) return R::failure("the base node has no copy on one of the meridian's two sides");
  // The helper seam of the square map starts half-way round rim 0, away from the base.
  const auto& rim = rims[0];
  std::vector<double> arc(rim.size() + 1, 0);
  for (size_t i = 0; i < rim.size(); ++i) {
    const int a = rim[(pos[0] + i) % rim.size()], b = rim[(pos[0] + i + 1) % rim.size()];
    arc[i + 1] = arc[i] + (cyl.mesh.point(VertexHandle(a)) - cyl.mesh.point(VertexHandle(b))).norm();
  }
  size_t half = 0;
  while (half + 1 < rim.size() && arc[half + 1] <= 0.5 * arc.back()) ++half;
  auto square = map_annulus(cyl.mesh, rim[(pos[0] + half) % rim.size()]);
  if (!square) return R::failure("square map of the opened torus: " + square.error);
  if (!square.value.map.flipped.empty())
    return R::failure("square map of the opened torus: " + std::to_string(square.value.map.flipped.size()) + " triangles flip");
  const Patch& disk = square.value.cut.patches[0];
  std::array<Eigen::Vector2d, 2> uv;
  std::array<int, 2> found{0, 0};
  for (size_t d = 0; d < disk.mesh.n_vertices(); ++d) {
    const SurfacePoint& o = square.value.cut.refined.vertex_origin[size_t(disk.vertex_refined[d])];
    for (int r = 0; r < 2; ++r)
      if (o.is_vertex() && o.index == copy[r]) uv[r] = square.value.map.uv[d], ++found[r];
  }
  if (found[0] != 1 || found[1] != 1) return R::failure("the base node's copies are not single vertices of the square map");
  for (int r = 0; r < 2; ++r)
    if (uv[r].y() < 0.03 || uv[r].y() > 0.97)
      return R::failure("the base node lies on the square map's helper seam (the longitude would run along it)");
  UvLocator loc(disk.mesh, square.value.map.uv);
  auto seg = loc.inverse_segment(uv[0], uv[1]);
  if (!seg) return R::failure("longitude: " + seg.error);

  TorusCurves out;
  out.base = canonical(torus, meridian.points[at]);
  out.longitude = to_original(torus, cutM.value, 0, to_original(cyl.mesh, square.value.cut, 0, seg.value));
  out.longitude.closed = false;
  out.longitude.points.front() = out.base, out.longitude.points.back() = out.base;
  out.meridian.closed = false;
  for (size_t i = 0; i <= meridian.points.size(); ++i)
    out.meridian.points.push_back(meridian.points[(at + i) % meridian.points.size()]);
  out.meridian.points.front() = out.base, out.meridian.points.back() = out.base;
  const Vec3 dm = leavingDirection(torus, out.meridian), dl = leavingDirection(torus, out.longitude);
  if (recorded) {
    if ((dm | recorded->meridian_dir) < 0) out.meridian = reversed(out.meridian);
    if ((dl | recorded->longitude_dir) < 0) out.longitude = reversed(out.longitude);
    out.frame = *recorded;
  } else {
    out.frame = {position(torus, out.base), dm, dl};
  }
  return R::success(std::move(out));
}

}  // namespace isoquad
