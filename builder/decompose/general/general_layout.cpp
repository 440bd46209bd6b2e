// The general construction's run: loop nodes and pieces, each region opened into a disk, the
// midpoint subdivision of the coarse graph (README.md in this folder).
#include "decompose/general/general_layout.h"

#include <algorithm>
#include <cmath>

#include "decompose/feature_regions.h"
#include "decompose/general/cut_straightening.h"
#include "decompose/general/edge_path_arcs.h"
#include "decompose/general/region_cells.h"
#include "decompose/general/region_disk.h"
#include "decompose/loops.h"

namespace isoquad {

Result<LayoutCurves> generalLayout(TriMesh& mesh, const DecomposeOptions& options, const GeneralLayoutOptions& general) {
  using R = Result<LayoutCurves>;
  using namespace general;
  FeatureGraph fg = detectSharpFeatures(mesh, options.features);
  if (auto e = featureRefusal(fg); !e.empty()) return R::failure(e);
  auto loops = meshLoops(mesh, fg);
  if (!loops) return R::failure(loops.error);
  std::vector<SurfaceCurve> sharp;
  for (const MeshLoop& l : loops.value)
    if (l.sharp && !isCornerLoop(l)) sharp.push_back(loopCurve(l));
  for (const FeatureCurve& c : fg.curves)
    if (!c.closed && !c.boundary) sharp.push_back(curve_from_vertices(c.vertices, false));
  auto regions = featureRegions(mesh, loops.value, sharp);
  if (!regions) return R::failure(regions.error);
  const std::vector<std::string> names = describeRegions(regions.value, loops.value);
  for (size_t i = 0; i < regions.value.regions.size(); ++i) {
    const Region& g = regions.value.regions[i];
    if (g.loops.empty())
      return R::failure(names[i] + ": a closed region without loops: the general construction starts from a region's loops (not done for closed smooth surfaces)");
    if (g.kind.is(RegionClass::Genus))
      return R::failure(names[i] + ": the general construction handles regions of genus 0 (a region with handles would first be cut along its handle loops: not done)");
  }

  LayoutSink sink(mesh);
  EdgePathArcs arcs;
  // Loops that bound one annulus region take each other's nodes (placeLoopNodes).
  std::vector<std::vector<int>> partners(loops.value.size());
  for (const Region& g : regions.value.regions)
    if (g.loops.size() == 2 && g.euler == 0 && g.loops[0].mesh_loop >= 0 && g.loops[1].mesh_loop >= 0) {
      partners[size_t(g.loops[0].mesh_loop)].push_back(g.loops[1].mesh_loop);
      partners[size_t(g.loops[1].mesh_loop)].push_back(g.loops[0].mesh_loop);
    }
  placeLoopNodes(mesh, loops.value, fg.corners, partners, general.min_loop_nodes, sink);
  std::vector<std::unique_ptr<RegionDisk>> disks;
  for (size_t i = 0; i < regions.value.regions.size(); ++i) {
    auto d = regionDisk(mesh, regions.value, int(i), loops.value, sink, names[i]);
    if (!d) return R::failure(d.error);
    if (!general.planar_chords) d.value->planar = false;
    for (const auto& p : d.value->cut_paths) arcs.add(p, sink.nodeAt(p.front()), sink.nodeAt(p.back()), false);
    disks.push_back(std::move(d.value));
  }
  loopPieces(mesh, loops.value, general.max_piece_ratio, general.max_piece_turn * M_PI / 180, sink, arcs);
  arcs.subdivide(mesh, sink);
  for (size_t i = 0; i < disks.size(); ++i) {
    auto c = subdivideRegion(*disks[i], arcs, sink, names[i], general.score_patch_corners);
    if (!c) return R::failure(c.error);
  }
  straightenCutPaths(disks, arcs, sink);

  LayoutCurves out = std::move(sink.curves());
  out.regions = names;
  out.feature_notes = fg.notes;
  for (const MeshLoop& l : loops.value) {
    MeshLoop r = l;
    r.vertices.clear();
    out.record.loops.push_back(std::move(r));
  }
  out.record.loop_directions.assign(loops.value.size(), {});
  for (const Region& g : regions.value.regions) out.record.region_kinds.push_back(g.kind);
  std::sort(out.record.region_kinds.begin(), out.record.region_kinds.end(),
            [](const RegionKind& a, const RegionKind& b) { return a.name() < b.name(); });
  out.record.general_regions = names;
  return R::success(std::move(out));
}

}  // namespace isoquad
