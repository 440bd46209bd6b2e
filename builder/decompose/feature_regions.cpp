// Cutting into regions and classifying them by Euler characteristic and boundary loops.
#include "decompose/feature_regions.h"

#include <unordered_map>

#include "surface/harmonic.h"

namespace isoquad {

namespace {

std::string classify(long euler, size_t loops) {
  // chi = 2 - 2g - b on one connected orientable region.
  long twice_genus = 2 - euler - long(loops);
  if (twice_genus != 0) return "genus-" + std::to_string(twice_genus / 2) + "-loops-" + std::to_string(loops);
  switch (loops) {
    case 0: return "sphere";
    case 1: return "disk";
    case 2: return "annulus";
    case 3: return "pant";
    default: return "loops-" + std::to_string(loops);
  }
}

}  // namespace

Result<FeatureRegions> featureRegions(const TriMesh& mesh, const std::vector<MeshLoop>& loops,
                                      const std::vector<SurfaceCurve>& curves) {
  using R = Result<FeatureRegions>;
  auto cut = cut_along(mesh, curves);
  if (!cut) return R::failure("cutting along the layout curves failed: " + cut.error);
  FeatureRegions out;
  out.cut = std::move(cut.value);
  std::unordered_map<int, int> loop_of_vertex;  // original vertex -> mesh loop
  for (size_t k = 0; k < loops.size(); ++k)
    for (int v : loops[k].vertices) loop_of_vertex[v] = int(k);
  for (size_t p = 0; p < out.cut.patches.size(); ++p) {
    const Patch& P = out.cut.patches[p];
    Region r;
    r.patch = int(p);
    r.euler = long(P.mesh.n_vertices()) - long(P.mesh.n_edges()) + long(P.mesh.n_faces());
    for (auto& vs : boundary_loops(P.mesh)) {
      RegionLoop rl;
      int id = -2;
      for (int v : vs) {
        const SurfacePoint& o = out.cut.refined.vertex_origin[P.vertex_refined[v]];
        auto it = o.is_vertex() ? loop_of_vertex.find(o.index) : loop_of_vertex.end();
        int k = it == loop_of_vertex.end() ? -1 : it->second;
        id = id == -2 ? k : (id == k ? id : -1);
      }
      rl.mesh_loop = id < 0 ? -1 : id;
      rl.vertices = std::move(vs);
      r.loops.push_back(std::move(rl));
    }
    r.kind = classify(r.euler, r.loops.size());
    out.regions.push_back(std::move(r));
  }
  return R::success(std::move(out));
}

std::vector<std::string> describeRegions(const FeatureRegions& r, const std::vector<MeshLoop>& loops) {
  std::vector<std::string> out;
  for (size_t i = 0; i < r.regions.size(); ++i) {
    const Region& g = r.regions[i];
    std::string s = "region " + std::to_string(i) + ": " + g.kind + " (" +
                    std::to_string(r.cut.patches[g.patch].mesh.n_faces()) + " faces), loops:";
    for (const RegionLoop& l : g.loops) {
      if (l.mesh_loop < 0) s += " [cut arcs]";
      else s += std::string(" [") + (loops[l.mesh_loop].sharp ? "sharp " : "boundary ") + std::to_string(l.mesh_loop) + "]";
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace isoquad
