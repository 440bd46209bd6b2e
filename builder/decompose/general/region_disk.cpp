#include "decompose/general/region_disk.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <set>

#include "surface/harmonic.h"
#include "surface/square_map.h"

namespace isoquad::general {

namespace {

using OpenMesh::VertexHandle;

// The input vertex of vertex v of region patch `patch`, -1 when it is not an input vertex.
int patchInputVertex(const FeatureRegions& r, int patch, int v) {
  const SurfacePoint& o = r.cut.refined.vertex_origin[size_t(r.cut.patches[size_t(patch)].vertex_refined[size_t(v)])];
  return o.is_vertex() ? o.index : -1;
}

// The shortest edge path (patch vertices) from a node of a joined loop to a node of another
// loop whose inner vertices are interior and on no earlier path; empty when there is none.
std::vector<int> shortestCut(const TriMesh& m, const std::vector<char>& source, const std::vector<char>& target,
                             const std::vector<char>& blocked) {
  const size_t n = m.n_vertices();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int> prev(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  for (size_t v = 0; v < n; ++v)
    if (source[v]) dist[v] = 0, q.push({0.0, int(v)});
  int reached = -1;
  while (!q.empty()) {
    auto [d, u] = q.top();
    q.pop();
    if (d > dist[size_t(u)]) continue;
    if (target[size_t(u)]) {
      reached = u;
      break;
    }
    if (!source[size_t(u)] && (m.is_boundary(VertexHandle(u)) || blocked[size_t(u)])) continue;
    for (auto h : m.voh_range(VertexHandle(u))) {
      if (m.is_boundary(m.edge_handle(h))) continue;
      const int w = m.to_vertex_handle(h).idx();
      if (source[size_t(w)]) continue;
      if (!target[size_t(w)] && (m.is_boundary(VertexHandle(w)) || blocked[size_t(w)])) continue;
      const double nd = d + (m.point(VertexHandle(w)) - m.point(VertexHandle(u))).norm();
      if (nd < dist[size_t(w)]) dist[size_t(w)] = nd, prev[size_t(w)] = u, q.push({nd, w});
    }
  }
  std::vector<int> path;
  for (int v = reached; v >= 0; v = prev[size_t(v)]) path.push_back(v);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace

SurfacePoint RegionDisk::toInput(const SurfacePoint& p) const {
  const Region& g = regions->regions[size_t(region)];
  const TriMesh& rm = regions->cut.patches[size_t(g.patch)].mesh;
  return to_original(*input, regions->cut, g.patch, to_original(rm, cut, 0, p));
}

SurfaceCurve RegionDisk::toInput(const SurfaceCurve& c) const {
  const Region& g = regions->regions[size_t(region)];
  const TriMesh& rm = regions->cut.patches[size_t(g.patch)].mesh;
  return to_original(*input, regions->cut, g.patch, to_original(rm, cut, 0, c));
}

Result<std::unique_ptr<RegionDisk>> regionDisk(const TriMesh& input, const FeatureRegions& regions, int region,
                                               const std::vector<MeshLoop>& loops, LayoutSink& nodes, const std::string& where) {
  using R = Result<std::unique_ptr<RegionDisk>>;
  auto out = std::make_unique<RegionDisk>();
  out->input = &input, out->regions = &regions, out->region = region;
  const Region& g = regions.regions[size_t(region)];
  const TriMesh& rm = regions.cut.patches[size_t(g.patch)].mesh;
  const size_t n = rm.n_vertices();
  // Loops joined into a tree, the longest first; each path from the joined loops' nodes to the
  // nearest node of a loop not yet joined.
  std::vector<double> length(g.loops.size(), 0.0);
  for (size_t k = 0; k < g.loops.size(); ++k) {
    const auto& L = g.loops[k].vertices;
    for (size_t i = 0; i < L.size(); ++i)
      length[k] += (rm.point(VertexHandle(L[i])) - rm.point(VertexHandle(L[(i + 1) % L.size()]))).norm();
  }
  std::vector<char> joined(g.loops.size(), 0), blocked(n, 0);
  joined[size_t(std::max_element(length.begin(), length.end()) - length.begin())] = 1;
  std::vector<int> loop_of(n, -1);
  for (size_t k = 0; k < g.loops.size(); ++k)
    for (int v : g.loops[k].vertices) loop_of[size_t(v)] = int(k);
  std::vector<SurfaceCurve> curves;
  for (size_t step = 1; step < g.loops.size(); ++step) {
    std::vector<int> path;
    for (bool any : {false, true}) {
      std::vector<char> source(n, 0), target(n, 0);
      for (size_t v = 0; v < n; ++v) {
        if (loop_of[v] < 0) continue;
        const int iv = patchInputVertex(regions, g.patch, int(v));
        if (iv < 0 || (!any && nodes.nodeAt(iv) < 0)) continue;
        (joined[size_t(loop_of[v])] ? source : target)[v] = 1;
      }
      path = shortestCut(rm, source, target, blocked);
      if (path.size() >= 2) break;
    }
    if (path.size() < 2)
      return R::failure(where + ": no path through its interior joins its loops (the general construction cuts a region with several loops into a disk)");
    for (int end : {path.front(), path.back()}) {
      const int iv = patchInputVertex(regions, g.patch, end);
      const int ml = g.loops[size_t(loop_of[size_t(end)])].mesh_loop;
      if (iv >= 0) nodes.vertexNode(iv, ml >= 0 && loops[size_t(ml)].sharp);
    }
    for (size_t i = 1; i + 1 < path.size(); ++i) blocked[size_t(path[i])] = 1;
    joined[size_t(loop_of[size_t(path.back())])] = 1;
    std::vector<int> in_input;
    for (int v : path) in_input.push_back(patchInputVertex(regions, g.patch, v));
    if (std::find(in_input.begin(), in_input.end(), -1) != in_input.end())
      return R::failure(where + ": a cut path runs through a point that is not an input vertex");
    out->cut_paths.push_back(std::move(in_input));
    curves.push_back(curve_from_vertices(path, false));
  }
  auto cut = cut_along(rm, curves);
  if (!cut) return R::failure(where + ": opening it into a disk: " + cut.error);
  out->cut = std::move(cut.value);
  if (out->cut.patches.size() != 1) return R::failure(where + ": its cut paths split it into " + std::to_string(out->cut.patches.size()) + " pieces");
  const TriMesh& disk = out->disk();
  if (auto d = check_disk(disk); !d)
    return R::failure(where + ": cut along " + std::to_string(curves.size()) + " paths it is not a disk (" + d.error +
                      "; the general construction handles regions of genus 0)");
  for (size_t v = 0; v < disk.n_vertices(); ++v) {
    const SurfacePoint& o = out->cut.refined.vertex_origin[size_t(out->cut.patches[0].vertex_refined[v])];
    out->input_vertex.push_back(o.is_vertex() ? patchInputVertex(regions, g.patch, o.index) : -1);
  }
  out->boundary = boundary_loops(disk).front();
  std::reverse(out->boundary.begin(), out->boundary.end());  // boundary halfedges run clockwise
  // Sides of the disk's boundary: broken at every copy of a cut path's end (loop traversals and
  // cut sides alternate), or none for a region with one loop.
  std::set<int> ends;
  for (const auto& p : out->cut_paths) ends.insert(p.front()), ends.insert(p.back());
  std::vector<int> breaks;
  for (int v : out->boundary)
    if (ends.count(out->input_vertex[size_t(v)])) breaks.push_back(v);
  if (breaks.empty()) breaks.push_back(out->boundary.front());
  auto map = map_to_circle_sides(disk, breaks);
  if (!map) return R::failure(where + ": mapping its disk onto the circle: " + map.error);
  if (!map.value.flipped.empty())
    return R::failure(where + ": " + std::to_string(map.value.flipped.size()) + " triangles flip in its disk map");
  out->uv = map.value.uv;
  out->locator = std::make_unique<UvLocator>(disk, out->uv);
  Vec3 mean(0, 0, 0);
  for (auto f : disk.faces()) {
    auto c = face_corners(disk, f);
    mean += (disk.point(c[1]) - disk.point(c[0])) % (disk.point(c[2]) - disk.point(c[0]));
  }
  if (mean.norm() > 0) {
    mean.normalize();
    out->planar = true;
    for (auto f : disk.faces()) out->planar = out->planar && (disk.calc_face_normal(f) | mean) > std::cos(0.5 * M_PI / 180);
  }
  if (out->planar) {
    const Vec3 e1 = (std::abs(mean[0]) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0)) % mean, u = e1.normalized(), w = mean % u;
    out->plane_u = u, out->plane_w = w;
    for (auto v : disk.vertices()) out->plane_uv.emplace_back(disk.point(v) | u, disk.point(v) | w);
    out->plane_locator = std::make_unique<UvLocator>(disk, out->plane_uv);
  }
  return R::success(std::move(out));
}

}  // namespace isoquad::general
