// Corner loops (box faces) and the layouts without pants: O-grid or one-patch disk, one-patch
// torus (decompose_builder.h).
#include "decompose/decompose_builder.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "decompose/disk_layout.h"
#include "decompose/torus_layout.h"
#include "surface/point_location.h"
#include "surface/square_map.h"

namespace isoquad::detail {

using OpenMesh::VertexHandle;

// Feature regions with corner loops (templates.h "corner-patch", "corner-nodes"): a disk
// needs templates.disk.corners (4) on its rim, a pant loop none or pant_leg_corners (4), an
// annulus or a loops-n region none (no template places corners there). Returns the error.
std::string Builder::cornerRegions(const FeatureRegions& fr) const {
  bool any = false;
  for (const MeshLoop& l : loops_) any = any || isCornerLoop(l);
  for (size_t i = 0; i < fr.regions.size(); ++i) {
    const Region& g = fr.regions[i];
    const std::string& name = out_.regions[i];
    if (g.kind.is(RegionClass::Disk) && g.loops.size() == 1 && (g.loops[0].mesh_loop < 0 || !isCornerLoop(loops_[size_t(g.loops[0].mesh_loop)])))
      return name + ": a disk with 0 corners on its rim inside a larger surface: no template (a one-patch disk needs " +
             std::to_string(opt_.templates.disk.corners) + " corners; the O-grid is for a whole-mesh disk)";
    if (!any) continue;
    for (const RegionLoop& l : g.loops) {
      if (l.mesh_loop < 0) return name + ": a loop follows no boundary, closed sharp curve or face rim";
      const size_t c = loops_[size_t(l.mesh_loop)].corner_points.size();
      const std::string count = std::to_string(c) + " corners on loop " + std::to_string(l.mesh_loop);
      if (g.kind.is(RegionClass::Disk)) {
        if (c != size_t(opt_.templates.disk.corners))
          return name + ": a disk with " + count + ": the one-patch disk template needs " + std::to_string(opt_.templates.disk.corners);
      } else if (g.kind.is(RegionClass::Pant)) {
        if (c != 0 && c != size_t(opt_.templates.corner_loop.pant_leg_corners))
          return name + ": " + count + ": a pant loop with corners needs " + std::to_string(opt_.templates.corner_loop.pant_leg_corners) +
                 " (the four-cuboid's branch square has 4 nodes)";
      } else if (c != 0) {
        return name + ": " + count + ": no template puts corners on the loops of a region of kind " + g.kind.name();
      }
    }
  }
  return "";
}

// Corner loops (templates.h "corner-nodes"), in loop order: each corner becomes a node (one per
// vertex), each piece of the loop between two corners a sharp arc (a side shared by two faces
// once). Fixed order, so an instance (loops and corners matched) numbers them alike.
void Builder::cornerNodes() {
  for (const MeshLoop& l : loops_) {
    if (!isCornerLoop(l)) continue;
    for (size_t k = 0; k < l.corners.size(); ++k) sideArc(l.vertices, l.corners[k], l.corners[(k + 1) % l.corners.size()], true);
  }
}

// The node at input vertex v (made on first use).
int Builder::cornerNode(int v) {
  auto it = corner_node_.find(v);
  if (it != corner_node_.end()) return it->second;
  return corner_node_[v] = addNode(SurfacePoint::at_vertex(VertexHandle(v)), true);
}

// The arc along closed `loop` from vertex a to the next occurrence of b (after a), between
// their corner nodes; skipped when that piece (either way round) is an arc already.
void Builder::sideArc(const std::vector<int>& loop, int a, int b, bool sharp) {
  const size_t n = loop.size();
  size_t i = size_t(std::find(loop.begin(), loop.end(), a) - loop.begin());
  std::vector<int> side{loop[i]};
  do i = (i + 1) % n, side.push_back(loop[i]);
  while (loop[i] != b);
  std::vector<int> key = side, back(side.rbegin(), side.rend());
  key = std::min(key, back);
  if (!sides_.insert(key).second) return;
  const int from = cornerNode(a), to = cornerNode(b);
  addArc(curve_from_vertices(side, false), from, to, sharp);
}

// Surfaces without pants (issue 7, item 5): a whole mesh that is one smooth disk gets the
// O-grid, a smooth closed torus the one-patch layout. Returns no value when the surface is
// not of such a kind, else the error ("" = done).
std::optional<std::string> Builder::directLayout(const FeatureRegions& regions) {
  if (regions.regions.size() != 1) return std::nullopt;
  const Region& g = regions.regions[0];
  if (loops_.empty() && g.kind == RegionKind{RegionClass::Genus, 1, 0}) return torus();
  if (loops_.size() != 1 || loops_[0].sharp || !g.kind.is(RegionClass::Disk)) return std::nullopt;
  std::optional<DiskFrame> frame;
  if (rec_) {
    if (rec_->disk_frames.size() != 1) return "the reference recorded no O-grid frame for this disk";
    frame = rec_->disk_frames[0];
  }
  if (frame ? !frame->corners.empty() : !corners_.empty()) return cornerPatch(frame);
  if (!corners_.empty())
    return "the rim has " + std::to_string(corners_.size()) + " corners, the reference's disk had none (an O-grid)";
  auto grid = oGridLayout(regions.cut.patches[g.patch].mesh, g.loops[0].vertices, frame);
  if (!grid) return "O-grid: " + grid.error;
  out_.record.disk_frames.push_back(grid.value.frame);
  std::array<int, 4> rim, inner;
  for (int k = 0; k < 4; ++k) rim[k] = addNode(to_original(mesh_, regions.cut, g.patch, grid.value.rim[k]), false);
  for (int k = 0; k < 4; ++k) inner[k] = addNode(to_original(mesh_, regions.cut, g.patch, grid.value.inner[k]), false);
  for (int k = 0; k < 4; ++k) {
    addArc(to_original(mesh_, regions.cut, g.patch, grid.value.sides[k]), inner[k], inner[(k + 1) % 4], false);
    addArc(to_original(mesh_, regions.cut, g.patch, grid.value.spokes[k]), inner[k], rim[k], false);
  }
  return std::string();
}

// A whole-mesh disk with 4 corners on its boundary (and no sharp curve): one patch, the rim
// split at the corners into its 4 sides (boundary arcs), the corners recorded as its frame.
// A disk region inside a surface (bounded by a corner loop) is one patch by cornerNodes alone.
std::string Builder::cornerPatch(const std::optional<DiskFrame>& frame) {
  const std::vector<int>& loop = loops_[0].vertices;
  auto c = rimCorners(mesh_, loop, corners_, frame ? frame->corners : std::vector<Vec3>{});
  if (!c) return "one-patch disk: " + c.error;
  DiskFrame f;
  for (int k = 0; k < 4; ++k) {
    cornerNode(c.value[k]);
    f.corners.push_back(mesh_.point(VertexHandle(c.value[k])));
  }
  out_.record.disk_frames.push_back(f);
  for (int k = 0; k < 4; ++k) sideArc(loop, c.value[k], c.value[(k + 1) % 4], false);
  return "";
}

// The torus is the whole mesh (no loop was cut): its layout is computed on the input itself.
std::string Builder::torus() {
  std::optional<TorusFrame> frame;
  if (rec_) {
    if (rec_->torus_frames.size() != 1) return "the reference recorded no torus frame";
    frame = rec_->torus_frames[0];
  }
  auto t = torusLayout(mesh_, frame);
  if (!t) return "torus layout: " + t.error;
  out_.record.torus_frames.push_back(t.value.frame);
  const int base = addNode(t.value.base, false);
  addArc(t.value.meridian, base, base, false);
  addArc(t.value.longitude, base, base, false);
  return "";
}

// A face (disk region) whose rim carries, besides its 4 feature-graph corners, nodes a
// neighbour placed on its sides (a corner-split face's cut ends: pant_corner_hub.h): split by
// arcs between the nodes of two opposite sides, the i-th of one side with the i-th from the
// end of the other, each the straight segment of the face's square map (corners at the square's
// corners) pulled back. Every instance splits alike (the nodes come in the same order). Error
// when the rim does not hold exactly 4 corners or the side nodes are not on two opposite sides
// in equal numbers.
std::string Builder::splitCornerPatch(const CutMesh& cut, int patch, const std::vector<int>& loop,
                                      const std::vector<std::pair<int, int>>& found, const std::string& where) {
  const TriMesh& pm = cut.patches[size_t(patch)].mesh;
  auto isCorner = [&](int node) {
    return std::any_of(corner_node_.begin(), corner_node_.end(), [&](const auto& c) { return c.second == node; });
  };
  // The rim's nodes in loop order, starting at its first corner.
  std::vector<std::pair<size_t, int>> along;  // (loop index, node)
  for (auto [node, v] : found) along.emplace_back(size_t(std::find(loop.begin(), loop.end(), v) - loop.begin()), node);
  std::sort(along.begin(), along.end());
  const auto first = std::find_if(along.begin(), along.end(), [&](const auto& a) { return isCorner(a.second); });
  if (first == along.end()) return where + ": " + std::to_string(found.size()) + " nodes on its rim, none of them a corner: no template splits it";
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
    return where + ": a face with " + std::to_string(c + 1) + " corners and " + std::to_string(found.size()) +
           " nodes on its rim: splitting it needs 4 corners";
  const int s0 = sides[0].empty() && sides[2].empty() ? 1 : 0;
  if (sides[size_t(s0)].size() != sides[size_t(s0 + 2)].size() || !sides[size_t(s0 + 1)].empty() || !sides[size_t((s0 + 3) % 4)].empty())
    return where + ": its sides carry " + std::to_string(sides[0].size()) + ", " + std::to_string(sides[1].size()) + ", " +
           std::to_string(sides[2].size()) + ", " + std::to_string(sides[3].size()) +
           " nodes: a face is split only between two opposite sides with the same number of nodes";
  auto map = map_to_square(pm, corners);
  if (!map) return where + ": square map: " + map.error;
  if (!map.value.flipped.empty()) return where + ": square map: " + std::to_string(map.value.flipped.size()) + " triangles flip";
  UvLocator loc(pm, map.value.uv);
  const auto& a = sides[size_t(s0)];
  const auto& b = sides[size_t(s0 + 2)];
  for (size_t i = 0; i < a.size(); ++i) {
    const auto [na, va] = a[i];
    const auto [nb, vb] = b[b.size() - 1 - i];
    auto curve = loc.inverse_segment(map.value.uv[size_t(va)], map.value.uv[size_t(vb)]);
    if (!curve) return where + ": the arc from node " + std::to_string(na) + " to node " + std::to_string(nb) + ": " + curve.error;
    curve.value.points.front() = SurfacePoint::at_vertex(VertexHandle(va));
    curve.value.points.back() = SurfacePoint::at_vertex(VertexHandle(vb));
    addArc(to_original(mesh_, cut, patch, curve.value), na, nb, false);
  }
  return "";
}

}  // namespace isoquad::detail
