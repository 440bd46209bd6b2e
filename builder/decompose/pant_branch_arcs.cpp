// Step 3 [B] for the legs in U_3 (pant_branch_arcs.h).
#include "decompose/pant_branch_arcs.h"

#include <cmath>
#include <functional>
#include <string>

#include "decompose/loop_nodes.h"
#include "surface/curve_intersection.h"
#include "surface/point_location.h"

namespace isoquad {

namespace {

// U_3 seen from the pant: the images of a pant point, and a straight segment pulled back onto the
// pant (error if it leaves the square or enters the fill).
struct U3 {
  std::function<Result<std::vector<Eigen::Vector2d>>(const SurfacePoint&)> images;
  std::function<Result<SurfaceCurve>(const Eigen::Vector2d&, const Eigen::Vector2d&)> segment;
};

Result<SurfaceCurve> offFill(const HubCylinderMap& m, SurfaceCurve c) {
  for (auto& p : c.points)
    if (!is_valid(m.cylinder, p) || !onCore(m, p)) return Result<SurfaceCurve>::failure("it enters the filled hub hole of U_3");
  return Result<SurfaceCurve>::success(std::move(c));
}

// +1 / -1 if y strictly increases / decreases along the four images, else 0.
int yOrder(const std::array<Eigen::Vector2d, 4>& im) {
  int s = 0;
  for (size_t i = 0; i + 1 < 4; ++i) {
    const double d = im[i + 1].y() - im[i].y();
    const int si = d > 0 ? 1 : d < 0 ? -1 : 0;
    if (si == 0 || (s != 0 && si != s)) return 0;
    s = si;
  }
  return s;
}

// The first crossing of `arc` with `other` that is not at one of `allowed` (its own ends), or false.
bool crosses(const TriMesh& pant, const SurfaceCurve& arc, const SurfaceCurve& other, const std::vector<SurfacePoint>& allowed) {
  for (const CurveCrossing& c : intersect_curves(pant, arc, other)) {
    bool ok = false;
    for (auto& a : allowed) ok = ok || (position(pant, c.point) - position(pant, a)).norm() <= 1e-9 * (1 + position(pant, a).norm());
    if (!ok) return true;
  }
  return false;
}

Result<LegBranchArcs> branchArcs(const TriMesh& pant, const U3& u3, const std::vector<int>& b1, const std::vector<int>& b2,
                                 const FourCuboid& cuboid, const std::array<std::vector<Vec3>, 2>& recorded) {
  using R = Result<LegBranchArcs>;
  LegBranchArcs out;
  const std::string cname[2][4] = {{"c0", "n4", "n5", "c3"}, {"c1", "n6", "n7", "c2"}};
  for (int k = 0; k < 2; ++k) {
    const std::vector<int>& loop = k ? b2 : b1;
    const std::string leg = "paper-maps, Step 3 [B], B" + std::to_string(k + 1) + ": ";
    const double side = k;  // u of U_3: 0 on B1, 1 on B2
    std::array<Eigen::Vector2d, 4> im;
    for (size_t i = 0; i < 4; ++i) {
      auto r = u3.images(cuboid.nodes[size_t(kLegCorners[size_t(k)][i])]);
      if (!r) return R::failure(leg + cname[k][i] + " in U_3: " + r.error);
      if (r.value.size() != 1) return R::failure(leg + cname[k][i] + " lies on the seam of U_3");
      im[i] = r.value[0];
    }
    // Classification by v: the corners must lie on one side of U_3's seam, in order along v.
    const int order = yOrder(im);
    if (order == 0)
      return R::failure(leg + "the corners " + cname[k][0] + ", " + cname[k][1] + ", " + cname[k][2] + ", " + cname[k][3] +
                        " are not in order along v in U_3 (its seam crosses the square's free side)");
    std::vector<Vec3> dirs = recorded[size_t(k)];
    auto frame = loopFrame(pant, loop, "B" + std::to_string(k + 1));
    if (!frame) return R::failure(leg + frame.error);
    if (dirs.empty()) {  // reference: D_i at the corner's v (its iso-v line's end on B_k)
      for (size_t i = 0; i < 4; ++i) {
        auto c = u3.segment(im[i], Eigen::Vector2d(side, im[i].y()));
        if (!c) return R::failure(leg + "the iso-v line from " + cname[k][i] + " to B" + std::to_string(k + 1) + ": " + c.error);
        auto d = loopDirection(frame.value, position(pant, c.value.points.back()), "B" + std::to_string(k + 1));
        if (!d) return R::failure(leg + d.error);
        dirs.push_back(d.value);
      }
    }
    if (dirs.size() != 4)
      return R::failure(leg + "the layout records " + std::to_string(dirs.size()) + " directions for D on this loop, 4 needed");
    auto D = loopNodesFromDirections(pant, loop, dirs, "B" + std::to_string(k + 1));
    if (!D) return R::failure(leg + D.error);
    std::array<Eigen::Vector2d, 4> dim;
    for (size_t i = 0; i < 4; ++i) {
      auto r = u3.images(D.value[i]);
      if (!r) return R::failure(leg + "D_" + std::to_string(i) + " in U_3: " + r.error);
      if (r.value.size() != 1) return R::failure(leg + "D_" + std::to_string(i) + " lies on the seam of U_3");
      if (std::abs(r.value[0].x() - side) > 1e-6) return R::failure(leg + "D_" + std::to_string(i) + " does not map onto B" + std::to_string(k + 1) + "'s side of U_3");
      dim[i] = r.value[0];
    }
    // Paired by v: D in the corners' order, else two arcs would cross.
    if (yOrder(dim) != order)
      return R::failure(leg + "the points of D are not in the order of their corners along v in U_3 (their arcs would cross)");
    for (size_t i = 0; i < 4; ++i) {
      const SurfacePoint& from = cuboid.nodes[size_t(kLegCorners[size_t(k)][i])];
      auto c = u3.segment(im[i], dim[i]);
      if (!c) return R::failure(leg + "the arc " + cname[k][i] + " - D_" + std::to_string(i) + " (partial line inverse mapping in U_3): " + c.error);
      pinEnd(pant, c.value, from, true), pinEnd(pant, c.value, D.value[i], false);
      if (first_broken_segment(pant, c.value) >= 0)
        return R::failure(leg + "the arc " + cname[k][i] + " - D_" + std::to_string(i) + " has a segment outside every face of the pant");
      out.arcs[size_t(k)][i] = std::move(c.value);
      out.d[size_t(k)][i] = D.value[i];
    }
    out.directions[size_t(k)] = std::move(dirs);
  }
  // Inside the branches: no arc meets a cuboid edge except at its own corner, nor another arc.
  for (int k = 0; k < 2; ++k)
    for (size_t i = 0; i < 4; ++i) {
      const SurfaceCurve& a = out.arcs[size_t(k)][i];
      const std::vector<SurfacePoint> own{a.points.front()};
      const std::string name = "paper-maps, Step 3 [B]: the arc from node " + std::to_string(kLegCorners[size_t(k)][i]) + " to B" + std::to_string(k + 1);
      for (auto& e : cuboid.arcs)
        if (crosses(pant, a, e.curve, own)) return R::failure(name + " crosses the cuboid edge " + std::to_string(e.from) + "-" + std::to_string(e.to));
      for (int k2 = 0; k2 < 2; ++k2)
        for (size_t j = 0; j < 4; ++j)
          if ((k2 != k || j != i) && crosses(pant, a, out.arcs[size_t(k2)][j], {}))
            return R::failure(name + " crosses the arc from node " + std::to_string(kLegCorners[size_t(k2)][j]));
    }
  return R::success(std::move(out));
}

}  // namespace

Result<LegBranchArcs> legBranchArcs(const TriMesh& pant, const HubCylinderMap& u3, const std::vector<int>& b1,
                                    const std::vector<int>& b2, const FourCuboid& cuboid,
                                    const std::array<std::vector<Vec3>, 2>& recorded) {
  const UvLocator loc(u3.map.cut.patches[0].mesh, u3.map.map.uv);
  U3 view{[&](const SurfacePoint& p) { return cylinderSquareImages(u3, p); },
          [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
            auto seg = loc.inverse_segment(a, b);
            if (!seg) return Result<SurfaceCurve>::failure(seg.error);
            return offFill(u3, to_original(u3.cylinder, u3.map.cut, 0, seg.value));  // core points = pant points
          }};
  return branchArcs(pant, view, b1, b2, cuboid, recorded);
}

Result<LegBranchArcs> legBranchArcs(const TriMesh& pant, const BranchCylinderMap& p3, const std::vector<int>& b1,
                                    const std::vector<int>& b2, const FourCuboid& cuboid,
                                    const std::array<std::vector<Vec3>, 2>& recorded) {
  const HubCylinderMap& m = p3.map;
  const UvLocator loc(m.map.cut.patches[0].mesh, m.map.map.uv);
  U3 view{[&](const SurfacePoint& p) { return branchSquareImages(pant, p3, p); },
          [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
            auto seg = loc.inverse_segment(a, b);
            if (!seg) return Result<SurfaceCurve>::failure(seg.error);
            auto c = offFill(m, to_original(m.cylinder, m.map.cut, 0, seg.value));
            if (!c) return c;
            return Result<SurfaceCurve>::success(to_original(pant, p3.pieces, p3.piece, c.value));
          }};
  return branchArcs(pant, view, b1, b2, cuboid, recorded);
}

FourCuboid withBranchArcs(FourCuboid cuboid, const LegBranchArcs& legs) {
  for (size_t k = 0; k < 2; ++k)
    for (size_t i = 0; i < 4; ++i) {
      cuboid.arcs.push_back({legs.arcs[k][i], kLegCorners[k][i], int(8 + cuboid.leg_nodes.size()), false});
      cuboid.leg_nodes.push_back(legs.d[k][i]);
    }
  cuboid.leg_directions = legs.directions;
  return cuboid;
}

}  // namespace isoquad
