// Step 3 [B]: the branch arcs in U_3 (legs) and U_2 (a smooth hub's branch), pant_branch_arcs.h.
#include "decompose/cuboid/pant_branch_arcs.h"

#include <cmath>
#include <functional>
#include <string>

#include "decompose/cuboid/loop_nodes.h"
#include "surface/curve_intersection.h"
#include "surface/point_location.h"

namespace isoquad {

namespace {

// A map U_k seen from the pant: the images of a pant point, and a straight segment pulled back
// onto the pant (error if it leaves the square or enters the fill).
struct U3 {
  std::function<Result<std::vector<Eigen::Vector2d>>(const SurfacePoint&)> images;
  std::function<Result<SurfaceCurve>(const Eigen::Vector2d&, const Eigen::Vector2d&)> segment;
};

Result<SurfaceCurve> offFill(const HubCylinderMap& m, SurfaceCurve c) {
  for (auto& p : c.points)
    if (!is_valid(m.cylinder, p) || !onCore(m, p)) return Result<SurfaceCurve>::failure("it enters the map's filled hole");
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

// True if `arc` meets `other` at a point other than those in `allowed` (its own corner).
bool crosses(const TriMesh& pant, const SurfaceCurve& arc, const SurfaceCurve& other, const std::vector<SurfacePoint>& allowed) {
  const double same = 1e-9 * boundingBoxDiagonal(pant);  // one point up to round-off: 1e-9 of the pant's size
  for (const CurveCrossing& c : intersect_curves(pant, arc, other)) {
    bool ok = false;
    for (auto& a : allowed) ok = ok || (position(pant, c.point) - position(pant, a)).norm() <= same;
    if (!ok) return true;
  }
  return false;
}

const char* const kCornerNames[8] = {"c0", "c1", "c2", "c3", "n4", "n5", "n6", "n7"};

std::string branchName(int b) { return b < 2 ? "B" + std::to_string(b + 1) : std::string("the hub's branch"); }

// One branch's arcs in the map `u3` (loop at x = side): Step 3 [B].
Result<BranchArcs> branchArcs(const TriMesh& pant, const U3& u3, const std::vector<int>& loop, double side, int b,
                              const FourCuboid& cuboid, const std::vector<Vec3>& recorded, const std::string& map) {
  using R = Result<BranchArcs>;
  BranchArcs out;
  out.branch = b;
  const auto& corners = kBranchCorners[size_t(b)];
  const std::string leg = "paper-maps, Step 3 [B], " + branchName(b) + ": ", lname = b < 2 ? branchName(b) : "the hub loop";
  std::array<Eigen::Vector2d, 4> im;
  for (size_t i = 0; i < 4; ++i) {
    auto r = u3.images(cuboid.nodes[size_t(corners[i])]);
    if (!r) return R::failure(leg + kCornerNames[corners[i]] + " in " + map + ": " + r.error);
    if (r.value.size() != 1) return R::failure(leg + kCornerNames[corners[i]] + " lies on the seam of " + map);
    im[i] = r.value[0];
  }
  // Classification by v: the corners must lie on one side of the map's seam, in order along v.
  const int order = yOrder(im);
  if (order == 0)
    return R::failure(leg + "the corners " + kCornerNames[corners[0]] + ", " + kCornerNames[corners[1]] + ", " + kCornerNames[corners[2]] +
                      ", " + kCornerNames[corners[3]] + " are not in order along v in " + map + " (its seam crosses their square)");
  std::vector<Vec3> dirs = recorded;
  auto frame = loopFrame(pant, loop, lname);
  if (!frame) return R::failure(leg + frame.error);
  if (dirs.empty()) {  // reference: D_i at the corner's v (its iso-v line's end on the loop)
    for (size_t i = 0; i < 4; ++i) {
      auto c = u3.segment(im[i], Eigen::Vector2d(side, im[i].y()));
      if (!c) return R::failure(leg + "the iso-v line from " + kCornerNames[corners[i]] + " to " + lname + ": " + c.error);
      auto d = loopDirection(frame.value, position(pant, c.value.points.back()), lname);
      if (!d) return R::failure(leg + d.error);
      dirs.push_back(d.value);
    }
  }
  if (dirs.size() != 4)
    return R::failure(leg + "the layout records " + std::to_string(dirs.size()) + " directions for D on this loop, 4 needed");
  auto D = loopNodesFromDirections(pant, loop, dirs, lname);
  if (!D) return R::failure(leg + D.error);
  std::array<Eigen::Vector2d, 4> dim;
  for (size_t i = 0; i < 4; ++i) {
    auto r = u3.images(D.value[i]);
    if (!r) return R::failure(leg + "D_" + std::to_string(i) + " in " + map + ": " + r.error);
    if (r.value.size() != 1) return R::failure(leg + "D_" + std::to_string(i) + " lies on the seam of " + map);
    if (std::abs(r.value[0].x() - side) > 1e-6) return R::failure(leg + "D_" + std::to_string(i) + " does not map onto " + lname + "'s side of " + map);
    dim[i] = r.value[0];
  }
  // Paired by v: D in the corners' order, else two arcs would cross.
  if (yOrder(dim) != order)
    return R::failure(leg + "the points of D are not in the order of their corners along v in " + map + " (their arcs would cross)");
  for (size_t i = 0; i < 4; ++i) {
    const SurfacePoint& from = cuboid.nodes[size_t(corners[i])];
    const std::string arc = "the arc " + std::string(kCornerNames[corners[i]]) + " - D_" + std::to_string(i);
    auto c = u3.segment(im[i], dim[i]);
    if (!c) return R::failure(leg + arc + " (partial line inverse mapping in " + map + "): " + c.error);
    pinEnd(pant, c.value, from, true), pinEnd(pant, c.value, D.value[i], false);
    if (first_broken_segment(pant, c.value) >= 0) return R::failure(leg + arc + " has a segment outside every face of the pant");
    out.arcs[i] = std::move(c.value);
    out.d[i] = D.value[i];
  }
  out.directions = std::move(dirs);
  return R::success(std::move(out));
}

// Inside the branches: no arc of `fresh` meets a cuboid edge except at its own corner, nor another branch arc.
std::string crossingError(const TriMesh& pant, const FourCuboid& cuboid, const std::vector<BranchArcs>& fresh,
                          const std::vector<BranchArcs>& others) {
  std::vector<const BranchArcs*> all;
  for (auto& b : fresh) all.push_back(&b);
  for (auto& b : others) all.push_back(&b);
  for (const BranchArcs& b : fresh)
    for (size_t i = 0; i < 4; ++i) {
      const SurfaceCurve& a = b.arcs[i];
      const int from = kBranchCorners[size_t(b.branch)][i];
      const std::string name = "paper-maps, Step 3 [B]: the arc from " + std::string(kCornerNames[from]) + " to " + (b.branch < 2 ? branchName(b.branch) : "the hub loop");
      for (auto& e : cuboid.arcs)
        if (crosses(pant, a, e.curve, {a.points.front()}))
          return name + " crosses the cuboid edge " + kCornerNames[e.from] + "-" + kCornerNames[e.to];
      for (const BranchArcs* o : all)
        for (size_t j = 0; j < 4; ++j)  // the legs' and the hub's arcs from one corner (c0-c3) meet there
          if ((o != &b || j != i) && crosses(pant, a, o->arcs[j], kBranchCorners[size_t(o->branch)][j] == from ? std::vector<SurfacePoint>{a.points.front()} : std::vector<SurfacePoint>{}))
            return name + " crosses the arc from " + kCornerNames[kBranchCorners[size_t(o->branch)][j]];
    }
  return "";
}

Result<std::array<BranchArcs, 2>> legsIn(const TriMesh& pant, const U3& u3, const std::vector<int>& b1, const std::vector<int>& b2,
                                         const FourCuboid& cuboid, const std::array<std::vector<Vec3>, 2>& recorded) {
  using R = Result<std::array<BranchArcs, 2>>;
  std::array<BranchArcs, 2> out;
  for (int k = 0; k < 2; ++k) {
    auto b = branchArcs(pant, u3, k ? b2 : b1, k, k, cuboid, recorded[size_t(k)], "U_3");  // u of U_3: 0 on B1, 1 on B2
    if (!b) return R::failure(b.error);
    out[size_t(k)] = std::move(b.value);
  }
  if (auto e = crossingError(pant, cuboid, {out[0], out[1]}, {}); !e.empty()) return R::failure(e);
  return R::success(std::move(out));
}

// U_Tk / U_k (fill kept) of a piece of the pant, seen from the pant.
U3 pieceView(const TriMesh& pant, const BranchCylinderMap& p, const UvLocator& loc) {
  return U3{[&pant, &p](const SurfacePoint& q) { return branchSquareImages(pant, p, q); },
            [&pant, &p, &loc](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
              auto seg = loc.inverse_segment(a, b);
              if (!seg) return Result<SurfaceCurve>::failure(seg.error);
              auto c = offFill(p.map, to_original(p.map.cylinder, p.map.map.cut, 0, seg.value));
              if (!c) return c;
              return Result<SurfaceCurve>::success(to_original(pant, p.pieces, p.piece, c.value));
            }};
}

}  // namespace

Result<std::array<BranchArcs, 2>> legBranchArcs(const TriMesh& pant, const HubCylinderMap& u3, const std::vector<int>& b1,
                                                const std::vector<int>& b2, const FourCuboid& cuboid,
                                                const std::array<std::vector<Vec3>, 2>& recorded) {
  const UvLocator loc(u3.map.cut.patches[0].mesh, u3.map.map.uv);
  U3 view{[&](const SurfacePoint& p) { return cylinderSquareImages(u3, p); },
          [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
            auto seg = loc.inverse_segment(a, b);
            if (!seg) return Result<SurfaceCurve>::failure(seg.error);
            return offFill(u3, to_original(u3.cylinder, u3.map.cut, 0, seg.value));  // core points = pant points
          }};
  return legsIn(pant, view, b1, b2, cuboid, recorded);
}

Result<std::array<BranchArcs, 2>> legBranchArcs(const TriMesh& pant, const BranchCylinderMap& p3, const std::vector<int>& b1,
                                                const std::vector<int>& b2, const FourCuboid& cuboid,
                                                const std::array<std::vector<Vec3>, 2>& recorded) {
  const UvLocator loc(p3.map.map.cut.patches[0].mesh, p3.map.map.map.uv);
  return legsIn(pant, pieceView(pant, p3, loc), b1, b2, cuboid, recorded);
}

Result<BranchArcs> hubBranchArcs(const TriMesh& pant, const BranchCylinderMap& p2, const std::vector<int>& hub,
                                 const FourCuboid& cuboid, const std::vector<BranchArcs>& legs, const std::vector<Vec3>& recorded) {
  const UvLocator loc(p2.map.map.cut.patches[0].mesh, p2.map.map.map.uv);
  auto b = branchArcs(pant, pieceView(pant, p2, loc), hub, 0, 2, cuboid, recorded, "U_2");  // u of U_2: 0 on the hub, 1 on B1
  if (!b) return b;
  if (auto e = crossingError(pant, cuboid, {b.value}, legs); !e.empty()) return Result<BranchArcs>::failure(e);
  return b;
}

FourCuboid withBranchArcs(FourCuboid cuboid, const std::vector<BranchArcs>& branches) {
  for (const BranchArcs& b : branches) {
    for (size_t i = 0; i < 4; ++i) {
      cuboid.arcs.push_back({b.arcs[i], kBranchCorners[size_t(b.branch)][i], int(8 + cuboid.branch_nodes.size()), false});
      cuboid.branch_nodes.push_back(b.d[i]);
    }
    cuboid.branch_directions[size_t(b.branch)] = b.directions;
  }
  return cuboid;
}

}  // namespace isoquad
