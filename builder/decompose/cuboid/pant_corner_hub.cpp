// The four-cuboid of a pant whose hub is a 4-corner loop: straight segments in the square map
// of the pant with its holes filled, pulled back onto the surface.
#include "decompose/cuboid/pant_corner_hub.h"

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

// The pant with both legs filled, mapped onto the unit square with its corners at the
// square's, turned so that B1's image lies on the u = 0 side of B2's; h1, h2 their boxes.
struct HubSquareMap {
  TriMesh filled;
  std::vector<Eigen::Vector2d> uv;
  Eigen::AlignedBox2d h1, h2;
  size_t nv = 0, ne = 0, nf = 0;  // the pant's own elements come first in `filled`
  bool real(const SurfacePoint& p) const {
    return p.is_vertex() ? size_t(p.index) < nv : p.is_edge() ? size_t(p.index) < ne : size_t(p.index) < nf;
  }
};

Result<HubSquareMap> hubSquare(const TriMesh& pant, const std::array<int, 4>& corners, const std::vector<int>& b1,
                            const std::vector<int>& b2) {
  using S = Result<HubSquareMap>;
  HubSquareMap out;
  out.nv = pant.n_vertices(), out.ne = pant.n_edges(), out.nf = pant.n_faces();
  out.filled = pant;
  TriMesh& filled = out.filled;
  for (const std::vector<int>* loop : {&b1, &b2}) {
    auto h = boundaryHalfedge(filled, *loop);
    if (!h.is_valid()) return S::failure("corner hub: a leg loop has no boundary halfedge");
    auto f = fill_hole(filled, h);
    if (!f) return S::failure("corner hub: filling a leg loop: " + f.error);
  }
  if (auto d = check_disk(filled); !d) return S::failure("corner hub: the pant with its legs filled: " + d.error);
  auto map = map_to_square(filled, corners);
  if (!map) return S::failure("corner hub: square map: " + map.error);
  if (!map.value.flipped.empty()) return S::failure("corner hub: square map: " + std::to_string(map.value.flipped.size()) + " triangles flip");
  out.uv = std::move(map.value.uv);
  auto box = [&](const std::vector<int>& l) {
    Eigen::AlignedBox2d b;
    for (int v : l) b.extend(out.uv[size_t(v)]);
    return b;
  };
  // A symmetry of the square that puts B1's image before B2's along u (the X- side at u = 0).
  const Eigen::Vector2d d = box(b2).center() - box(b1).center();
  const bool transpose = std::abs(d.y()) > std::abs(d.x());
  const bool mirror = (transpose ? d.y() : d.x()) < 0;
  for (auto& p : out.uv) {
    if (transpose) std::swap(p.x(), p.y());
    if (mirror) p.x() = 1 - p.x();
  }
  out.h1 = box(b1), out.h2 = box(b2);
  const double gap = out.h2.min().x() - out.h1.max().x();
  if (!(gap > 1e-3))
    return S::failure("corner hub: the legs' images in the square map overlap along the axis joining them (gap " + std::to_string(gap) + ")");
  for (const Eigen::AlignedBox2d* b : {&out.h1, &out.h2})
    if (!(b->min().y() > 1e-3 && b->max().y() < 1 - 1e-3 && b->min().x() > 1e-3 && b->max().x() < 1 - 1e-3))
      return S::failure("corner hub: a leg's image touches the square's sides");
  return S::success(std::move(out));
}

}  // namespace

Result<CornerGrid> cornerHubGrid(const TriMesh& pant, const std::array<int, 4>& corners, const std::vector<int>& b1,
                                 const std::vector<int>& b2) {
  using S = Result<CornerGrid>;
  auto sq = hubSquare(pant, corners, b1, b2);
  if (!sq) return S::failure(sq.error);
  const HubSquareMap& H = sq.value;
  // The blocks' sides at fixed fractions of the room round the legs' boxes: kRoom of the way
  // from a box to the square's side, kGap of the gap between the boxes. The rows, shared by
  // both blocks, start from the boxes' mean extent in v, so every node moves smoothly with the
  // design parameters (a max over the legs would kink where the two legs' sizes cross: the
  // design centre of the plate, where the ROM's interpolation then suffers); they keep a
  // quarter of the room to the larger box where that mean would not clear it. On the plate a
  // block is then 0.9-1.5 hole radii wider than its hole on each side and nearly square (a
  // ring of 0.8 radii with shared rows made a small hole's block 2.3 times taller than wide
  // beside a large one: SJ min 0.28).
  constexpr double kRoom = 0.4, kGap = 1.0 / 3.0;
  const Eigen::AlignedBox2d& h1 = H.h1;
  const Eigen::AlignedBox2d& h2 = H.h2;
  const double gap = h2.min().x() - h1.max().x();
  const double a1 = h1.min().x() * (1 - kRoom), c1 = h1.max().x() + kGap * gap;
  const double a2 = h2.min().x() - kGap * gap, c2 = h2.max().x() + kRoom * (1 - h2.max().x());
  const double mean_lo = 0.5 * (h1.min().y() + h2.min().y()), mean_hi = 0.5 * (h1.max().y() + h2.max().y());
  const double min_lo = std::min(h1.min().y(), h2.min().y()), max_hi = std::max(h1.max().y(), h2.max().y());
  const double lo = std::min(mean_lo * (1 - kRoom), min_lo * (1 - kRoom / 4));
  const double hi = std::max(mean_hi + kRoom * (1 - mean_hi), max_hi + kRoom / 4 * (1 - max_hi));
  const std::array<double, 6> us{0, a1, c1, a2, c2, 1};
  const std::array<double, 4> vs{0, lo, hi, 1};
  UvLocator loc(H.filled, H.uv);
  std::vector<double> u_of(H.uv.size()), v_of(H.uv.size());
  for (size_t k = 0; k < H.uv.size(); ++k) u_of[k] = H.uv[k].x(), v_of[k] = H.uv[k].y();
  CornerGrid out;
  std::array<std::array<int, 4>, 6> node{};  // node[i][j]: the node at (us[i], vs[j])
  std::array<std::array<Eigen::Vector2d, 4>, 6> at{};  // where it is in the map
  for (size_t j = 0; j < vs.size(); ++j) {
    for (size_t i = 0; i < us.size(); ++i) {
      const Eigen::Vector2d q(us[i], vs[j]);
      const bool rim = i == 0 || i + 1 == us.size() || j == 0 || j + 1 == vs.size();
      const bool square_corner = (i == 0 || i + 1 == us.size()) && (j == 0 || j + 1 == vs.size());
      node[i][j] = int(out.nodes.size());
      if (square_corner) {
        int best = 0;
        for (int c = 1; c < 4; ++c)
          if ((H.uv[size_t(corners[c])] - q).norm() < (H.uv[size_t(corners[best])] - q).norm()) best = c;
        if ((H.uv[size_t(corners[best])] - q).norm() > 1e-9) return S::failure("corner grid: a corner is not at a corner of the square");
        out.nodes.push_back(SurfacePoint::at_vertex(VertexHandle(corners[best])));
        out.corner.push_back(best);
        at[i][j] = H.uv[size_t(corners[best])];
      } else {
        auto p = loc.locate(q, 1e-9);
        if (!p || !H.real(p.value))
          return S::failure("corner grid: node (" + std::to_string(i) + ", " + std::to_string(j) + ") is not on the pant");
        // Snapped as Builder::addNode snaps nodes (1e-4), and the pieces aimed at the snapped
        // point: a node moved after them lies beside their last segments, on an edge one of
        // them runs along (on coarse meshes: a patch without its corner).
        const SurfacePoint n = canonical(pant, p.value, 1e-4);
        out.nodes.push_back(n);
        out.corner.push_back(-1);
        at[i][j] = {interpolate(H.filled, u_of, n), interpolate(H.filled, v_of, n)};
      }
      out.on_rim.push_back(rim);
    }
  }
  auto segment = [&](size_t i0, size_t j0, size_t i1, size_t j1) -> std::string {
    auto c = loc.inverse_segment(at[i0][j0], at[i1][j1]);
    const std::string which = "corner grid: segment (" + std::to_string(i0) + ", " + std::to_string(j0) + ")-(" +
                              std::to_string(i1) + ", " + std::to_string(j1) + ")";
    if (!c) return which + ": " + c.error;
    for (const SurfacePoint& p : c.value.points)
      if (!H.real(p)) return which + " crosses a filled leg";
    const int a = node[i0][j0], b = node[i1][j1];
    c.value.points.front() = out.nodes[size_t(a)], c.value.points.back() = out.nodes[size_t(b)];
    out.arcs.push_back({std::move(c.value), a, b, false});
    return "";
  };
  // The rows' and columns' pieces inside the square (the square's sides are the hub loop's).
  for (size_t j = 1; j + 1 < vs.size(); ++j)
    for (size_t i = 0; i + 1 < us.size(); ++i)
      if (auto e = segment(i, j, i + 1, j); !e.empty()) return S::failure(e);
  for (size_t i = 1; i + 1 < us.size(); ++i)
    for (size_t j = 0; j + 1 < vs.size(); ++j)
      if (auto e = segment(i, j, i, j + 1); !e.empty()) return S::failure(e);
  return S::success(std::move(out));
}

Result<FourCuboid> cornerHubCuboid(const TriMesh& pant, const std::array<int, 4>& corners, const std::vector<int>& b1,
                                   const std::vector<int>& b2) {
  auto sq = hubSquare(pant, corners, b1, b2);
  if (!sq) return R::failure(sq.error);
  const HubSquareMap& H = sq.value;
  const std::vector<Eigen::Vector2d>& uv = H.uv;
  const Eigen::AlignedBox2d& h1 = H.h1;
  const Eigen::AlignedBox2d& h2 = H.h2;
  const double gap = h2.min().x() - h1.max().x();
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
  UvLocator loc(H.filled, uv);
  for (int k = 4; k < 8; ++k) {
    auto q = loc.locate(P[k], 1e-9);
    if (!q || !H.real(q.value)) return R::failure("corner hub: cuboid corner " + std::to_string(k) + " is not on the pant");
    out.nodes[k] = q.value;
  }
  const int arcs[8][2] = {{0, 4}, {4, 5}, {5, 3}, {1, 6}, {6, 7}, {7, 2}, {4, 6}, {5, 7}};
  for (auto [a, b] : arcs) {
    auto c = loc.inverse_segment(P[a], P[b]);
    if (!c) return R::failure("corner hub: segment " + std::to_string(a) + "-" + std::to_string(b) + ": " + c.error);
    for (const SurfacePoint& p : c.value.points)
      if (!H.real(p)) return R::failure("corner hub: segment " + std::to_string(a) + "-" + std::to_string(b) + " crosses a filled leg");
    c.value.points.front() = out.nodes[a], c.value.points.back() = out.nodes[b];
    out.arcs.push_back({std::move(c.value), a, b, false});
  }
  return R::success(std::move(out));
}

}  // namespace isoquad
