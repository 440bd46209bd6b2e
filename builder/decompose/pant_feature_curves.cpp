// Partial line inverse mapping of the central cuboid's edges in U_3 (pant_feature_curves.h).
#include "decompose/pant_feature_curves.h"

#include <algorithm>
#include <string>

#include "decompose/pant_unit_maps.h"
#include "surface/point_location.h"

namespace isoquad {

Result<FourCuboid> paperMapsCuboid(const TriMesh& core, const std::vector<int>& hub, const std::vector<int>& b1,
                                   const std::vector<int>& b2, const std::array<SurfacePoint, 4>& corners,
                                   const std::array<double, 2>& strip_split) {
  using R = Result<FourCuboid>;
  auto mr = hubCylinderMap(core, hub, b1, b2);
  if (!mr) return R::failure(mr.error);
  const HubCylinderMap& m = mr.value;
  std::array<Eigen::Vector2d, 8> uv;
  for (int i = 0; i < 4; ++i) {
    auto im = unitSquareImage(m, corners[size_t(i)]);
    if (!im) return R::failure("paper-maps: feature point c" + std::to_string(i) + ": " + im.error);
    uv[size_t(i)] = im.value;
  }
  // Classification in U_3: x runs from B1 (0) to B2 (1), y around the hub branch.
  if (!(std::max(uv[0].x(), uv[3].x()) < std::min(uv[1].x(), uv[2].x())))
    return R::failure("paper-maps: in U_3 the corners c0, c3 are not all nearer B1 than c1, c2");
  if ((uv[0].y() - uv[3].y()) * (uv[1].y() - uv[2].y()) <= 0)
    return R::failure("paper-maps: in U_3 the X- and X+ corner pairs run in opposite directions around the branch");
  for (int e = 0; e < 2; ++e) {
    const double s = strip_split[size_t(e)];
    uv[size_t(4 + e)] = uv[0] + s * (uv[3] - uv[0]);
    // Step 3 [D]: the X+ end is where the iso-v line through the X- point meets c1-c2.
    const double dy = uv[2].y() - uv[1].y();
    const double t = std::abs(dy) > 1e-12 ? (uv[size_t(4 + e)].y() - uv[1].y()) / dy : -1;
    if (!(t > 0 && t < 1)) return R::failure("paper-maps: the iso-v line of bottom edge " + std::to_string(e) + " misses c1-c2 in U_3");
    uv[size_t(6 + e)] = uv[1] + t * (uv[2] - uv[1]);
  }
  const Patch& P = m.map.cut.patches[0];
  UvLocator locator(P.mesh, m.map.map.uv);
  FourCuboid out;
  for (int i = 0; i < 4; ++i) out.nodes[size_t(i)] = corners[size_t(i)];
  std::array<bool, 8> placed{true, true, true, true, false, false, false, false};
  static const int edges[8][2] = {{0, 4}, {4, 5}, {5, 3}, {1, 6}, {6, 7}, {7, 2}, {4, 6}, {5, 7}};
  for (auto& e : edges) {
    const std::string name = "paper-maps: edge " + std::to_string(e[0]) + "-" + std::to_string(e[1]);
    auto seg = locator.inverse_segment(uv[size_t(e[0])], uv[size_t(e[1])]);
    if (!seg) return R::failure(name + " (partial line inverse mapping in U_3): " + seg.error);
    SurfaceCurve c = to_original(m.cylinder, m.map.cut, 0, seg.value);
    for (auto& p : c.points)
      if (!is_valid(m.cylinder, p) || !onCore(m, p)) return R::failure(name + " crosses the filled hub hole in U_3");
    for (int end = 0; end < 2; ++end) {
      const size_t n = size_t(e[end]);
      SurfacePoint& p = end == 0 ? c.points.front() : c.points.back();
      if (!placed[n]) out.nodes[n] = p, placed[n] = true;
      else p = out.nodes[n];  // the located end is this node up to rounding: use the node itself
    }
    if (first_broken_segment(core, c) >= 0) return R::failure(name + " has a segment outside every face of the core");
    out.arcs.push_back({std::move(c), e[0], e[1], false});
  }
  return R::success(std::move(out));
}

}  // namespace isoquad
