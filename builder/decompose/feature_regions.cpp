// Cutting into regions and classifying them by Euler characteristic and boundary loops.
#include "decompose/feature_regions.h"

#include <algorithm>
#include <unordered_map>

#include "surface/harmonic.h"

namespace isoquad {

Result<FeatureRegions> featureRegions(const TriMesh& mesh, const std::vector<MeshLoop>& loops,
                                      const std::vector<SurfaceCurve>& curves) {
  using R = Result<FeatureRegions>;
  auto cut = cut_along(mesh, curves);
  if (!cut) return R::failure("cutting along the layout curves failed: " + cut.error);
  FeatureRegions out;
  out.cut = std::move(cut.value);
  // Original vertex -> the mesh loops through it (corner loops share their sides: a vertex on
  // a box edge lies on two, a corner on three); a region loop lies along the one loop through
  // all of its vertices.
  std::unordered_map<int, std::vector<int>> loops_of_vertex;
  for (size_t k = 0; k < loops.size(); ++k)
    for (int v : loops[k].vertices) loops_of_vertex[v].push_back(int(k));
  for (size_t p = 0; p < out.cut.patches.size(); ++p) {
    const Patch& P = out.cut.patches[p];
    Region r;
    r.patch = int(p);
    r.euler = long(P.mesh.n_vertices()) - long(P.mesh.n_edges()) + long(P.mesh.n_faces());
    for (auto& vs : boundary_loops(P.mesh)) {
      RegionLoop rl;
      std::vector<int> common;
      bool first = true;
      for (int v : vs) {
        const SurfacePoint& o = out.cut.refined.vertex_origin[P.vertex_refined[v]];
        auto it = o.is_vertex() ? loops_of_vertex.find(o.index) : loops_of_vertex.end();
        if (it == loops_of_vertex.end()) {
          common.clear();
          break;
        }
        if (first) {
          common = it->second, first = false;
          continue;
        }
        std::vector<int> keep;
        for (int k : common)
          if (std::find(it->second.begin(), it->second.end(), k) != it->second.end()) keep.push_back(k);
        common = std::move(keep);
        if (common.empty()) break;
      }
      const int id = common.size() == 1 ? common[0] : -1;
      rl.mesh_loop = id;
      rl.vertices = std::move(vs);
      r.loops.push_back(std::move(rl));
    }
    r.kind = RegionKind::classify(r.euler, r.loops.size());
    out.regions.push_back(std::move(r));
  }
  return R::success(std::move(out));
}

std::vector<std::string> describeRegions(const FeatureRegions& r, const std::vector<MeshLoop>& loops) {
  std::vector<std::string> out;
  for (size_t i = 0; i < r.regions.size(); ++i) {
    const Region& g = r.regions[i];
    std::string s = "region " + std::to_string(i) + ": " + g.kind.name() + " (" +
                    std::to_string(r.cut.patches[g.patch].mesh.n_faces()) + " faces), loops:";
    for (const RegionLoop& l : g.loops) {
      if (l.mesh_loop < 0) s += " [cut arcs]";
      else if (isCornerLoop(loops[l.mesh_loop]))
        s += " [corner loop " + std::to_string(l.mesh_loop) + ": " + std::to_string(loops[l.mesh_loop].corner_points.size()) + " corners]";
      else s += std::string(" [") + (loops[l.mesh_loop].sharp ? "sharp " : "boundary ") + std::to_string(l.mesh_loop) + "]";
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace isoquad
