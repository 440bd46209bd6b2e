// The pant regions of a decomposition: hub choice and scheme, then the construction
// (region_layout.h) that lays the pant out (decompose_builder.h).
#include "decompose/decompose_builder.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace isoquad::detail {

using OpenMesh::VertexHandle;

// A pant's corner loop is its hub (templates.h "corner-nodes": its corners are the hub
// square's, pant_corner_hub.h), whatever the rules say; two corner loops have no template.
Result<int> Builder::chooseHub(const Region& g, size_t pant_index) const {
  using R = Result<int>;
  std::vector<int> ids, corner;
  for (auto& l : g.loops) {
    ids.push_back(l.mesh_loop);
    if (isCornerLoop(loops_[size_t(l.mesh_loop)])) corner.push_back(l.mesh_loop);
  }
  if (corner.size() > 1)
    return R::failure(std::to_string(corner.size()) + " of its loops have corners: only one can be the hub (no template for more)");
  if (rec_) {
    if (pant_index >= rec_->pant_hubs.size()) return R::failure("more pant regions than the reference has");
    int h = rec_->pant_hubs[pant_index];
    if (std::find(ids.begin(), ids.end(), h) == ids.end())
      return R::failure("pant " + std::to_string(pant_index) + " is not bounded by the reference's hub loop " + std::to_string(h));
    return R::success(h);
  }
  if (!corner.empty()) return R::success(corner[0]);
  for (HubRule rule : opt_.templates.pant.hub_rule) {
    if (rule == HubRule::Config && opt_.hub_near) {
      return R::success(*std::min_element(ids.begin(), ids.end(), [&](int a, int b) {
        return (loops_[a].centroid - *opt_.hub_near).norm() < (loops_[b].centroid - *opt_.hub_near).norm();
      }));
    }
    if (rule == HubRule::Sharp) {
      int n = 0, s = -1;
      for (int i : ids) if (loops_[i].sharp) ++n, s = i;
      if (n == 1) return R::success(s);
    }
    if (rule == HubRule::Shortest || rule == HubRule::Longest) {
      const bool shortest = rule == HubRule::Shortest;
      return R::success(*std::min_element(ids.begin(), ids.end(), [&](int a, int b) {
        return shortest ? loops_[a].length < loops_[b].length : loops_[a].length > loops_[b].length;
      }));
    }
  }
  return R::failure("no hub rule of the pant template chose a hub loop");
}

// The record of one pant, in pant order (DecompositionRecord's per-pant lists).
void Builder::recordPant(const PantChoice& c) {
  out_.record.pant_hubs.push_back(c.hub);
  out_.record.pant_schemes.push_back(c.scheme);
  out_.record.pant_corner_fractions.push_back(c.corner_fractions);
  out_.record.pant_square_curvature.push_back(c.square_curvature);
  if (c.level) out_.record.pant_levels.push_back(*c.level);
}

// Each pant region (in the order of its sorted loop ids): its hub (chooseHub), its scheme (the
// reference's on an instance; the template's, corner_hub for a corner-loop hub) and the
// construction for the two: four-cuboid, hub-ring, corner grid or the corner-hub four-cuboid;
// a pant cut out of a loops-n or genus region is cutPant's.
Status Builder::pants(const FeatureRegions& regions, std::vector<char>& hub_used) {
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
    if (ids.front() < 0) return Status::failure(names[i] + ": a pant loop does not follow one boundary or sharp curve");
    order.emplace_back(ids, int(i));
  }
  std::sort(order.begin(), order.end());
  for (size_t k = 0; k < order.size(); ++k) {
    const Region& g = regions.regions[size_t(order[k].second)];
    const std::string& name = names[size_t(order[k].second)];
    if (size_t(order[k].first.back()) >= loops_.size()) {  // cut out of a loops-n region
      if (auto e = cutPant(regions, g, k, name, hub_used); !e) return e;
      continue;
    }
    auto chosen = chooseHub(g, k);
    if (!chosen) return Status::failure(name + ": " + chosen.error);
    const int hub = chosen.value;
    if (hub_used[size_t(hub)]) return Status::failure("loop " + std::to_string(hub) + " is the hub of two pants (no template for that)");
    hub_used[size_t(hub)] = 1;
    const std::vector<Vec3> points = featurePointsOf(hub);
    const bool corner_hub = isCornerLoop(loops_[size_t(hub)]);
    PantScheme scheme = rec_ && k < rec_->pant_schemes.size() ? rec_->pant_schemes[k]
                        : corner_hub                          ? opt_.templates.pant.corner_hub
                                                              : opt_.templates.pant.scheme;
    if (!rec_) {  // the other schemes for this hub: corner-grid and four-cuboid, or four-cuboid and hub-ring
      std::vector<std::string> names = {schemeName(scheme)};
      for (PantScheme s : corner_hub ? std::array{PantScheme::CornerGrid, PantScheme::FourCuboid}
                                     : std::array{PantScheme::FourCuboid, PantScheme::HubRing})
        if (s != scheme) names.push_back(schemeName(s));
      auto chosen = regionScheme(g, name, names);
      if (!chosen) return Status::failure(chosen.error);
      scheme = *parseScheme<PantScheme>(chosen.value);
    }
    if (!points.empty() && scheme != PantScheme::FourCuboid)
      return Status::failure(name + ": " + std::to_string(points.size()) + " feature points lie nearest its hub loop " +
                             std::to_string(hub) + ", but its scheme " + schemeName(scheme) + (corner_hub ? " (a corner-loop hub)" : "") +
                             " takes none: only a four-cuboid's hub square takes feature points");
    Construction c;
    if (corner_hub) {
      if (scheme != PantScheme::FourCuboid && scheme != PantScheme::CornerGrid)
        return Status::failure(name + ": the " + schemeName(scheme) + " scheme has no corner-loop hub (corner-grid and four-cuboid have)");
      c = scheme == PantScheme::CornerGrid ? Construction::CornerHubGrid : Construction::CornerHubCuboid;
    } else if (scheme == PantScheme::CornerGrid) {
      return Status::failure(name + ": the corner-grid scheme needs a corner-loop hub");
    } else {
      c = scheme == PantScheme::FourCuboid ? Construction::FourCuboidPant : Construction::HubRingPant;
    }
    RegionInput in = inputFor(regions, g, name, k);
    in.hub = hub;
    in.feature_points = points;
    if (auto r = apply(c, in); !r) return Status::failure(r.error);
  }
  return Status::success({});
}

// A pant cut out of a loops-n or genus region (CutPant): hub candidates on the reference are
// its sharp loops not yet a hub, then its smooth loops and cycles; an instance takes the
// recorded hub and level.
Status Builder::cutPant(const FeatureRegions& regions, const Region& g, size_t k, const std::string& name, std::vector<char>& hub_used) {
  RegionInput in = inputFor(regions, g, name, k);
  if (rec_) {
    if (k >= rec_->pant_hubs.size() || rec_->pant_schemes[k] != PantScheme::FourCuboid)
      return Status::failure(name + ": the reference has no four-cuboid pant " + std::to_string(k));
    in.hub_candidates = {rec_->pant_hubs[k]};
    bool bounded = false;
    for (auto& l : g.loops) bounded = bounded || l.mesh_loop == rec_->pant_hubs[k];
    if (bounded && levels_used_ >= rec_->pant_levels.size())
      return Status::failure(name + ": the layout records no hub-square level for this pant");
    if (bounded) in.recorded_level = rec_->pant_levels[levels_used_];
  } else {
    std::vector<int> cycles;
    for (auto& l : g.loops) {
      if (isSharp(l.mesh_loop) && !hub_used[size_t(l.mesh_loop)]) in.hub_candidates.push_back(l.mesh_loop);
      else if (!isSharp(l.mesh_loop)) cycles.push_back(l.mesh_loop);  // boundary loops and cycles: smooth hubs
    }
    std::sort(in.hub_candidates.begin(), in.hub_candidates.end());
    std::sort(cycles.begin(), cycles.end());
    in.hub_candidates.insert(in.hub_candidates.end(), cycles.begin(), cycles.end());
  }
  in.square_cycles = &cycle_square_;
  RegionPieces p;
  if (auto r = apply(Construction::CutPant, in, &p); !r) return Status::failure(r.error);
  const int hub = p.pant->hub;
  if (isSharp(hub)) hub_used[size_t(hub)] = 1;
  if (*p.pant->level == 0 && size_t(hub) >= loops_.size()) cycle_square_.insert(hub);
  ++levels_used_;
  return Status::success({});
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

}  // namespace isoquad::detail
