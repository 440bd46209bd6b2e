// The four-cuboid of a pant whose hub is a 4-corner loop: straight segments in the square map
// of the pant with its holes filled, pulled back onto the surface.
#include "decompose/pant_corner_hub.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "surface/hole_fill.h"
#include "surface/point_location.h"
#include "surface/square_map.h"

namespace isoquad {

namespace {

using OpenMesh::VertexHandle;
using R = Result<FourCuboid>;

// The boundary halfedge leaving loop[0] towards loop[1] (or any boundary halfedge leaving it).
OpenMesh::HalfedgeHandle boundaryHalfedge(const TriMesh& m, const std::vector<int>& loop) {
  OpenMesh::HalfedgeHandle any;
  for (auto h : m.voh_range(VertexHandle(loop.front()))) {
    if (!m.is_boundary(h)) continue;
    if (loop.size() > 1 && m.to_vertex_handle(h).idx() == loop[1]) return h;
    any = h;
  }
  return any;
}

}  // namespace

Result<FourCuboid> cornerHubCuboid(const TriMesh& pant, const std::array<int, 4>& corners, const std::vector<int>& b1,
                                   const std::vector<int>& b2) {
  const size_t nv = pant.n_vertices(), ne = pant.n_edges(), nf = pant.n_faces();
  TriMesh filled = pant;
  for (const std::vector<int>* loop : {&b1, &b2}) {
    auto h = boundaryHalfedge(filled, *loop);
    if (!h.is_valid()) return R::failure("corner hub: a leg loop has no boundary halfedge");
    auto f = fill_hole(filled, h);
    if (!f) return R::failure("corner hub: filling a leg loop: " + f.error);
  }
  if (auto d = check_disk(filled); !d) return R::failure("corner hub: the pant with its legs filled: " + d.error);
  auto map = map_to_square(filled, corners);
  if (!map) return R::failure("corner hub: square map: " + map.error);
  if (!map.value.flipped.empty()) return R::failure("corner hub: square map: " + std::to_string(map.value.flipped.size()) + " triangles flip");
  std::vector<Eigen::Vector2d> uv = std::move(map.value.uv);
  auto box = [&](const std::vector<int>& l) {
    Eigen::AlignedBox2d b;
    for (int v : l) b.extend(uv[size_t(v)]);
    return b;
  };
  // A symmetry of the square that puts B1's image before B2's along u (the X- side at u = 0).
  const Eigen::Vector2d d = box(b2).center() - box(b1).center();
  const bool transpose = std::abs(d.y()) > std::abs(d.x());
  const bool mirror = (transpose ? d.y() : d.x()) < 0;
  for (auto& p : uv) {
    if (transpose) std::swap(p.x(), p.y());
    if (mirror) p.x() = 1 - p.x();
  }
  const Eigen::AlignedBox2d h1 = box(b1), h2 = box(b2);
  const double gap = h2.min().x() - h1.max().x();
  if (!(gap > 1e-3))
    return R::failure("corner hub: the legs' images in the square map overlap along the axis joining them (gap " + std::to_string(gap) + ")");
  for (const Eigen::AlignedBox2d* b : {&h1, &h2})
    if (!(b->min().y() > 1e-3 && b->max().y() < 1 - 1e-3 && b->min().x() > 1e-3 && b->max().x() < 1 - 1e-3))
      return R::failure("corner hub: a leg's image touches the square's sides");
  // The corners under the cuboid a fifth of the way from the legs' boxes to the square's top
  // and bottom. The patches between the hub's long sides and the bottom edges are trapezoids
  // whose angle at the box corners is the plate's worst (a third of the way: 16.6-19.4°, SJ min
  // 0.285-0.33 over the full family; a fifth: SJ min 0.333). Halfway made a small leg's square
  // side so long that the branch arcs from these corners ran within ~25 degrees of it (folded
  // quads on the coarse plate); 0.15 failed two full-size replays (rim nodes paired otherwise,
  // before instances took the reference's pairing).
  // One level for both legs keeps the bottom edges straight across (with a level per leg the X-
  // side's lower piece and the bottom edge met at ~180 degrees: folds again).
  const double sA = h1.max().x() + gap / 4, sB = h2.min().x() - gap / 4;
  const double lo = std::min(h1.min().y(), h2.min().y()), hi = std::max(h1.max().y(), h2.max().y());
  constexpr double kLevel = 0.2;
  const double vlo = lo * (1 - kLevel), vhi = hi + (1 - hi) * kLevel;
  const Eigen::Vector2d P[8] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}, {sA, vhi}, {sA, vlo}, {sB, vhi}, {sB, vlo}};
  FourCuboid out;
  for (int k = 0; k < 4; ++k) {  // node k: the corner at P[k]
    int best = 0;
    for (int c = 1; c < 4; ++c)
      if ((uv[size_t(corners[c])] - P[k]).norm() < (uv[size_t(corners[best])] - P[k]).norm()) best = c;
    if ((uv[size_t(corners[best])] - P[k]).norm() > 1e-9) return R::failure("corner hub: a corner is not at a corner of the square");
    out.nodes[k] = SurfacePoint::at_vertex(VertexHandle(corners[best]));
  }
  UvLocator loc(filled, uv);
  auto real = [&](const SurfacePoint& p) {
    return p.is_vertex() ? size_t(p.index) < nv : p.is_edge() ? size_t(p.index) < ne : size_t(p.index) < nf;
  };
  for (int k = 4; k < 8; ++k) {
    auto q = loc.locate(P[k], 1e-9);
    if (!q || !real(q.value)) return R::failure("corner hub: cuboid corner " + std::to_string(k) + " is not on the pant");
    out.nodes[k] = q.value;
  }
  const int arcs[8][2] = {{0, 4}, {4, 5}, {5, 3}, {1, 6}, {6, 7}, {7, 2}, {4, 6}, {5, 7}};
  for (auto [a, b] : arcs) {
    auto c = loc.inverse_segment(P[a], P[b]);
    if (!c) return R::failure("corner hub: segment " + std::to_string(a) + "-" + std::to_string(b) + ": " + c.error);
    for (const SurfacePoint& p : c.value.points)
      if (!real(p)) return R::failure("corner hub: segment " + std::to_string(a) + "-" + std::to_string(b) + " crosses a filled leg");
    c.value.points.front() = out.nodes[a], c.value.points.back() = out.nodes[b];
    out.arcs.push_back({std::move(c.value), a, b, false});
  }
  return R::success(std::move(out));
}

}  // namespace isoquad
