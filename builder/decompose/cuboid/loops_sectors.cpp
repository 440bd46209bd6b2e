// Radials between the holes of a loops-n region: angular gaps round the inner loop, gradient descents.
#include "decompose/cuboid/loops_sectors.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "decompose/cuboid/loop_nodes.h"
#include "decompose/loops.h"
#include "surface/trace.h"

namespace isoquad {

namespace {

// Angles round the inner loop's axis, in its best-fit plane (e1 towards its first vertex).
struct AngleFrame {
  Vec3 centroid, e1, e2;
  double operator()(const Vec3& p) const {
    const Vec3 d = p - centroid;
    return std::atan2(d.dot(e2), d.dot(e1));
  }
};

double wrap(double a) {  // into (-pi, pi]
  while (a <= -M_PI) a += 2 * M_PI;
  while (a > M_PI) a -= 2 * M_PI;
  return a;
}

}  // namespace

Result<SectorRadials> sectorRadials(const TriMesh& m, const std::vector<int>& inner, const std::vector<int>& outer,
                                    const std::vector<std::vector<int>>& holes, const std::string& where) {
  using R = Result<SectorRadials>;
  if (holes.size() < 2) return R::failure(where + ": sectors need at least two holes (has " + std::to_string(holes.size()) + ")");
  auto frame = loopFrame(m, inner, where + ", inner loop");
  if (!frame) return R::failure(frame.error);
  AngleFrame af;
  af.centroid = frame.value.centroid;
  const Vec3 n = frame.value.normal;
  Vec3 d0 = m.point(OpenMesh::VertexHandle(inner[0])) - af.centroid;
  d0 -= d0.dot(n) * n;
  if (!(d0.norm() > 0)) return R::failure(where + ": the inner loop's first vertex lies on its axis");
  af.e1 = d0.normalized();
  af.e2 = n.cross(af.e1);

  // Each hole's angular extent [lo, hi] round the axis, from its centroid's angle.
  struct Extent { double mid, lo, hi; };
  std::vector<Extent> ext;
  for (size_t h = 0; h < holes.size(); ++h) {
    const double mid = af(loopShape(m, holes[h]).centroid);
    double lo = 0, hi = 0;
    for (int v : holes[h]) {
      const double a = wrap(af(m.point(OpenMesh::VertexHandle(v))) - mid);
      lo = std::min(lo, a), hi = std::max(hi, a);
    }
    if (hi - lo > 0.9 * M_PI)
      return R::failure(where + ": hole " + std::to_string(h) + " spans " + std::to_string(int(std::lround((hi - lo) * 180 / M_PI))) +
                        " degrees round the inner loop's axis: it does not lie beside the inner loop");
    ext.push_back({mid, mid + lo, mid + hi});
  }
  SectorRadials out;
  out.hole_order.resize(holes.size());
  std::iota(out.hole_order.begin(), out.hole_order.end(), 0);
  // Counter-clockwise from hole 0, so the order starts with hole 0 on every instance.
  auto ccw = [&](int h) { return h == 0 ? 0.0 : std::fmod(ext[size_t(h)].mid - ext[0].mid + 4 * M_PI, 2 * M_PI); };
  std::sort(out.hole_order.begin(), out.hole_order.end(), [&](int a, int b) { return ccw(a) < ccw(b); });

  std::vector<Vec3> dirs;
  for (size_t k = 0; k < holes.size(); ++k) {
    const Extent& a = ext[size_t(out.hole_order[k])];
    const Extent& b = ext[size_t(out.hole_order[(k + 1) % holes.size()])];
    const double gap = std::fmod(b.lo - a.hi + 4 * M_PI, 2 * M_PI);
    const double span = std::fmod(b.mid - a.mid + 4 * M_PI, 2 * M_PI);
    if (!(gap > 0) || gap >= span)
      return R::failure(where + ": holes " + std::to_string(out.hole_order[k]) + " and " +
                        std::to_string(out.hole_order[(k + 1) % holes.size()]) +
                        " overlap in angle round the inner loop: no radial fits between them");
    const double t = a.hi + 0.5 * gap;
    dirs.push_back(std::cos(t) * af.e1 + std::sin(t) * af.e2);
  }
  auto nodes = loopNodesFromDirections(m, inner, dirs, where + ", inner loop");
  if (!nodes) return R::failure(nodes.error);
  out.inner = nodes.value;

  // Radial k: the line of constant angle round the inner loop's axis through its inner node
  // (the integral curve of the in-plane radial direction, straight on a planar face), so it
  // meets the outer loop at the inner node's angle on every instance.
  std::vector<Vec3> radial(m.n_faces());
  for (auto f : m.faces()) {
    Vec3 c(0, 0, 0);
    for (auto v : m.fv_range(f)) c += m.point(v) / 3.0;
    Vec3 d = c - af.centroid;
    d -= d.dot(n) * n;
    radial[size_t(f.idx())] = d.norm() > 0 ? Vec3(d.normalized()) : Vec3(0, 0, 0);
  }
  std::vector<char> on_outer(m.n_vertices(), 0);
  for (int v : outer) on_outer[size_t(v)] = 1;
  auto onOuter = [&](const SurfacePoint& p) {
    if (p.is_vertex()) return on_outer[size_t(p.index)] != 0;
    if (!p.is_edge()) return false;
    const auto h = m.halfedge_handle(OpenMesh::EdgeHandle(p.index), 0);
    return on_outer[size_t(m.from_vertex_handle(h).idx())] && on_outer[size_t(m.to_vertex_handle(h).idx())];
  };
  for (size_t k = 0; k < out.inner.size(); ++k) {
    auto tr = trace_field(m, radial, out.inner[k]);
    const std::string which = where + ": radial " + std::to_string(k);
    if (!tr) return R::failure(which + ": " + tr.error);
    SurfaceCurve c = std::move(tr.value.curve);
    if (c.points.size() < 2 || !onOuter(canonical(m, c.points.back(), 1e-9)))
      return R::failure(which + " (at " + std::to_string(int(std::lround(std::atan2(dirs[k].dot(af.e2), dirs[k].dot(af.e1)) * 180 / M_PI))) +
                        " degrees) stops before the outer loop: it runs into a hole, or the face is not flat enough round the inner loop's axis");
    out.outer.push_back(c.points.back());
    out.radials.push_back(std::move(c));
  }
  return R::success(std::move(out));
}

}  // namespace isoquad
