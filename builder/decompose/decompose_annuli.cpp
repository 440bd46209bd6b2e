// The annuli of a decomposition, in waves (the paper's corner transfer, "Feature-aware cuboid
// decomposition"): each annulus by the AnnulusArcs construction, each face whose rim carries
// a neighbour's nodes by FaceSplit (region_layout.h; decompose_builder.h).
#include "decompose/decompose_builder.h"

#include <algorithm>
#include <limits>

namespace isoquad::detail {

using OpenMesh::VertexHandle;

// The nodes on `loop` of patch mesh m, as (node, loop vertex), by node id: per node the loop
// vertex nearest to it within tol_ (a node a hair off a mesh vertex is a loop vertex of its own
// beside that one: the cut snaps at 1e-9 only).
std::vector<std::pair<int, int>> Builder::nodesOnLoop(const TriMesh& m, const std::vector<int>& loop) const {
  std::map<int, std::pair<double, int>> nearest;  // node -> (distance, loop vertex)
  for (int v : loop)
    for (size_t n = 0; n < out_.nodes.size(); ++n)
      if (double d = (m.point(VertexHandle(v)) - position(mesh_, out_.nodes[n])).norm(); d <= tol_) {
        auto it = nearest.find(int(n));
        if (it == nearest.end() || d < it->second.first) nearest[int(n)] = {d, v};
      }
  std::vector<std::pair<int, int>> out;
  for (auto& [node, dv] : nearest) out.emplace_back(node, dv.second);
  return out;
}

// Annuli after the pants (AnnulusArcs), in waves. Each wave cuts the mesh along everything so
// far, so nodes a processed neighbour placed on a loop are loop points of the next wave's
// annuli and are respected (arcs between the nodes of both loops, equal counts or a named
// error). Within a wave an annulus that shares a mesh loop with one processed earlier in the
// wave waits for the next (its view of that loop's nodes is stale). Order: by the ids of the
// nodes on its loops, deterministic. A face (disk region) whose rim carries more nodes than its
// 4 corners (a corner-grid face's lines reach it) is split in the same waves (FaceSplit).
Status Builder::annuli() {
  for (;;) {
    std::vector<SurfaceCurve> curves = out_.closed_sharp;
    for (auto& a : out_.arcs) curves.push_back(a.curve);
    auto regions = featureRegions(mesh_, loops_, curves);
    if (!regions) return Status::failure(regions.error);
    auto more = annuliWave(regions.value);
    if (!more) return Status::failure(more.error);
    if (!more.value) return Status::success({});
  }
}

// One wave of annuli(): true when some annulus or face was processed, false when none is left
// (or an error: an annulus with no rule for its nodes).
Result<bool> Builder::annuliWave(const FeatureRegions& fr) {
  using R = Result<bool>;
  struct Job { std::vector<int> key; int region; std::array<std::vector<std::pair<int, int>>, 2> found; };
  std::vector<Job> jobs;
  std::string waiting;  // the first annulus with no node on either loop, no rule for it yet
  bool split = false;   // a corner patch was split
  for (size_t i = 0; i < fr.regions.size(); ++i) {
    const Region& g = fr.regions[i];
    const Patch& P = fr.cut.patches[g.patch];
    if (g.kind.is(RegionClass::Disk)) {  // a finished patch (four-cuboid pant; the embedding checks its corners), or a face to split
      if (g.loops.size() != 1) continue;
      auto found = nodesOnLoop(P.mesh, g.loops[0].vertices);
      if (found.size() <= 4) continue;
      RegionInput in = inputFor(fr, g, "disk region " + std::to_string(i), 0);
      in.loop_nodes = {std::move(found)};
      in.corner_nodes = cornerNodeIds();
      if (auto r = apply(Construction::FaceSplit, in); !r) return R::failure(r.error);
      split = true;
      continue;
    }
    if (!g.kind.is(RegionClass::Annulus))
      return R::failure("after the pant rings, region " + std::to_string(i) + " (" + std::to_string(P.mesh.n_faces()) +
                        " faces) is a " + g.kind.name() + ", expected an annulus");
    Job job{{}, int(i), {}};
    for (size_t l = 0; l < 2; ++l) {
      job.found[l] = nodesOnLoop(P.mesh, g.loops[l].vertices);
      for (auto& s : job.found[l]) job.key.push_back(s.first);
    }
    if (job.key.empty()) {
      auto boundary = [&](const RegionLoop& l) { return l.mesh_loop >= 0 && !loops_[size_t(l.mesh_loop)].sharp; };
      if (!boundary(g.loops[0]) || !boundary(g.loops[1])) {
        if (waiting.empty())
          waiting = "annulus region " + std::to_string(i) + " (" + std::to_string(P.mesh.n_faces()) +
                    " faces) has no node on either loop and is not bounded by two boundary loops: no rule places its nodes";
        continue;
      }
      job.key = {std::numeric_limits<int>::max(), std::min(g.loops[0].mesh_loop, g.loops[1].mesh_loop)};  // after the others
    } else {
      std::sort(job.key.begin(), job.key.end());
    }
    jobs.push_back(std::move(job));
  }
  if (jobs.empty()) {
    if (split) return R::success(true);
    if (!waiting.empty()) return R::failure(waiting);
    return R::success(false);
  }
  std::sort(jobs.begin(), jobs.end(), [](const Job& a, const Job& b) { return a.key < b.key; });
  std::vector<char> touched(loops_.size(), 0);
  for (const Job& job : jobs) {
    const Region& g = fr.regions[job.region];
    const std::string where = "annulus region " + std::to_string(job.region) + " (" + loopName(g.loops[0].mesh_loop) +
                              " and " + loopName(g.loops[1].mesh_loop) + ")";
    bool stale = false;
    for (const RegionLoop& l : g.loops) stale = stale || (l.mesh_loop >= 0 && touched[size_t(l.mesh_loop)]);
    if (stale) continue;
    for (const RegionLoop& l : g.loops)
      if (l.mesh_loop >= 0) touched[size_t(l.mesh_loop)] = 1;
    RegionInput in = inputFor(fr, g, where, 0);
    in.loop_nodes = {job.found[0], job.found[1]};
    in.corner_nodes = cornerNodeIds();
    if (auto r = apply(Construction::AnnulusArcs, in); !r) return R::failure(r.error);
  }
  return R::success(true);
}

}  // namespace isoquad::detail
