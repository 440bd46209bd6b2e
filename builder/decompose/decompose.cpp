// Regions -> templates -> nodes and arcs, on the reference (choosing) or an instance (replaying):
// the builder's run, its loops-n and genus-g regions, nodes and arcs (decompose_builder.h).
#include "decompose/decompose_builder.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "decompose/genus_cut.h"
#include "decompose/handle_sides.h"
#include "decompose/loops_sectors.h"
#include "decompose/pants_decomposition.h"
#include "decompose/pants_relax.h"

namespace isoquad::detail {

using OpenMesh::VertexHandle;

Result<LayoutCurves> Builder::run() {
  using R = Result<LayoutCurves>;
  FeatureGraph fg = detectSharpFeatures(mesh_, opt_.features);
  if (auto e = featureRefusal(fg); !e.empty()) return R::failure(e);
  out_.feature_notes = fg.notes;
  corners_ = fg.corners;
  for (const FeatureCurve& c : fg.curves)
    if (!c.closed && !c.boundary) open_sharp_.push_back(curve_from_vertices(c.vertices, false));
  auto loops = meshLoops(mesh_, fg);
  if (!loops) return R::failure(loops.error);
  loops_ = std::move(loops.value);
  if (rec_) {
    auto m = matchLoops(std::move(loops_), rec_->loops);
    if (!m) return R::failure(m.error);
    loops_ = std::move(m.value);
  }
  for (auto& l : loops_) {
    MeshLoop r = l;
    r.vertices.clear();
    out_.record.loops.push_back(std::move(r));
  }
  // One list per loop even when no template places loop-rule nodes (direct layouts return early).
  out_.record.loop_directions.assign(loops_.size(), {});
  // Cut along every sharp curve once: the closed ones and the open ones (corner loops share them).
  std::vector<SurfaceCurve> sharp;
  for (auto& l : loops_)
    if (l.sharp && !isCornerLoop(l)) sharp.push_back(loopCurve(l));
  sharp.insert(sharp.end(), open_sharp_.begin(), open_sharp_.end());
  auto regions = featureRegions(mesh_, loops_, sharp);
  if (!regions) return R::failure(regions.error);
  out_.regions = describeRegions(regions.value, loops_);
  for (auto& g : regions.value.regions) out_.record.region_kinds.push_back(g.kind);
  std::sort(out_.record.region_kinds.begin(), out_.record.region_kinds.end());
  if (rec_ && out_.record.region_kinds != rec_->region_kinds)
    return R::failure("feature regions differ from the reference's (" + join(out_.record.region_kinds) +
                      " vs " + join(rec_->region_kinds) + ")");
  if (auto direct = directLayout(regions.value)) {
    if (!direct->empty()) return R::failure(out_.regions[0] + ": " + *direct);
    if (auto e = unusedFeaturePoint(); !e.empty()) return R::failure(e);
    return R::success(std::move(out_));
  }
  if (auto e = cornerRegions(regions.value); !e.empty()) return R::failure(e);
  for (size_t i = 0; i < regions.value.regions.size(); ++i) {
    const std::string& k = regions.value.regions[i].kind;
    if (k != "pant" && k != "annulus" && k != "disk" && k.rfind("loops-", 0) != 0 && k.rfind("genus-", 0) != 0)
      return R::failure(out_.regions[i] + ": no template for a " + k + " region in this build (known: pant, annulus, loops-n, genus-g-loops-n, disk with 4 corners)");
  }
  cornerNodes();
  if (auto e = cutIntoPants(regions.value); !e.empty()) return R::failure(e);
  // The pants of the loops-n regions are regions of the mesh cut along the sharp curves and
  // the decompositions' cycles; the other regions are the same as before.
  FeatureRegions pant_regions;
  if (!cycles_.empty()) {
    std::vector<SurfaceCurve> curves = sharp;
    curves.insert(curves.end(), cycles_.begin(), cycles_.end());
    auto r = featureRegions(mesh_, loops_, curves);
    if (!r) return R::failure("cutting along the pants cycles: " + r.error);
    pant_regions = std::move(r.value);
    if (auto e = nameCycleLoops(pant_regions); !e.empty()) return R::failure(e);
  } else {
    pant_regions = std::move(regions.value);
  }
  std::vector<char> hub_used(loops_.size(), 0);
  if (auto e = pants(pant_regions, hub_used); !e.empty()) return R::failure(e);
  if (auto e = unusedFeaturePoint(); !e.empty()) return R::failure(e);
  for (size_t k = 0; k < loops_.size(); ++k)  // corner loops are in the layout as their sides
    if (loops_[k].sharp && !isCornerLoop(loops_[k]) && !hub_used[k]) out_.closed_sharp.push_back(loopCurve(loops_[k]));
  if (auto e = annuli(); !e.empty()) return R::failure(e);
  return R::success(std::move(out_));
}

// The regions whose kind starts with `prefix`, as (sorted loop ids, region index), in that order.
std::vector<std::pair<std::vector<int>, int>> Builder::regionsByLoops(const FeatureRegions& regions, const std::string& prefix) {
  std::vector<std::pair<std::vector<int>, int>> order;
  for (size_t i = 0; i < regions.regions.size(); ++i) {
    if (regions.regions[i].kind.rfind(prefix, 0) != 0) continue;
    std::vector<int> ids;
    for (auto& l : regions.regions[i].loops) ids.push_back(l.mesh_loop);
    std::sort(ids.begin(), ids.end());
    order.emplace_back(ids, int(i));
  }
  std::sort(order.begin(), order.end());
  return order;
}

// Each loops-n region (in the order of its sorted loop ids) takes the loops-n template: sectors
// (sectorRegion) or pants. Pants: cut into pants (choosing on the reference, replaying the
// record on an instance); the cycles, mapped onto the input, become loops L, L+1, ...
// (cycles_), used only to cut the pants out: the layout's arcs cross them (the annuli between
// the junction squares of two neighbouring pants). Then the genus-g regions, the same way
// after their handle loops (genusRegions).
std::string Builder::cutIntoPants(const FeatureRegions& regions) {
  const auto order = regionsByLoops(regions, "loops-");
  if (rec_ && order.size() != rec_->region_schemes.size())
    return std::to_string(order.size()) + " loops-n regions, the layout records the schemes of " +
           std::to_string(rec_->region_schemes.size()) + (rec_->region_schemes.empty() ? " (layout written before loops-n regions had a template: rerun 'isoquad layout')" : "");
  size_t sectors_used = 0, pants_used = 0;
  for (size_t k = 0; k < order.size(); ++k) {
    const Region& g = regions.regions[size_t(order[k].second)];
    const TriMesh& rm = regions.cut.patches[size_t(g.patch)].mesh;
    std::string& where = out_.regions[size_t(order[k].second)];
    std::string scheme = rec_ ? rec_->region_schemes[k] : opt_.templates.loops.scheme;
    if (scheme == "sectors") {
      const SectorsRecord* sr = rec_ ? &rec_->region_sectors[sectors_used++] : nullptr;
      const std::string e = sectorRegion(regions, g, where, sr);
      if (e.empty()) {
        out_.record.region_schemes.push_back(scheme);
        continue;
      }
      if (rec_ || opt_.templates.loops.fallback.empty()) return e;
      where += " (sectors do not apply: " + e + "; pants instead)";
      scheme = opt_.templates.loops.fallback;
    }
    if (rec_ && pants_used >= rec_->region_pants.size()) return where + ": the layout records no pants decomposition for it";
    auto pd = rec_ ? replayPants(rm, rec_->region_pants[pants_used++], where) : decomposePants(rm, opt_.pants_criterion);
    if (!pd) return where + ": pants decomposition: " + pd.error;
    auto relaxed = relaxPantsCycles(rm, pd.value);
    if (!relaxed) return where + ": pants cycles off the holes: " + relaxed.error;
    for (const SurfaceCurve& c : relaxed.value.cycles) addCycle(to_original(mesh_, regions.cut, g.patch, c), false);
    out_.record.region_pants.push_back(pd.value.record);
    out_.record.region_schemes.push_back("pants");
  }
  return genusRegions(regions);
}

// A loops-n region split into sectors (loops_sectors.h): the reference takes the longest loop
// as the outer one and the next longest as the inner one, the others are the holes; an
// instance takes the recorded loops and must meet its holes in the recorded order. The
// radials' ends are nodes, the radials arcs; each sector is left to the annulus waves as an
// annulus round its hole. Returns the error.
std::string Builder::sectorRegion(const FeatureRegions& regions, const Region& g, const std::string& where, const SectorsRecord* rec) {
  std::vector<int> ids;
  for (const RegionLoop& l : g.loops) {
    if (l.mesh_loop < 0 || size_t(l.mesh_loop) >= loops_.size()) return where + ": a loop follows no boundary or closed sharp curve";
    if (isCornerLoop(loops_[size_t(l.mesh_loop)])) return where + ": a loop has corners (no sector template for that)";
    ids.push_back(l.mesh_loop);
  }
  SectorsRecord r;
  if (rec) {
    r = *rec;
  } else {
    std::vector<int> by_length = ids;
    std::sort(by_length.begin(), by_length.end(), [&](int a, int b) { return loops_[size_t(a)].length > loops_[size_t(b)].length; });
    r.outer = by_length[0], r.inner = by_length[1];
  }
  auto loop = [&](int id) -> const std::vector<int>* {
    for (const RegionLoop& l : g.loops)
      if (l.mesh_loop == id) return &l.vertices;
    return nullptr;
  };
  if (!loop(r.inner) || !loop(r.outer))
    return where + ": not bounded by the reference's inner and outer loops " + std::to_string(r.inner) + ", " + std::to_string(r.outer);
  std::vector<int> hole_ids;
  std::vector<std::vector<int>> holes;
  std::sort(ids.begin(), ids.end());
  for (int id : ids)
    if (id != r.inner && id != r.outer) hole_ids.push_back(id), holes.push_back(*loop(id));
  const TriMesh& rm = regions.cut.patches[size_t(g.patch)].mesh;
  auto s = sectorRadials(rm, *loop(r.inner), *loop(r.outer), holes, where + ", sectors round " + loopName(r.inner));
  if (!s) return s.error;
  std::vector<int> order;
  for (int h : s.value.hole_order) order.push_back(hole_ids[size_t(h)]);
  if (rec && order != rec->holes)
    return where + ": its holes lie round " + loopName(r.inner) + " in another order than on the reference";
  r.holes = order;
  for (size_t k = 0; k < s.value.radials.size(); ++k) {
    const int a = addNode(to_original(mesh_, regions.cut, g.patch, s.value.inner[k]), isSharp(r.inner));
    const int b = addNode(to_original(mesh_, regions.cut, g.patch, s.value.outer[k]), isSharp(r.outer));
    addArc(to_original(mesh_, regions.cut, g.patch, s.value.radials[k]), a, b, false);
  }
  out_.record.region_sectors.push_back(std::move(r));
  return "";
}

// A closed curve on the input becomes loop L + cycles_.size().
void Builder::addCycle(SurfaceCurve on_input, bool handle) {
  on_input.closed = true;
  std::vector<Vec3> pts;
  for (auto& p : on_input.points) pts.push_back(position(mesh_, p));
  auto [centroid, length] = closedPolylineShape(pts);
  cycle_centroids_.push_back(centroid), cycle_lengths_.push_back(length);
  cycle_areas_.push_back(vectorArea(pts));
  cycle_handle_.push_back(handle);
  cycles_.push_back(std::move(on_input));
}

// Each genus-g region (g >= 1; in the order of its sorted loop ids) is cut along its g handle
// loops, then the genus-0 remainder into pants (genus_cut.h); both kinds of curve become
// cycles on the input, each handle loop once (its two sides get two ids: nameCycleLoops).
std::string Builder::genusRegions(const FeatureRegions& regions) {
  const auto order = regionsByLoops(regions, "genus-");
  if (rec_ && order.size() != rec_->region_handles.size())
    return std::to_string(order.size()) + " genus-g regions, the layout records handle loops of " +
           std::to_string(rec_->region_handles.size()) +
           (rec_->region_handles.empty() ? " (layout written before genus-g regions were cut along handle loops: rerun 'isoquad layout')" : "");
  for (size_t k = 0; k < order.size(); ++k) {
    const Region& g = regions.regions[size_t(order[k].second)];
    auto r = cutGenusRegion(regions.cut.patches[size_t(g.patch)].mesh, g.loops, rec_ ? &rec_->region_handles[k] : nullptr, opt_.pants_criterion);
    if (!r) return out_.regions[size_t(order[k].second)] + ": " + r.error;
    for (auto& c : r.value.handles) addCycle(to_original(mesh_, regions.cut, g.patch, c), true);
    for (auto& c : r.value.cycles) addCycle(to_original(mesh_, regions.cut, g.patch, c), false);
    out_.record.region_handles.push_back(std::move(r.value.record));
  }
  return "";
}

// Region loops along a cycle (mesh_loop -1 after featureRegions) get the cycle's loop id,
// the cycle nearest by centroid and length (matchByCentroidAndLength's measure). A region may
// lie on both sides of a handle loop: the side right of it gets id L + C + k (handle_sides.h).
std::string Builder::nameCycleLoops(FeatureRegions& r) const {
  const size_t C = cycles_.size();
  for (size_t i = 0; i < r.regions.size(); ++i) {
    Region& g = r.regions[i];
    const TriMesh& pm = r.cut.patches[size_t(g.patch)].mesh;
    const std::string which = "region " + std::to_string(i) + " of the mesh cut into pants: ";
    std::vector<int> used;
    for (auto& l : g.loops) {
      if (l.mesh_loop >= 0) continue;
      auto [centroid, length] = loopShape(pm, l.vertices);
      if (C == 0) return which + "a loop along no cycle";
      size_t best = 0;
      double bd = std::numeric_limits<double>::infinity();
      for (size_t k = 0; k < C; ++k)
        if (double d = (cycle_centroids_[k] - centroid).norm() + std::abs(cycle_lengths_[k] - length) / (2 * M_PI); d < bd)
          bd = d, best = k;
      int id = int(loops_.size() + best);
      if (cycle_handle_[best]) {
        auto side = sideOfCurve(pm, l.vertices, cycle_areas_[best]);
        if (!side) return which + "its loop along handle loop " + std::to_string(id) + ": " + side.error;
        if (side.value == 1) id += int(C);
      }
      if (std::find(used.begin(), used.end(), id) != used.end())
        return which + "two of its loops follow cycle " + std::to_string(best) + (cycle_handle_[best] ? " on the same side" : "");
      used.push_back(id);
      l.mesh_loop = id;
    }
  }
  return "";
}

std::string Builder::join(const std::vector<std::string>& v) {
  std::string s;
  for (auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

int Builder::addNode(const SurfacePoint& p, bool sharp) {
  // Snapped to an edge or vertex within 1e-4 (barycentric): a node a hair off an edge, mapped
  // through two cuts (pants, then the region), otherwise shares no face with the next point
  // of an arc that leaves it on the other side of that edge; and a node a hair off a vertex
  // becomes a loop vertex of its own beside it (a sliver the next wave's arcs, pulled back
  // from a square map, cross without a point in it; met on a CAD face with holes).
  out_.nodes.push_back(canonical(mesh_, p, 1e-4));
  out_.node_sharp.push_back(sharp);
  return int(out_.nodes.size()) - 1;
}

// The arc's own ends lie within tol_ of its nodes and are replaced by them. An arc traced in a
// cut mesh from the loop vertex nearest a node may leave through a face the node's element
// does not touch (node and vertex a hair apart): then the own end stays between.
// A node snapped onto an edge that the arc crosses right beside it would make the arc's first
// segment run along that edge, over the next arc's (two arcs leaving a hub-square corner on
// a smooth hub): such crossings of the node's own edge are dropped.
void Builder::addArc(SurfaceCurve c, int from, int to, bool sharp) {
  auto attach = [&](const SurfacePoint& node, bool front) {
    auto& p = c.points;
    auto onNodeEdge = [&](const SurfacePoint& q) { return node.is_edge() && q.is_edge() && q.index == node.index; };
    while (p.size() > 2 && onNodeEdge(front ? p[1] : p[p.size() - 2])) p.erase(front ? p.begin() + 1 : p.end() - 2);
    if (p.size() < 2 || common_face(mesh_, node, front ? p[1] : p[p.size() - 2]).is_valid()) {
      (front ? p.front() : p.back()) = node;
    } else if (front) {
      p.insert(p.begin(), node);
    } else {
      p.push_back(node);
    }
  };
  if (c.points.empty()) c.points = {out_.nodes[from], out_.nodes[to]};
  attach(out_.nodes[from], true);
  attach(out_.nodes[to], false);
  out_.arcs.push_back({std::move(c), from, to, sharp});
}

std::string Builder::loopName(int id) const {
  if (id < 0) return "a loop of layout arcs";
  return "loop " + std::to_string(id) + (loops_[size_t(id)].sharp ? " (sharp curve)" : " (boundary)");
}

}  // namespace isoquad::detail

namespace isoquad {

Result<LayoutCurves> decomposeReference(TriMesh& mesh, const DecomposeOptions& options) {
  return detail::Builder(mesh, options, nullptr).run();
}

Result<LayoutCurves> decomposeReplay(TriMesh& mesh, const DecomposeOptions& options, const DecompositionRecord& record) {
  if (!record.general_regions.empty())
    return Result<LayoutCurves>::failure(record.general_regions.front() + ": laid out by the general construction: use --transfer transport");
  return detail::Builder(mesh, options, &record).run();
}

}  // namespace isoquad
