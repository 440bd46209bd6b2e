// A face (disk region) whose rim carries, besides its 4 feature-graph corners, nodes a
// neighbour placed on its sides (a corner-split face's cut ends: pant_corner_hub.h), as a
// RegionLayout: split by arcs between the nodes of two opposite sides, the i-th of one side
// with the i-th from the end of the other, each the straight segment of the face's square map
// (corners at the square's corners) pulled back. Every instance splits alike (the nodes come
// in the same order). Error when the rim does not hold exactly 4 corners or the side nodes are
// not on two opposite sides in equal numbers.
#include "decompose/constructions.h"

#include <algorithm>

#include "surface/point_location.h"
#include "surface/square_map.h"

namespace isoquad {

namespace {

using OpenMesh::VertexHandle;

class FaceSplit final : public RegionLayout {
 public:
  ConstructionInfo info() const override { return {"face split", "isoquad: corner-grid faces (docs/layout.md)", true}; }
  Result<RegionPieces> layout(const RegionInput& in) const override {
    using R = Result<RegionPieces>;
    const TriMesh& pm = in.patch();
    const std::vector<int>& loop = in.region->loops[0].vertices;
    const auto& found = in.loop_nodes[0];
    const std::string& where = in.name;
    auto isCorner = [&](int node) { return in.corner_nodes.count(node) > 0; };
    // The rim's nodes in loop order, starting at its first corner.
    std::vector<std::pair<size_t, int>> along;  // (loop index, node)
    for (auto [node, v] : found) along.emplace_back(size_t(std::find(loop.begin(), loop.end(), v) - loop.begin()), node);
    std::sort(along.begin(), along.end());
    const auto first = std::find_if(along.begin(), along.end(), [&](const auto& a) { return isCorner(a.second); });
    if (first == along.end())
      return R::failure(where + ": " + std::to_string(found.size()) + " nodes on its rim, none of them a corner: no template splits it");
    std::rotate(along.begin(), first, along.end());
    std::array<int, 4> corners{};
    std::array<std::vector<std::pair<int, int>>, 4> sides;  // per side: (node, patch vertex) in loop order
    int c = -1;
    for (auto [i, node] : along) {
      if (isCorner(node)) {
        if (++c == 4) break;
        corners[size_t(c)] = loop[i];
      } else {
        sides[size_t(c)].emplace_back(node, loop[i]);
      }
    }
    if (c != 3)
      return R::failure(where + ": a face with " + std::to_string(c + 1) + " corners and " + std::to_string(found.size()) +
                        " nodes on its rim: splitting it needs 4 corners");
    const int s0 = sides[0].empty() && sides[2].empty() ? 1 : 0;
    if (sides[size_t(s0)].size() != sides[size_t(s0 + 2)].size() || !sides[size_t(s0 + 1)].empty() || !sides[size_t((s0 + 3) % 4)].empty())
      return R::failure(where + ": its sides carry " + std::to_string(sides[0].size()) + ", " + std::to_string(sides[1].size()) + ", " +
                        std::to_string(sides[2].size()) + ", " + std::to_string(sides[3].size()) +
                        " nodes: a face is split only between two opposite sides with the same number of nodes");
    auto map = map_to_square(pm, corners);
    if (!map) return R::failure(where + ": square map: " + map.error);
    if (!map.value.flipped.empty()) return R::failure(where + ": square map: " + std::to_string(map.value.flipped.size()) + " triangles flip");
    UvLocator loc(pm, map.value.uv);
    const auto& a = sides[size_t(s0)];
    const auto& b = sides[size_t(s0 + 2)];
    RegionPieces out;
    for (size_t i = 0; i < a.size(); ++i) {
      const auto [na, va] = a[i];
      const auto [nb, vb] = b[b.size() - 1 - i];
      auto curve = loc.inverse_segment(map.value.uv[size_t(va)], map.value.uv[size_t(vb)]);
      if (!curve) return R::failure(where + ": the arc from node " + std::to_string(na) + " to node " + std::to_string(nb) + ": " + curve.error);
      curve.value.points.front() = SurfacePoint::at_vertex(VertexHandle(va));
      curve.value.points.back() = SurfacePoint::at_vertex(VertexHandle(vb));
      PieceNode from, to;
      from.existing = na, to.existing = nb;
      const int f = out.node(from), t = out.node(to);
      out.arcs.push_back({std::move(curve.value), f, t, false});
    }
    return R::success(std::move(out));
  }
};

}  // namespace

const RegionLayout& faceSplitLayout() {
  static const FaceSplit c;
  return c;
}

}  // namespace isoquad
