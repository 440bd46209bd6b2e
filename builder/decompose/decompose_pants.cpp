// The pant regions of a decomposition: hub choice, four-cuboid (loop or cycle hub), hub-ring,
// corner hub (decompose_builder.h).
#include "decompose/decompose_builder.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "decompose/pant_corner_hub.h"
#include "decompose/pant_four_cuboid.h"
#include "decompose/pant_ring.h"

namespace isoquad::detail {

using OpenMesh::VertexHandle;

// A pant's corner loop is its hub (templates.h "corner-nodes": its corners are the hub
// square's, pant_corner_hub.h), whatever the rules say; two corner loops have no template.
int Builder::chooseHub(const Region& g, size_t pant_index, std::string& error) const {
  std::vector<int> ids, corner;
  for (auto& l : g.loops) {
    ids.push_back(l.mesh_loop);
    if (isCornerLoop(loops_[size_t(l.mesh_loop)])) corner.push_back(l.mesh_loop);
  }
  if (corner.size() > 1)
    return error = std::to_string(corner.size()) + " of its loops have corners: only one can be the hub (no template for more)", -1;
  if (rec_) {
    if (pant_index >= rec_->pant_hubs.size()) return error = "more pant regions than the reference has", -1;
    int h = rec_->pant_hubs[pant_index];
    if (std::find(ids.begin(), ids.end(), h) == ids.end())
      return error = "pant " + std::to_string(pant_index) + " is not bounded by the reference's hub loop " + std::to_string(h), -1;
    return h;
  }
  if (!corner.empty()) return corner[0];
  for (HubRule rule : opt_.templates.pant.hub_rule) {
    if (rule == HubRule::Config && opt_.hub_near) {
      return *std::min_element(ids.begin(), ids.end(), [&](int a, int b) {
        return (loops_[a].centroid - *opt_.hub_near).norm() < (loops_[b].centroid - *opt_.hub_near).norm();
      });
    }
    if (rule == HubRule::Sharp) {
      int n = 0, s = -1;
      for (int i : ids) if (loops_[i].sharp) ++n, s = i;
      if (n == 1) return s;
    }
    if (rule == HubRule::Shortest || rule == HubRule::Longest) {
      const bool shortest = rule == HubRule::Shortest;
      return *std::min_element(ids.begin(), ids.end(), [&](int a, int b) {
        return shortest ? loops_[a].length < loops_[b].length : loops_[a].length > loops_[b].length;
      });
    }
  }
  return error = "no hub rule of the pant template chose a hub loop", -1;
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

std::string Builder::pants(const FeatureRegions& regions, std::vector<char>& hub_used) {
  std::vector<std::string> names;  // describeRegions, with the cycles named
  for (size_t i = 0; i < regions.regions.size(); ++i) {
    const Region& g = regions.regions[i];
    std::string s = "region " + std::to_string(i) + ": " + g.kind.name() + " (" +
                    std::to_string(regions.cut.patches[size_t(g.patch)].mesh.n_faces()) + " faces), loops:";
    for (const RegionLoop& l : g.loops)
      s += l.mesh_loop < 0 ? std::string(" [cut arcs]")
                           : " [" + std::string(size_t(l.mesh_loop) >= loops_.size() ? "cycle "
                                                : isCornerLoop(loops_[size_t(l.mesh_loop)]) ? "corner loop "
                                                : isSharp(l.mesh_loop) ? "sharp " : "boundary ") +
                                 std::to_string(l.mesh_loop) + "]";
    names.push_back(s);
  }
  std::vector<std::pair<std::vector<int>, int>> order;
  for (size_t i = 0; i < regions.regions.size(); ++i) {
    if (!regions.regions[i].kind.is(RegionClass::Pant)) continue;
    std::vector<int> ids;
    for (auto& l : regions.regions[i].loops) ids.push_back(l.mesh_loop);
    std::sort(ids.begin(), ids.end());
    if (ids.front() < 0) return names[i] + ": a pant loop does not follow one boundary or sharp curve";
    order.emplace_back(ids, int(i));
  }
  std::sort(order.begin(), order.end());
  for (size_t k = 0; k < order.size(); ++k) {
    const Region& g = regions.regions[order[k].second];
    const Patch& P = regions.cut.patches[g.patch];
    if (size_t(order[k].first.back()) >= loops_.size()) {  // cut out of a loops-n region
      if (auto e = cyclePant(regions, g, k, names[size_t(order[k].second)], hub_used); !e.empty()) return e;
      continue;
    }
    std::string error;
    const int hub = chooseHub(g, k, error);
    if (hub < 0) return names[order[k].second] + ": " + error;
    if (hub_used[size_t(hub)]) return "loop " + std::to_string(hub) + " is the hub of two pants (no template for that)";
    hub_used[size_t(hub)] = 1;
    out_.record.pant_hubs.push_back(hub);
    std::vector<const RegionLoop*> others;
    const RegionLoop* hl = nullptr;
    for (auto& l : g.loops) {
      if (l.mesh_loop == hub) hl = &l;
      else others.push_back(&l);
    }
    std::sort(others.begin(), others.end(), [](auto a, auto b) { return a->mesh_loop < b->mesh_loop; });
    const std::vector<Vec3> points = featurePointsOf(hub);
    const bool corner_hub = isCornerLoop(loops_[size_t(hub)]);
    const PantScheme scheme = rec_ && k < rec_->pant_schemes.size() ? rec_->pant_schemes[k]
                               : corner_hub                          ? opt_.templates.pant.corner_hub
                                                                     : opt_.templates.pant.scheme;
    out_.record.pant_schemes.push_back(scheme);
    if (!points.empty() && scheme != PantScheme::FourCuboid)
      return names[order[k].second] + ": " + std::to_string(points.size()) + " feature points lie nearest its hub loop " +
             std::to_string(hub) + ", but its scheme " + schemeName(scheme) + (corner_hub ? " (a corner-loop hub)" : "") +
             " takes none: only a four-cuboid's hub square takes feature points";
    if (scheme != PantScheme::FourCuboid) out_.record.pant_corner_fractions.push_back({0.25, 0.25}), out_.record.pant_square_curvature.push_back(0);
    if (corner_hub) {
      if (scheme != PantScheme::FourCuboid && scheme != PantScheme::CornerGrid)
        return names[order[k].second] + ": the " + schemeName(scheme) + " scheme has no corner-loop hub (corner-grid and four-cuboid have)";
      if (auto e = cornerHubPant(regions, g, *hl, hub, others, names[order[k].second], scheme == PantScheme::CornerGrid); !e.empty()) return e;
      continue;
    }
    if (scheme == PantScheme::CornerGrid) return names[order[k].second] + ": the corner-grid scheme needs a corner-loop hub";
    if (scheme == PantScheme::FourCuboid) {  // central cuboid here; its branches are annuli (annuli())
      FourCuboidOptions fo;
      fo.hub_square_level = opt_.templates.pant.hub_square_level;
      fo.hub_square = opt_.templates.pant.hub_square;  // the level found on every instance anew
      fo.construction = opt_.templates.pant.construction;
      if (rec_) {
        if (k >= rec_->pant_corner_fractions.size()) return names[order[k].second] + ": the layout records no corner fractions for it";
        fo.corner_fractions = rec_->pant_corner_fractions[k];
        fo.hub_square = k < rec_->pant_square_curvature.size() && rec_->pant_square_curvature[k] ? HubSquare::Curvature : HubSquare::Level;
      } else {
        fo.corner_points = points;
      }
      // paper-maps: D on the legs' (and a smooth hub's) loops at the reference's directions (pant_branch_arcs.h)
      const bool sh = isSharp(hub);
      const int branch_loop[3] = {others[0]->mesh_loop, others[1]->mesh_loop, hub};
      for (size_t l = 0; l < 3 && rec_; ++l)
        if (size_t(branch_loop[l]) < rec_->loop_directions.size()) fo.branch_directions[l] = rec_->loop_directions[size_t(branch_loop[l])];
      for (size_t l = 0; l < (sh ? 2u : 3u) && rec_ && fo.construction == CuboidConstruction::PaperMaps; ++l)
        if (fo.branch_directions[l].size() != 4)
          return names[order[k].second] + ": the layout records " + std::to_string(fo.branch_directions[l].size()) +
                 " directions of D on " + loopName(branch_loop[l]) + ", paper-maps needs 4: rerun 'isoquad layout'";
      if (sh) fo.branch_directions[2].clear();  // a sharp hub's branch (another region) keeps the annulus template's
      // paper-maps on a sharp hub: the leg maps on the pant with the real branch across the hub
      // (the annulus region on the loop's other side), as the paper's pant has it.
      if (sh && fo.construction == CuboidConstruction::PaperMaps)
        for (size_t j = 0; j < regions.regions.size(); ++j) {
          const Region& o = regions.regions[j];
          if (int(j) == order[k].second || !o.kind.is(RegionClass::Annulus)) continue;
          for (const RegionLoop& l : o.loops)
            if (l.mesh_loop == hub) fo.hub_branch = &regions.cut.patches[size_t(o.patch)].mesh, fo.hub_branch_loop = l.vertices;
        }
      auto fc = fourCuboid(P.mesh, hl->vertices, others[0]->vertices, others[1]->vertices, sh, fo);
      if (!fc) return names[order[k].second] + ": " + fc.error;
      out_.record.pant_corner_fractions.push_back(fc.value.corner_fractions);
      out_.record.pant_square_curvature.push_back(fc.value.square_from_curvature);
      // nodes 0-7: the central cuboid; 8- (paper-maps): D, whose branch arcs finish the branches' annuli
      std::vector<int> ids(8 + fc.value.branch_nodes.size());
      for (int i = 0; i < 8; ++i) ids[size_t(i)] = addNode(to_original(mesh_, regions.cut, g.patch, fc.value.nodes[size_t(i)]), sh && i < 4);
      for (size_t i = 0; i < fc.value.branch_nodes.size(); ++i)
        ids[8 + i] = addNode(to_original(mesh_, regions.cut, g.patch, fc.value.branch_nodes[i]), false);
      for (auto& a : fc.value.arcs)
        addArc(to_original(mesh_, regions.cut, g.patch, a.curve), ids[size_t(a.from)], ids[size_t(a.to)], sh && a.on_hub);
      for (size_t l = 0; l < 3; ++l)
        if (!fc.value.branch_directions[l].empty()) out_.record.loop_directions[size_t(branch_loop[l])] = fc.value.branch_directions[l];
      continue;
    }
    auto ring = hubRing(P.mesh, hl->vertices, others[0]->vertices, others[1]->vertices, opt_.templates.pant.ring_level);
    if (!ring) return names[order[k].second] + ": " + ring.error;
    std::array<int, 4> ids;
    for (int i = 0; i < 4; ++i)
      ids[i] = addNode(to_original(mesh_, regions.cut, g.patch, ring.value.nodes[i]), isSharp(hub));
    addArc(to_original(mesh_, regions.cut, g.patch, ring.value.ring), ids[1], ids[3], false);
    if (isSharp(hub)) hubPieces(loops_[size_t(hub)], ids);
  }
  return "";
}

// The first config feature point no pant's hub took (reference only), as an error; "" if none.
std::string Builder::unusedFeaturePoint() const {
  if (rec_) return "";
  for (size_t i = 0; i < opt_.feature_points.size(); ++i)
    if (i >= feature_used_.size() || !feature_used_[i]) {
      const Vec3& p = opt_.feature_points[i];
      const int l = nearestLoop(p);
      return "feature point " + std::to_string(i) + " (" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " +
             std::to_string(p[2]) + ") lies nearest " + (l < 0 ? std::string("no loop") : loopName(l)) +
             ", which is no pant's hub: it would be ignored";
    }
  return "";
}

// The mesh loop whose vertices come nearest to p.
int Builder::nearestLoop(const Vec3& p) const {
  int best = -1;
  double bd = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < loops_.size(); ++k)
    for (int v : loops_[k].vertices)
      if (double d = (mesh_.point(VertexHandle(v)) - p).sqrnorm(); d < bd) bd = d, best = int(k);
  return best;
}

// The config's feature points (reference only) that lie nearest to mesh loop `hub`, marked used.
std::vector<Vec3> Builder::featurePointsOf(int hub) {
  std::vector<Vec3> out;
  if (rec_) return out;
  feature_used_.resize(opt_.feature_points.size(), 0);
  for (size_t i = 0; i < opt_.feature_points.size(); ++i)
    if (nearestLoop(opt_.feature_points[i]) == hub) out.push_back(opt_.feature_points[i]), feature_used_[i] = 1;
  return out;
}

// A pant whose hub is corner loop `hub` (pant_corner_hub.h): `grid`, the corner grid (its rim
// nodes sharp, on the hub loop), else the four-cuboid whose corners are the hub
// square's (their nodes exist: cornerNodes), the hub pieces its side arcs.
std::string Builder::cornerHubPant(const FeatureRegions& regions, const Region& g, const RegionLoop& hl, int hub,
                          const std::vector<const RegionLoop*>& others, const std::string& name, bool grid) {
  const Patch& P = regions.cut.patches[size_t(g.patch)];
  const std::vector<int>& cs = loops_[size_t(hub)].corners;
  // Corner k of the loop (matched to the reference's corner k) on the pant's mesh: the square
  // map puts it at the same square corner on every instance.
  std::vector<int> pc(cs.size(), -1), input = cs;
  for (int v : hl.vertices) {
    const SurfacePoint o = to_original(mesh_, regions.cut, g.patch, SurfacePoint::at_vertex(VertexHandle(v)));
    const auto it = o.is_vertex() ? std::find(cs.begin(), cs.end(), o.index) : cs.end();
    if (it != cs.end()) pc[size_t(it - cs.begin())] = v;
  }
  if (pc.size() != 4 || std::count(pc.begin(), pc.end(), -1))
    return name + ": hub loop " + std::to_string(hub) + " has " + std::to_string(cs.size()) + " corners, " +
           std::to_string(std::count_if(pc.begin(), pc.end(), [](int v) { return v >= 0; })) + " of them on the pant's rim; expected 4";
  if (grid) {
    auto cg = cornerHubGrid(P.mesh, {pc[0], pc[1], pc[2], pc[3]}, others[0]->vertices, others[1]->vertices);
    if (!cg) return name + ": " + cg.error;
    std::vector<int> ids;
    for (size_t i = 0; i < cg.value.nodes.size(); ++i) {
      if (const int c = cg.value.corner[i]; c >= 0) {
        ids.push_back(cornerNode(input[size_t(c)]));
      } else {
        ids.push_back(addNode(to_original(mesh_, regions.cut, g.patch, cg.value.nodes[i]), cg.value.on_rim[i] != 0));
      }
    }
    for (auto& a : cg.value.arcs) addArc(to_original(mesh_, regions.cut, g.patch, a.curve), ids[size_t(a.from)], ids[size_t(a.to)], false);
    return "";
  }
  auto fc = cornerHubCuboid(P.mesh, {pc[0], pc[1], pc[2], pc[3]}, others[0]->vertices, others[1]->vertices);
  if (!fc) return name + ": " + fc.error;
  std::array<int, 8> ids;
  for (int i = 0; i < 8; ++i) {
    if (i < 4) {
      const int v = fc.value.nodes[size_t(i)].index;
      ids[size_t(i)] = cornerNode(input[size_t(std::find(pc.begin(), pc.end(), v) - pc.begin())]);
    } else {
      ids[size_t(i)] = addNode(to_original(mesh_, regions.cut, g.patch, fc.value.nodes[size_t(i)]), false);
    }
  }
  for (auto& a : fc.value.arcs) addArc(to_original(mesh_, regions.cut, g.patch, a.curve), ids[size_t(a.from)], ids[size_t(a.to)], false);
  return "";
}

// A pant cut out of a loops-n region always takes four-cuboid: it puts 4 nodes on each of
// its loops, so neighbours across a cycle or a sharp curve meet with equal counts (hub-ring
// leaves 3 on a leg). Hub candidates on the reference: every loop (a sharp loop not yet a
// hub), the best cuboid of all kept and recorded (below); an instance takes the recorded hub.
std::string Builder::cyclePant(const FeatureRegions& regions, const Region& g, size_t k, const std::string& name,
                      std::vector<char>& hub_used) {
  std::vector<int> candidates, cycles;
  if (rec_) {
    if (k >= rec_->pant_hubs.size() || rec_->pant_schemes[k] != PantScheme::FourCuboid)
      return name + ": the reference has no four-cuboid pant " + std::to_string(k);
    candidates = {rec_->pant_hubs[k]};
  } else {
    for (auto& l : g.loops) {
      if (isSharp(l.mesh_loop) && !hub_used[size_t(l.mesh_loop)]) candidates.push_back(l.mesh_loop);
      else if (!isSharp(l.mesh_loop)) cycles.push_back(l.mesh_loop);  // boundary loops and cycles: smooth hubs
    }
    std::sort(candidates.begin(), candidates.end());
    std::sort(cycles.begin(), cycles.end());
    candidates.insert(candidates.end(), cycles.begin(), cycles.end());
  }
  const TriMesh& pm = regions.cut.patches[size_t(g.patch)].mesh;
  const double diag = boundingBoxDiagonal(pm);
  std::string errors;
  struct Best { double score = -1; int hub = -1; double level = 0; FourCuboid fc; } best;
  for (int hub : candidates) {
    const RegionLoop* hl = nullptr;
    std::vector<const RegionLoop*> others;
    for (auto& l : g.loops) {
      if (l.mesh_loop == hub) hl = &l;
      else others.push_back(&l);
    }
    if (!hl) return name + ": not bounded by the reference's hub loop " + std::to_string(hub);
    std::sort(others.begin(), others.end(), [](auto a, auto b) { return a->mesh_loop < b->mesh_loop; });
    const bool sh = isSharp(hub);
    const bool cycle = size_t(hub) >= loops_.size();
    // Level 0: the hub's junction square is the hub loop itself (a sharp hub, or a cycle not
    // yet the square of a neighbouring pant: its 4 nodes are then given to that neighbour,
    // whose leg it is). Else the square is the iso-curve f3 = level. On a long pant (two
    // holes wrapped by one cycle: a dog bone) f3 stays low in the waist and the template's
    // level splits the square in two or squeezes the cuboid, so lower levels are tried too
    // (per hub the highest that works); the reference keeps the hub whose cuboid has the
    // most room (corners apart and off the legs' loops) and records hub and level; an
    // instance replays them.
    std::vector<double> levels;
    if (rec_) {
      if (levels_used_ >= rec_->pant_levels.size()) return name + ": the layout records no hub-square level for this pant";
      levels = {rec_->pant_levels[levels_used_]};
    } else if (sh) {
      levels = {0.0};
    } else {
      if (cycle && !cycle_square_.count(hub)) levels.push_back(0.0);
      for (double level = opt_.templates.pant.hub_square_level; level > 1e-6; level *= 0.25) levels.push_back(level);
    }
    for (double level : levels) {
      FourCuboidOptions fo;
      fo.hub_square_level = level > 0 ? level : opt_.templates.pant.hub_square_level;
      auto fc = fourCuboid(pm, hl->vertices, others[0]->vertices, others[1]->vertices, level == 0, fo);
      if (!fc) {
        errors += (errors.empty() ? "" : "; ") + std::string("hub ") + std::to_string(hub) + " level " + std::to_string(level) + ": " + fc.error;
        continue;
      }
      double gap = std::numeric_limits<double>::infinity();
      for (size_t a = 0; a < 8; ++a) {
        const Vec3 x = position(pm, fc.value.nodes[a]);
        for (size_t b = a + 1; b < 8; ++b) gap = std::min(gap, (x - position(pm, fc.value.nodes[b])).norm() / diag);
        for (const RegionLoop* leg : others)  // a corner on a leg's loop leaves its branch no room
          for (int v : leg->vertices) gap = std::min(gap, (x - pm.point(VertexHandle(v))).norm() / diag);
      }
      if (gap <= 1e-3) {
        errors += (errors.empty() ? "" : "; ") + std::string("hub ") + std::to_string(hub) + " level " + std::to_string(level) +
                  ": the cuboid's corners (nearly) coincide or touch a leg's loop";
        continue;
      }
      if (gap > best.score) best = {gap, hub, sh ? 0.0 : level, std::move(fc.value)};
      break;  // the highest level that works: lower ones squeeze the square against the hub
    }
  }
  if (best.hub >= 0) {
    const bool sh = isSharp(best.hub);
    if (sh) hub_used[size_t(best.hub)] = 1;
    if (best.level == 0 && size_t(best.hub) >= loops_.size()) cycle_square_.insert(best.hub);
    ++levels_used_;
    out_.record.pant_levels.push_back(best.level);
    out_.record.pant_hubs.push_back(best.hub);
    out_.record.pant_schemes.push_back(PantScheme::FourCuboid);
    out_.record.pant_corner_fractions.push_back(best.fc.corner_fractions);
    out_.record.pant_square_curvature.push_back(0);  // a loops-n region's pants: recorded levels (pant_levels)
    std::array<int, 8> ids;
    for (int i = 0; i < 8; ++i) ids[i] = addNode(to_original(mesh_, regions.cut, g.patch, best.fc.nodes[size_t(i)]), sh && i < 4);
    for (auto& a : best.fc.arcs) addArc(to_original(mesh_, regions.cut, g.patch, a.curve), ids[a.from], ids[a.to], sh && a.on_hub);
    return "";
  }
  return name + ": four-cuboid: " + errors;
}

}  // namespace isoquad::detail
