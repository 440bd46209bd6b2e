// Regions -> constructions -> nodes and arcs, on the reference (choosing) or an instance
// (replaying): the builder's run, its loops-n and genus-g regions, and the one place where a
// construction's pieces become layout nodes and arcs (decompose_builder.h).
#include "decompose/decompose_builder.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "decompose/handles/handle_sides.h"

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
  std::sort(out_.record.region_kinds.begin(), out_.record.region_kinds.end(),
            [](const RegionKind& a, const RegionKind& b) { return a.name() < b.name(); });
  if (rec_ && out_.record.region_kinds != rec_->region_kinds)
    return R::failure("feature regions differ from the reference's (" + join(out_.record.region_kinds) +
                      " vs " + join(rec_->region_kinds) + ")");
  if (auto direct = directLayout(regions.value)) {
    if (!direct->ok()) return R::failure(out_.regions[0] + ": " + direct->error);
    if (auto e = unusedFeaturePoint(); !e.empty()) return R::failure(e);
    if (auto e = unusedRegionConstruction(); !e.empty()) return R::failure(e);
    return R::success(std::move(out_));
  }
  if (auto e = cornerRegions(regions.value); !e) return R::failure(e.error);
  for (size_t i = 0; i < regions.value.regions.size(); ++i) {
    const RegionKind& k = regions.value.regions[i].kind;
    if (k.is(RegionClass::Sphere))
      return R::failure(out_.regions[i] + ": no template for a " + k.name() + " region in this build (known: pant, annulus, loops-n, genus-g-loops-n, disk with 4 corners)");
  }
  cornerNodes();
  if (auto e = cutIntoPants(regions.value); !e) return R::failure(e.error);
  // The pants of the loops-n regions are regions of the mesh cut along the sharp curves and
  // the decompositions' cycles; the other regions are the same as before.
  FeatureRegions pant_regions;
  if (!cycles_.empty()) {
    std::vector<SurfaceCurve> curves = sharp;
    curves.insert(curves.end(), cycles_.begin(), cycles_.end());
    auto r = featureRegions(mesh_, loops_, curves);
    if (!r) return R::failure("cutting along the pants cycles: " + r.error);
    pant_regions = std::move(r.value);
    if (auto e = nameCycleLoops(pant_regions); !e) return R::failure(e.error);
  } else {
    pant_regions = std::move(regions.value);
  }
  std::vector<char> hub_used(loops_.size(), 0);
  if (auto e = pants(pant_regions, hub_used); !e) return R::failure(e.error);
  if (auto e = unusedFeaturePoint(); !e.empty()) return R::failure(e);
  for (size_t k = 0; k < loops_.size(); ++k)  // corner loops are in the layout as their sides
    if (loops_[k].sharp && !isCornerLoop(loops_[k]) && !hub_used[k]) out_.closed_sharp.push_back(loopCurve(loops_[k]));
  if (auto e = unusedRegionConstruction(); !e.empty()) return R::failure(e);
  if (auto e = annuli(); !e) return R::failure(e.error);
  return R::success(std::move(out_));
}

// The regions of class `cls`, as (sorted loop ids, region index), in that order.
std::vector<std::pair<std::vector<int>, int>> Builder::regionsByLoops(const FeatureRegions& regions, RegionClass cls) {
  std::vector<std::pair<std::vector<int>, int>> order;
  for (size_t i = 0; i < regions.regions.size(); ++i) {
    if (!regions.regions[i].kind.is(cls)) continue;
    std::vector<int> ids;
    for (auto& l : regions.regions[i].loops) ids.push_back(l.mesh_loop);
    std::sort(ids.begin(), ids.end());
    order.emplace_back(ids, int(i));
  }
  std::sort(order.begin(), order.end());
  return order;
}

// Each loops-n region (in the order of its sorted loop ids) takes the loops-n template: sectors
// or pants. Pants: cut into pants (choosing on the reference, replaying the record on an
// instance); the cycles, mapped onto the input, become loops L, L+1, ... (cycles_), used only
// to cut the pants out: the layout's arcs cross them (the annuli between the junction squares
// of two neighbouring pants). Sectors that do not apply on the reference fall back to the
// template's fallback. Then the genus-g regions, the same way after their handle loops.
Status Builder::cutIntoPants(const FeatureRegions& regions) {
  const auto order = regionsByLoops(regions, RegionClass::LoopsN);
  if (rec_ && order.size() != rec_->region_schemes.size())
    return Status::failure(std::to_string(order.size()) + " loops-n regions, the layout records the schemes of " +
                           std::to_string(rec_->region_schemes.size()) +
                           (rec_->region_schemes.empty() ? " (layout written before loops-n regions had a template: rerun 'isoquad layout')" : ""));
  size_t sectors_used = 0, pants_used = 0;
  for (size_t k = 0; k < order.size(); ++k) {
    const Region& g = regions.regions[size_t(order[k].second)];
    std::string& where = out_.regions[size_t(order[k].second)];
    LoopsScheme scheme = rec_ ? rec_->region_schemes[k] : opt_.templates.loops.scheme;
    bool forced = false;
    if (!rec_) {  // every loops-n scheme applies to a loops-n region (each may still refuse it)
      std::vector<std::string> names = {schemeName(scheme)};
      for (int s = 0; s < int(LoopsScheme::Count); ++s)
        if (LoopsScheme(s) != scheme) names.push_back(schemeName(LoopsScheme(s)));
      auto chosen = regionScheme(g, where, names);
      if (!chosen) return Status::failure(chosen.error);
      scheme = *parseScheme<LoopsScheme>(chosen.value);
      forced = choices_.back().forced;
    }
    if (scheme == LoopsScheme::Sectors) {
      auto s = apply(Construction::Sectors, inputFor(regions, g, where, sectors_used));
      if (s) {
        ++sectors_used;
        out_.record.region_schemes.push_back(scheme);
        continue;
      }
      if (rec_ || forced || !opt_.templates.loops.fallback) return Status::failure(s.error);
      where += " (sectors do not apply: " + s.error + "; pants instead)";
      scheme = *opt_.templates.loops.fallback;
      choices_.back().taken = schemeName(scheme);
    }
    if (rec_ && pants_used >= rec_->region_pants.size())
      return Status::failure(where + ": the layout records no pants decomposition for it");
    if (auto p = apply(Construction::PantsCut, inputFor(regions, g, where, pants_used++)); !p) return Status::failure(p.error);
    out_.record.region_schemes.push_back(LoopsScheme::Pants);
  }
  return genusRegions(regions);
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
Status Builder::genusRegions(const FeatureRegions& regions) {
  const auto order = regionsByLoops(regions, RegionClass::Genus);
  if (rec_ && order.size() != rec_->region_handles.size())
    return Status::failure(std::to_string(order.size()) + " genus-g regions, the layout records handle loops of " +
                           std::to_string(rec_->region_handles.size()) +
                           (rec_->region_handles.empty() ? " (layout written before genus-g regions were cut along handle loops: rerun 'isoquad layout')" : ""));
  for (size_t k = 0; k < order.size(); ++k) {
    const Region& g = regions.regions[size_t(order[k].second)];
    if (auto r = apply(Construction::GenusCut, inputFor(regions, g, out_.regions[size_t(order[k].second)], k)); !r)
      return Status::failure(r.error);
  }
  return Status::success({});
}

// Region loops along a cycle (mesh_loop -1 after featureRegions) get the cycle's loop id,
// the cycle nearest by centroid and length (matchByCentroidAndLength's measure). A region may
// lie on both sides of a handle loop: the side right of it gets id L + C + k (handle_sides.h).
Status Builder::nameCycleLoops(FeatureRegions& r) const {
  const size_t C = cycles_.size();
  for (size_t i = 0; i < r.regions.size(); ++i) {
    Region& g = r.regions[i];
    const TriMesh& pm = r.cut.patches[size_t(g.patch)].mesh;
    const std::string which = "region " + std::to_string(i) + " of the mesh cut into pants: ";
    std::vector<int> used;
    for (auto& l : g.loops) {
      if (l.mesh_loop >= 0) continue;
      auto [centroid, length] = loopShape(pm, l.vertices);
      if (C == 0) return Status::failure(which + "a loop along no cycle");
      size_t best = 0;
      double bd = std::numeric_limits<double>::infinity();
      for (size_t k = 0; k < C; ++k)
        if (double d = (cycle_centroids_[k] - centroid).norm() + std::abs(cycle_lengths_[k] - length) / (2 * M_PI); d < bd)
          bd = d, best = k;
      int id = int(loops_.size() + best);
      if (cycle_handle_[best]) {
        auto side = sideOfCurve(pm, l.vertices, cycle_areas_[best]);
        if (!side) return Status::failure(which + "its loop along handle loop " + std::to_string(id) + ": " + side.error);
        if (side.value == 1) id += int(C);
      }
      if (std::find(used.begin(), used.end(), id) != used.end())
        return Status::failure(which + "two of its loops follow cycle " + std::to_string(best) + (cycle_handle_[best] ? " on the same side" : ""));
      used.push_back(id);
      l.mesh_loop = id;
    }
  }
  return Status::success({});
}

Result<std::string> Builder::regionScheme(const Region& g, const std::string& name, const std::vector<std::string>& names) {
  std::vector<int> ids;
  for (auto& l : g.loops) ids.push_back(l.mesh_loop);
  std::sort(ids.begin(), ids.end());
  RegionChoice c;
  c.key = g.kind.name() + " loops ";
  for (size_t i = 0; i < ids.size(); ++i) c.key += (i ? "," : "") + std::to_string(ids[i]);
  c.region = name, c.constructions = names, c.taken = names.front();
  if (auto it = opt_.region_constructions.find(c.key); it != opt_.region_constructions.end()) {
    if (std::find(names.begin(), names.end(), it->second) == names.end()) {
      std::string known;
      for (auto& n : names) known += (known.empty() ? "" : ", ") + n;
      return Result<std::string>::failure(name + ": the construction \"" + it->second + "\" forced on \"" + c.key +
                                          "\" is not one that applies to it (" + known + ")");
    }
    c.taken = it->second, c.forced = true;
  }
  // A region with one applicable scheme is no choice, but a config may still name it.
  if (names.size() > 1 || c.forced) choices_.push_back(c);
  return Result<std::string>::success(c.taken);
}

// The first region key of the options that named no region of this mesh (reference), as an
// error; "" if none.
std::string Builder::unusedRegionConstruction() const {
  if (rec_) return "";
  for (auto& [key, construction] : opt_.region_constructions) {
    bool met = false;
    for (auto& c : choices_) met = met || c.key == key;
    if (met) continue;
    std::string known;
    for (auto& c : choices_) known += (known.empty() ? "" : "; ") + c.key;
    return "a construction (" + construction + ") is forced on region \"" + key + "\", which this mesh has not" +
           (known.empty() ? std::string(" (it has no region with a choice of construction)") : " (regions with a choice: " + known + ")");
  }
  return "";
}

std::string Builder::join(const std::vector<RegionKind>& v) {
  std::string s;
  for (auto& x : v) s += (s.empty() ? "" : ", ") + x.name();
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


RegionInput Builder::inputFor(const FeatureRegions& regions, const Region& g, const std::string& name, size_t index) const {
  RegionInput in;
  in.input = &mesh_;
  in.regions = &regions;
  in.region = &g;
  in.name = name;
  in.loops = &loops_;
  in.options = &opt_;
  in.reference = rec_;
  in.index = index;
  in.first_new_node = int(out_.nodes.size());
  in.input_corners = &corners_;
  return in;
}

Result<std::vector<int>> Builder::apply(Construction c, const RegionInput& in, RegionPieces* kept) {
  using R = Result<std::vector<int>>;
  auto p = regionLayout(c).layout(in);
  if (!p) return R::failure(p.error, p.code);
  auto ids = commit(in, p.value);
  if (kept) *kept = std::move(p.value);
  return R::success(std::move(ids));
}

// Nodes first, in order (a corner's node is made once, an existing node keeps its id), then the
// arcs, the hub pieces, the cycles and the record.
std::vector<int> Builder::commit(const RegionInput& in, RegionPieces& p) {
  const CutMesh& cut = in.regions->cut;
  const int patch = in.region->patch;
  std::vector<int> ids;
  for (const PieceNode& n : p.nodes) {
    if (n.existing >= 0) ids.push_back(n.existing);
    else if (n.corner_vertex >= 0) ids.push_back(cornerNode(n.corner_vertex));
    else ids.push_back(addNode(n.on_input ? n.point : to_original(mesh_, cut, patch, n.point), n.sharp));
  }
  for (PieceArc& a : p.arcs) {
    if (!a.side.empty()) sideArc(std::move(a.side), a.sharp);
    else addArc(a.on_input ? std::move(a.curve) : to_original(mesh_, cut, patch, a.curve), ids[size_t(a.from)], ids[size_t(a.to)], a.sharp);
  }
  if (p.split_sharp_loop >= 0) hubPieces(loops_[size_t(p.split_sharp_loop)], {ids[0], ids[1], ids[2], ids[3]});
  for (size_t k = 0; k < p.cycles.size(); ++k) addCycle(to_original(mesh_, cut, patch, p.cycles[k]), p.cycle_handle[k] != 0);
  if (p.pant) recordPant(*p.pant);
  for (auto& [loop, dirs] : p.loop_directions) out_.record.loop_directions[size_t(loop)] = dirs;
  if (p.sectors) out_.record.region_sectors.push_back(*p.sectors);
  if (p.pants) out_.record.region_pants.push_back(*p.pants);
  if (p.handles) out_.record.region_handles.push_back(*p.handles);
  if (p.disk) out_.record.disk_frames.push_back(*p.disk);
  if (p.torus) out_.record.torus_frames.push_back(*p.torus);
  return ids;
}

// The sharp hub loop split at the hub nodes into sharp arcs.
void Builder::hubPieces(const MeshLoop& loop, const std::array<int, 4>& nodes) {
  const size_t n = loop.vertices.size();
  std::map<int, int> at;
  for (size_t i = 0; i < n; ++i) at[loop.vertices[i]] = int(i);
  std::vector<std::pair<double, int>> param;  // position along the loop, node
  for (int id : nodes) {
    const SurfacePoint& p = out_.nodes[id];
    double t = -1;
    if (p.is_vertex()) {
      t = at.count(p.index) ? at[p.index] : -1;
    } else if (p.is_edge()) {
      auto h = mesh_.halfedge_handle(OpenMesh::EdgeHandle(p.index), 0);
      int a = mesh_.from_vertex_handle(h).idx(), b = mesh_.to_vertex_handle(h).idx();
      if (at.count(a) && at.count(b)) {
        if (size_t(at[b]) == (at[a] + 1) % n) t = at[a] + p.t;
        else if (size_t(at[a]) == (at[b] + 1) % n) t = at[b] + 1 - p.t;
      }
    }
    param.emplace_back(t, id);
  }
  std::sort(param.begin(), param.end());
  for (size_t k = 0; k < param.size(); ++k) {
    auto [ta, a] = param[k];
    auto [tb, b] = param[(k + 1) % param.size()];
    if (tb <= ta) tb += double(n);
    SurfaceCurve c;
    c.points.push_back(out_.nodes[a]);
    for (long i = long(std::floor(ta)) + 1; double(i) < tb; ++i)
      c.points.push_back(SurfacePoint::at_vertex(VertexHandle(loop.vertices[size_t(i) % n])));
    c.points.push_back(out_.nodes[b]);
    addArc(std::move(c), a, b, true);
  }
}

// The node at input vertex v (made on first use).
int Builder::cornerNode(int v) {
  auto it = corner_node_.find(v);
  if (it != corner_node_.end()) return it->second;
  return corner_node_[v] = addNode(SurfacePoint::at_vertex(VertexHandle(v)), true);
}

std::set<int> Builder::cornerNodeIds() const {
  std::set<int> ids;
  for (auto& c : corner_node_) ids.insert(c.second);
  return ids;
}

// The arc along a piece of a loop between two corners (input vertices, in order), between
// their corner nodes; skipped when that piece (either way round) is an arc already.
void Builder::sideArc(std::vector<int> side, bool sharp) {
  std::vector<int> key = side, back(side.rbegin(), side.rend());
  key = std::min(key, back);
  if (!sides_.insert(key).second) return;
  const int from = cornerNode(side.front()), to = cornerNode(side.back());
  addArc(curve_from_vertices(side, false), from, to, sharp);
}

}  // namespace isoquad::detail

namespace isoquad {

Result<LayoutCurves> decomposeReference(TriMesh& mesh, const DecomposeOptions& options, std::vector<RegionChoice>* choices) {
  detail::Builder b(mesh, options, nullptr);
  auto r = b.run();
  if (choices) *choices = b.choices();
  return r;
}

Result<LayoutCurves> decomposeReplay(TriMesh& mesh, const DecomposeOptions& options, const DecompositionRecord& record) {
  if (!record.general_regions.empty())
    return Result<LayoutCurves>::failure(record.general_regions.front() + ": laid out by the general construction: use --transfer transport");
  return detail::Builder(mesh, options, &record).run();
}

}  // namespace isoquad
