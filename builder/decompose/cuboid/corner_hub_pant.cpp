// A pant whose hub is a 4-corner loop (a box face's rim; pant_corner_hub.h) as a RegionLayout:
// the corner grid (CornerHubGrid) or the four-cuboid whose hub square's corners are the
// loop's (CornerHubCuboid). The corners' nodes are the feature-graph corners' (shared).
#include "decompose/constructions.h"

#include <algorithm>

#include "decompose/cuboid/pant_corner_hub.h"

namespace isoquad {

namespace {

using OpenMesh::VertexHandle;
using R = Result<RegionPieces>;

struct CornerHubInput {
  std::array<int, 4> corners;          // the hub loop's corners on the pant's mesh, in loop order
  std::vector<int> input;              // the same as input vertices
  std::vector<const RegionLoop*> legs; // the other two loops, by id
};

// Corner k of the loop (matched to the reference's corner k) on the pant's mesh: the square
// map puts it at the same square corner on every instance.
Result<CornerHubInput> cornerHubInput(const RegionInput& in) {
  const Region& g = *in.region;
  const std::vector<int>& cs = in.loop(in.hub).corners;
  CornerHubInput c;
  c.input = cs;
  const RegionLoop* hl = nullptr;
  for (auto& l : g.loops) {
    if (l.mesh_loop == in.hub) hl = &l;
    else c.legs.push_back(&l);
  }
  std::sort(c.legs.begin(), c.legs.end(), [](auto a, auto b) { return a->mesh_loop < b->mesh_loop; });
  std::vector<int> pc(cs.size(), -1);
  for (int v : hl->vertices) {
    const SurfacePoint o = to_original(*in.input, in.regions->cut, g.patch, SurfacePoint::at_vertex(VertexHandle(v)));
    const auto it = o.is_vertex() ? std::find(cs.begin(), cs.end(), o.index) : cs.end();
    if (it != cs.end()) pc[size_t(it - cs.begin())] = v;
  }
  if (pc.size() != 4 || std::count(pc.begin(), pc.end(), -1))
    return Result<CornerHubInput>::failure(
        in.name + ": hub loop " + std::to_string(in.hub) + " has " + std::to_string(cs.size()) + " corners, " +
        std::to_string(std::count_if(pc.begin(), pc.end(), [](int v) { return v >= 0; })) + " of them on the pant's rim; expected 4");
  c.corners = {pc[0], pc[1], pc[2], pc[3]};
  return Result<CornerHubInput>::success(std::move(c));
}

PieceNode cornerNode(int input_vertex) {
  PieceNode n;
  n.corner_vertex = input_vertex;
  return n;
}

class CornerHubGrid final : public RegionLayout {
 public:
  ConstructionInfo info() const override { return {"corner-grid", "isoquad: a pant with a 4-corner hub (docs/layout.md)", true}; }
  R layout(const RegionInput& in) const override {
    auto c = cornerHubInput(in);
    if (!c) return R::failure(c.error);
    auto cg = cornerHubGrid(in.patch(), c.value.corners, c.value.legs[0]->vertices, c.value.legs[1]->vertices);
    if (!cg) return R::failure(in.name + ": " + cg.error);
    RegionPieces out;
    out.pant = PantChoice{in.hub, PantScheme::CornerGrid, {0.25, 0.25}, 0, std::nullopt};
    for (size_t i = 0; i < cg.value.nodes.size(); ++i) {
      if (const int k = cg.value.corner[i]; k >= 0) out.node(cornerNode(c.value.input[size_t(k)]));
      else out.node({cg.value.nodes[i], cg.value.on_rim[i] != 0});
    }
    for (auto& a : cg.value.arcs) out.arcs.push_back({a.curve, a.from, a.to, false});
    return R::success(std::move(out));
  }
};

class CornerHubCuboid final : public RegionLayout {
 public:
  ConstructionInfo info() const override {
    return {"four-cuboid (corner hub)", "Cuboid decomposition templates: the 4-cuboid pant, hub square a face's rim", true};
  }
  R layout(const RegionInput& in) const override {
    auto c = cornerHubInput(in);
    if (!c) return R::failure(c.error);
    auto fc = cornerHubCuboid(in.patch(), c.value.corners, c.value.legs[0]->vertices, c.value.legs[1]->vertices);
    if (!fc) return R::failure(in.name + ": " + fc.error);
    RegionPieces out;
    out.pant = PantChoice{in.hub, PantScheme::FourCuboid, {0.25, 0.25}, 0, std::nullopt};
    const auto& pc = c.value.corners;
    for (int i = 0; i < 8; ++i) {
      if (i < 4) {
        const int v = fc.value.nodes[size_t(i)].index;
        out.node(cornerNode(c.value.input[size_t(std::find(pc.begin(), pc.end(), v) - pc.begin())]));
      } else {
        out.node({fc.value.nodes[size_t(i)], false});
      }
    }
    for (auto& a : fc.value.arcs) out.arcs.push_back({a.curve, a.from, a.to, false});
    return R::success(std::move(out));
  }
};

}  // namespace

const RegionLayout& cornerHubGridLayout() {
  static const CornerHubGrid c;
  return c;
}
const RegionLayout& cornerHubCuboidLayout() {
  static const CornerHubCuboid c;
  return c;
}

}  // namespace isoquad
