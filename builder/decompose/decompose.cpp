// Regions -> templates -> nodes and arcs, on the reference (choosing) or an instance (replaying).
#include "decompose/decompose.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "decompose/annulus_arcs.h"
#include "decompose/feature_regions.h"
#include "decompose/genus_cut.h"
#include "decompose/handle_sides.h"
#include "decompose/loop_nodes.h"
#include "decompose/pant_corner_hub.h"
#include "decompose/pant_four_cuboid.h"
#include "decompose/pant_ring.h"
#include "decompose/pants_relax.h"
#include "surface/harmonic.h"
#include "surface/trace.h"

namespace isoquad {

namespace {

using OpenMesh::VertexHandle;

// Steepest descent of h from boundary vertex v. At a corner of the start loop (a ring end,
// where the region's angle at v is well below 180 degrees) the continuous descent leaves
// along the wedge's bisector, but the discrete gradient of the first triangles there is
// dominated by the triangulation (some are flat: all corners on the loop). So from a corner
// the arc first runs straight along the bisector of (prev, v, next) for about two edge
// lengths, then descends. Elsewhere it descends from v directly.
Result<Trace> descendFrom(const TriMesh& m, const std::vector<double>& h, const std::vector<int>& loop, size_t at) {
  const int v = loop[at];
  TraceOptions to;
  to.descend = true;
  to.stop_at_boundary = false;  // near a corner the descent may graze the start loop: go on to h = 0
  to.target = 0.0;
  const VertexHandle vh(v);
  const Vec3 p = m.point(vh);
  double wedge = 0, edge = 0;
  int edges = 0;
  for (auto hh : m.voh_range(vh)) {
    edge += m.calc_edge_length(hh), ++edges;
    if (m.face_handle(hh).is_valid()) {
      Vec3 a = m.point(m.to_vertex_handle(hh)) - p, b = m.point(m.to_vertex_handle(m.next_halfedge_handle(hh))) - p;
      wedge += std::acos(std::clamp(a.dot(b) / (a.norm() * b.norm()), -1.0, 1.0));
    }
  }
  const bool corner = wedge < 150.0 * M_PI / 180.0;
  auto tr = trace_gradient(m, h, SurfacePoint::at_vertex(vh), to);
  if (!corner && (!tr || tr.value.curve.points.size() > 1)) return tr;
  const double run = corner ? 2.0 * edge / std::max(edges, 1) : 0.0;
  // The loop's directions at v, each towards the first loop vertex at least `run` away (the
  // immediate neighbours can be a sliver's width away where a curve was inserted).
  auto away = [&](int step) {
    const size_t n = loop.size();
    for (size_t k = 1; k < n; ++k) {
      Vec3 q = m.point(VertexHandle(loop[step > 0 ? (at + k) % n : (at + n - k) % n]));
      if ((q - p).norm() >= run || k + 1 == n) return Vec3((q - p).normalized());
    }
    return Vec3(0, 0, 0);
  };
  const size_t n = loop.size();
  const Vec3 near = (m.point(VertexHandle(loop[(at + n - 1) % n])) - p).normalized() +
                    (m.point(VertexHandle(loop[(at + 1) % n])) - p).normalized();
  // Bisector of the loop's directions a run away (full run, then just off the flat triangles),
  // else of the immediate neighbours (off the flat triangles only).
  for (auto [d, need] : {std::pair{away(-1) + away(1), run}, std::pair{away(-1) + away(1), 0.0}, std::pair{near, 0.0}}) {
    TraceOptions straight;
    straight.max_steps = 256;
    auto ray = trace_field(m, std::vector<Vec3>(m.n_faces(), d), SurfacePoint::at_vertex(vh), straight);
    if (!ray) continue;
    const auto& pts = ray.value.curve.points;
    for (size_t k = 1; k < pts.size(); ++k) {
      const SurfacePoint& q = pts[k];
      if ((q.is_vertex() && m.is_boundary(VertexHandle(q.index))) || (q.is_edge() && m.is_boundary(OpenMesh::EdgeHandle(q.index))))
        break;  // the ray left the wedge: never let an arc touch the loop again
      bool below = false;
      for (auto f : incident_faces(m, q))
        for (auto c : m.fv_range(f)) below = below || h[c.idx()] < 1 - 1e-9;
      if (!below || (position(m, q) - p).norm() < need) continue;
      auto rest = trace_gradient(m, h, q, to);
      if (!rest || interpolate(m, h, rest.value.curve.points.back()) > 1e-6) break;
      rest.value.curve.points.insert(rest.value.curve.points.begin(), pts.begin(), pts.begin() + long(k));
      return rest;
    }
  }
  return tr;
}

class Builder {
 public:
  Builder(TriMesh& mesh, const DecomposeOptions& o, const DecompositionRecord* rec)
      : mesh_(mesh), opt_(o), rec_(rec), tol_(1e-7 * boundingBoxDiagonal(mesh)) {}

  Result<LayoutCurves> run() {
    using R = Result<LayoutCurves>;
    FeatureGraph fg = detectSharpFeatures(mesh_, opt_.features);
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
    for (size_t k = 0; k < loops_.size(); ++k)  // corner loops are in the layout as their sides
      if (loops_[k].sharp && !isCornerLoop(loops_[k]) && !hub_used[k]) out_.closed_sharp.push_back(loopCurve(loops_[k]));
    if (auto e = annuli(); !e.empty()) return R::failure(e);
    return R::success(std::move(out_));
  }

 private:
  // Length-weighted centroid and length of a closed polyline.
  static std::pair<Vec3, double> polylineMeasure(const std::vector<Vec3>& p) {
    Vec3 sum(0, 0, 0);
    double total = 0;
    for (size_t i = 0; i < p.size(); ++i) {
      const Vec3& a = p[i];
      const Vec3& b = p[(i + 1) % p.size()];
      const double l = (b - a).norm();
      sum += 0.5 * l * (a + b), total += l;
    }
    return {total > 0 ? Vec3(sum / total) : sum, total};
  }

  // The regions whose kind starts with `prefix`, as (sorted loop ids, region index), in that order.
  static std::vector<std::pair<std::vector<int>, int>> regionsByLoops(const FeatureRegions& regions, const std::string& prefix) {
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

  // Each loops-n region (in the order of its sorted loop ids) is cut into pants (choosing on
  // the reference, replaying the record on an instance); the cycles, mapped onto the input,
  // become loops L, L+1, ... (cycles_), used only to cut the pants out: the layout's arcs cross
  // them (the annuli between the junction squares of two neighbouring pants). Then the genus-g
  // regions, the same way after their handle loops (genusRegions).
  std::string cutIntoPants(const FeatureRegions& regions) {
    const auto order = regionsByLoops(regions, "loops-");
    if (rec_ && order.size() != rec_->region_pants.size())
      return std::to_string(order.size()) + " loops-n regions, the layout records pants decompositions of " +
             std::to_string(rec_->region_pants.size()) + (rec_->region_pants.empty() ? " (layout written before loops-n regions had a template: rerun 'isoquad layout')" : "");
    for (size_t k = 0; k < order.size(); ++k) {
      const Region& g = regions.regions[size_t(order[k].second)];
      const TriMesh& rm = regions.cut.patches[size_t(g.patch)].mesh;
      const std::string where = out_.regions[size_t(order[k].second)];
      auto pd = rec_ ? replayPants(rm, rec_->region_pants[k], where) : decomposePants(rm, PantsCriterion::Length);
      if (!pd) return where + ": pants decomposition: " + pd.error;
      auto relaxed = relaxPantsCycles(rm, pd.value);
      if (!relaxed) return where + ": pants cycles off the holes: " + relaxed.error;
      for (const SurfaceCurve& c : relaxed.value.cycles) addCycle(to_original(mesh_, regions.cut, g.patch, c), false);
      out_.record.region_pants.push_back(pd.value.record);
    }
    return genusRegions(regions);
  }

  // A closed curve on the input becomes loop L + cycles_.size().
  void addCycle(SurfaceCurve on_input, bool handle) {
    on_input.closed = true;
    std::vector<Vec3> pts;
    for (auto& p : on_input.points) pts.push_back(position(mesh_, p));
    auto [centroid, length] = polylineMeasure(pts);
    cycle_centroids_.push_back(centroid), cycle_lengths_.push_back(length);
    cycle_areas_.push_back(vectorArea(pts));
    cycle_handle_.push_back(handle);
    cycles_.push_back(std::move(on_input));
  }

  // Each genus-g region (g >= 1; in the order of its sorted loop ids) is cut along its g handle
  // loops, then the genus-0 remainder into pants (genus_cut.h); both kinds of curve become
  // cycles on the input, each handle loop once (its two sides get two ids: nameCycleLoops).
  std::string genusRegions(const FeatureRegions& regions) {
    const auto order = regionsByLoops(regions, "genus-");
    if (rec_ && order.size() != rec_->region_handles.size())
      return std::to_string(order.size()) + " genus-g regions, the layout records handle loops of " +
             std::to_string(rec_->region_handles.size()) +
             (rec_->region_handles.empty() ? " (layout written before genus-g regions were cut along handle loops: rerun 'isoquad layout')" : "");
    for (size_t k = 0; k < order.size(); ++k) {
      const Region& g = regions.regions[size_t(order[k].second)];
      auto r = cutGenusRegion(regions.cut.patches[size_t(g.patch)].mesh, g.loops, rec_ ? &rec_->region_handles[k] : nullptr);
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
  std::string nameCycleLoops(FeatureRegions& r) const {
    const size_t C = cycles_.size();
    for (size_t i = 0; i < r.regions.size(); ++i) {
      Region& g = r.regions[i];
      const TriMesh& pm = r.cut.patches[size_t(g.patch)].mesh;
      const std::string which = "region " + std::to_string(i) + " of the mesh cut into pants: ";
      std::vector<int> used;
      for (auto& l : g.loops) {
        if (l.mesh_loop >= 0) continue;
        std::vector<Vec3> pts;
        for (int v : l.vertices) pts.push_back(pm.point(VertexHandle(v)));
        auto [centroid, length] = polylineMeasure(pts);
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

  bool isSharp(int id) const { return id >= 0 && size_t(id) < loops_.size() && loops_[size_t(id)].sharp; }

  static std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (auto& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
  }

  int addNode(const SurfacePoint& p, bool sharp) {
    // Snapped to an edge or vertex within 1e-6 (barycentric): a node a hair off an edge, mapped
    // through two cuts (pants, then the region), otherwise shares no face with the next point
    // of an arc that leaves it on the other side of that edge.
    out_.nodes.push_back(canonical(mesh_, p, 1e-6));
    out_.node_sharp.push_back(sharp);
    return int(out_.nodes.size()) - 1;
  }

  void addArc(SurfaceCurve c, int from, int to, bool sharp) {
    c.points.front() = out_.nodes[from];
    c.points.back() = out_.nodes[to];
    out_.arcs.push_back({std::move(c), from, to, sharp});
  }

  // A pant's corner loop is its hub (templates.h "corner-nodes": its corners are the hub
  // square's, pant_corner_hub.h), whatever the rules say; two corner loops have no template.
  int chooseHub(const Region& g, size_t pant_index, std::string& error) const {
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
    for (const std::string& rule : opt_.templates.pant.hub_rule) {
      if (rule == "config" && opt_.hub_near) {
        return *std::min_element(ids.begin(), ids.end(), [&](int a, int b) {
          return (loops_[a].centroid - *opt_.hub_near).norm() < (loops_[b].centroid - *opt_.hub_near).norm();
        });
      }
      if (rule == "sharp") {
        int n = 0, s = -1;
        for (int i : ids) if (loops_[i].sharp) ++n, s = i;
        if (n == 1) return s;
      }
      if (rule == "shortest" || rule == "longest") {
        const bool shortest = rule == "shortest";
        return *std::min_element(ids.begin(), ids.end(), [&](int a, int b) {
          return shortest ? loops_[a].length < loops_[b].length : loops_[a].length > loops_[b].length;
        });
      }
    }
    return error = "no hub rule of the pant template chose a hub loop", -1;
  }

  // The sharp hub loop split at the hub nodes into sharp arcs.
  void hubPieces(const MeshLoop& loop, const std::array<int, 4>& nodes) {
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

  // Feature regions with corner loops (templates.h "corner-patch", "corner-nodes"): a disk
  // needs templates.disk.corners (4) on its rim, a pant loop none or pant_leg_corners (4), an
  // annulus or a loops-n region none (no template places corners there). Returns the error.
  std::string cornerRegions(const FeatureRegions& fr) const {
    bool any = false;
    for (const MeshLoop& l : loops_) any = any || isCornerLoop(l);
    for (size_t i = 0; i < fr.regions.size(); ++i) {
      const Region& g = fr.regions[i];
      const std::string& name = out_.regions[i];
      if (g.kind == "disk" && g.loops.size() == 1 && (g.loops[0].mesh_loop < 0 || !isCornerLoop(loops_[size_t(g.loops[0].mesh_loop)])))
        return name + ": a disk with 0 corners on its rim inside a larger surface: no template (a one-patch disk needs " +
               std::to_string(opt_.templates.disk.corners) + " corners; the O-grid is for a whole-mesh disk)";
      if (!any) continue;
      for (const RegionLoop& l : g.loops) {
        if (l.mesh_loop < 0) return name + ": a loop follows no boundary, closed sharp curve or face rim";
        const size_t c = loops_[size_t(l.mesh_loop)].corner_points.size();
        const std::string count = std::to_string(c) + " corners on loop " + std::to_string(l.mesh_loop);
        if (g.kind == "disk") {
          if (c != size_t(opt_.templates.disk.corners))
            return name + ": a disk with " + count + ": the one-patch disk template needs " + std::to_string(opt_.templates.disk.corners);
        } else if (g.kind == "pant") {
          if (c != 0 && c != size_t(opt_.templates.corner_loop.pant_leg_corners))
            return name + ": " + count + ": a pant loop with corners needs " + std::to_string(opt_.templates.corner_loop.pant_leg_corners) +
                   " (the four-cuboid's branch square has 4 nodes)";
        } else if (c != 0) {
          return name + ": " + count + ": no template puts corners on the loops of a region of kind " + g.kind;
        }
      }
    }
    return "";
  }

  // Corner loops (templates.h "corner-nodes"), in loop order: each corner becomes a node (one per
  // vertex), each piece of the loop between two corners a sharp arc (a side shared by two faces
  // once). Fixed order, so an instance (loops and corners matched) numbers them alike.
  void cornerNodes() {
    for (const MeshLoop& l : loops_) {
      if (!isCornerLoop(l)) continue;
      for (size_t k = 0; k < l.corners.size(); ++k) sideArc(l.vertices, l.corners[k], l.corners[(k + 1) % l.corners.size()], true);
    }
  }

  // The node at input vertex v (made on first use).
  int cornerNode(int v) {
    auto it = corner_node_.find(v);
    if (it != corner_node_.end()) return it->second;
    return corner_node_[v] = addNode(SurfacePoint::at_vertex(VertexHandle(v)), true);
  }

  // The arc along closed `loop` from vertex a to the next occurrence of b (after a), between
  // their corner nodes; skipped when that piece (either way round) is an arc already.
  void sideArc(const std::vector<int>& loop, int a, int b, bool sharp) {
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
  std::optional<std::string> directLayout(const FeatureRegions& regions) {
    if (regions.regions.size() != 1) return std::nullopt;
    const Region& g = regions.regions[0];
    if (loops_.empty() && g.kind == "genus-1-loops-0") return torus();
    if (loops_.size() != 1 || loops_[0].sharp || g.kind != "disk") return std::nullopt;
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
  std::string cornerPatch(const std::optional<DiskFrame>& frame) {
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
  std::string torus() {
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

  std::string pants(const FeatureRegions& regions, std::vector<char>& hub_used) {
    std::vector<std::string> names;  // describeRegions, with the cycles named
    for (size_t i = 0; i < regions.regions.size(); ++i) {
      const Region& g = regions.regions[i];
      std::string s = "region " + std::to_string(i) + ": " + g.kind + " (" +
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
      if (regions.regions[i].kind != "pant") continue;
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
      const std::string scheme = rec_ && k < rec_->pant_schemes.size() ? rec_->pant_schemes[k] : opt_.templates.pant.scheme;
      out_.record.pant_schemes.push_back(scheme);
      if (isCornerLoop(loops_[size_t(hub)])) {
        if (scheme != "four-cuboid") return names[order[k].second] + ": the " + scheme + " scheme has no corner-loop hub (four-cuboid has)";
        if (auto e = cornerHubPant(regions, g, *hl, hub, others, names[order[k].second]); !e.empty()) return e;
        continue;
      }
      if (scheme == "four-cuboid") {  // central cuboid here; its branches are annuli (annuli())
        FourCuboidOptions fo;
        fo.hub_square_level = opt_.templates.pant.hub_square_level;
        fo.construction = opt_.templates.pant.construction;
        const bool sh = isSharp(hub);
        auto fc = fourCuboid(P.mesh, hl->vertices, others[0]->vertices, others[1]->vertices, sh, fo);
        if (!fc) return names[order[k].second] + ": " + fc.error;
        std::array<int, 8> ids;
        for (int i = 0; i < 8; ++i) ids[i] = addNode(to_original(mesh_, regions.cut, g.patch, fc.value.nodes[i]), sh && i < 4);
        for (auto& a : fc.value.arcs)
          addArc(to_original(mesh_, regions.cut, g.patch, a.curve), ids[a.from], ids[a.to], sh && a.on_hub);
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

  // The four-cuboid of a pant whose hub is corner loop `hub` (pant_corner_hub.h): its corners
  // are the hub square's (their nodes exist: cornerNodes), the hub pieces its side arcs.
  std::string cornerHubPant(const FeatureRegions& regions, const Region& g, const RegionLoop& hl, int hub,
                            const std::vector<const RegionLoop*>& others, const std::string& name) {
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
  std::string cyclePant(const FeatureRegions& regions, const Region& g, size_t k, const std::string& name,
                        std::vector<char>& hub_used) {
    std::vector<int> candidates, cycles;
    if (rec_) {
      if (k >= rec_->pant_hubs.size() || rec_->pant_schemes[k] != "four-cuboid")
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
      out_.record.pant_schemes.push_back("four-cuboid");
      std::array<int, 8> ids;
      for (int i = 0; i < 8; ++i) ids[i] = addNode(to_original(mesh_, regions.cut, g.patch, best.fc.nodes[size_t(i)]), sh && i < 4);
      for (auto& a : best.fc.arcs) addArc(to_original(mesh_, regions.cut, g.patch, a.curve), ids[a.from], ids[a.to], sh && a.on_hub);
      return "";
    }
    return name + ": four-cuboid: " + errors;
  }

  std::string loopName(int id) const {
    if (id < 0) return "a loop of layout arcs";
    return "loop " + std::to_string(id) + (loops_[size_t(id)].sharp ? " (sharp curve)" : " (boundary)");
  }

  static bool isBoundaryLoop(const RegionLoop& l, const std::vector<MeshLoop>& loops) {
    return l.mesh_loop >= 0 && !loops[size_t(l.mesh_loop)].sharp;
  }

  // True if two of the points are closer than a quarter of the loop's length / their count.
  static bool landingsCrowded(const TriMesh& m, const std::vector<int>& loop, const std::vector<SurfacePoint>& points) {
    std::vector<Vec3> pts;
    for (int v : loop) pts.push_back(m.point(VertexHandle(v)));
    const double spacing = polylineMeasure(pts).second / double(std::max<size_t>(points.size(), 1));
    for (size_t i = 0; i < points.size(); ++i)
      for (size_t j = i + 1; j < points.size(); ++j)
        if ((position(m, points[i]) - position(m, points[j])).norm() < 0.25 * spacing) return true;
    return false;
  }

  // The reference's node directions of loop `id` (replay only); error if the record lacks them.
  Result<std::vector<Vec3>> recordedDirections(int id, size_t count) const {
    using R = Result<std::vector<Vec3>>;
    if (size_t(id) >= rec_->loop_directions.size() || rec_->loop_directions[size_t(id)].size() != count)
      return R::failure(loopName(id) + ": the layout records " +
                        std::to_string(size_t(id) < rec_->loop_directions.size() ? rec_->loop_directions[size_t(id)].size() : 0) +
                        " node directions for it, this annulus needs " + std::to_string(count) +
                        (rec_->loop_directions.empty() ? " (layout written before loop-node directions: rerun 'isoquad layout')" : ""));
    return R::success(rec_->loop_directions[size_t(id)]);
  }

  // Arcs (annulus_arcs.h) between near nodes `near_ids` and far points `far` of patch P; the far
  // points become new nodes unless `far_ids` names them; no far points: the arcs run straight
  // across and their ends are the new far nodes. On the reference the far points (and
  // `far_dirs`) are reordered so that far i pairs with near i (`in_order`: they are given so);
  // an instance pairs the same way.
  std::string arcsAcross(const CutMesh& cut, int patch, const std::vector<SurfacePoint>& near, const std::vector<int>& near_ids,
                         std::vector<SurfacePoint> far, std::vector<int> far_ids, std::vector<Vec3>* far_dirs,
                         const std::string& where, bool far_sharp = false, bool in_order = false) {
    const TriMesh& pm = cut.patches[size_t(patch)].mesh;
    AnnulusArcsOptions ao;
    for (int id : near_ids) ao.near_names.push_back("node " + std::to_string(id));
    for (size_t k = 0; k < far.size(); ++k)
      ao.far_names.push_back(far_ids.empty() ? "far node " + std::to_string(k) : "node " + std::to_string(far_ids[k]));
    ao.straight_across = far.empty();
    // An instance pairs as the reference did (far i with near i); so does the reference when
    // far i is where near i's gradient arc landed (`in_order`).
    ao.pair_in_order = (rec_ || in_order) && far_ids.empty();
    // Straight corner arcs (annulus_arcs.h) in the annuli of CAD faces with vertices: those
    // whose near loop holds a feature-graph corner (the plate's branch annuli; the casting's
    // sectors have none, and straight arcs there lowered SJ min from 0.52 to 0.36).
    const bool cad_vertex = std::any_of(near_ids.begin(), near_ids.end(), [&](int id) {
      return std::any_of(corner_node_.begin(), corner_node_.end(), [&](const auto& c) { return c.second == id; });
    });
    ao.straight_from.assign(near_ids.size(), cad_vertex);
    auto arcs = annulusArcs(pm, near, far, ao);
    if (!arcs) return where + ": " + arcs.error;
    if (ao.straight_across)
      for (const SurfaceCurve& c : arcs.value.arcs) far.push_back(c.points.back());
    const auto& partner = arcs.value.partner;
    if (far_ids.empty()) {
      for (size_t i = 0; i < partner.size(); ++i)
        if (rec_ && partner[i] != int(i))
          return where + ": the least-twist pairing of the loops' nodes differs from the reference's (node " +
                 std::to_string(near_ids[i]) + " pairs with far node " + std::to_string(partner[i]) + ", not " + std::to_string(i) + ")";
      std::vector<SurfacePoint> sorted;
      std::vector<Vec3> dirs;
      for (size_t i = 0; i < partner.size(); ++i) {
        sorted.push_back(far[size_t(partner[i])]);
        if (far_dirs) dirs.push_back((*far_dirs)[size_t(partner[i])]);
      }
      far = std::move(sorted);
      if (far_dirs) *far_dirs = std::move(dirs);
      for (auto& p : far) far_ids.push_back(addNode(to_original(mesh_, cut, patch, p), far_sharp));
      for (size_t i = 0; i < partner.size(); ++i)
        addArc(to_original(mesh_, cut, patch, arcs.value.arcs[i]), near_ids[i], far_ids[i], false);
      return "";
    }
    for (size_t i = 0; i < partner.size(); ++i)
      addArc(to_original(mesh_, cut, patch, arcs.value.arcs[i]), near_ids[i], far_ids[size_t(partner[i])], false);
    return "";
  }

  // Annuli after the pants (templates.h "gradient-arcs", extended): nodes on one loop and a
  // boundary loop opposite: far nodes by the loop-node rule (loop_nodes.h; on the reference at
  // the directions where the gradient arcs land), arcs by annulus_arcs.h. Nodes on neither
  // loop (an open cylinder): four nodes per loop by the rule, at the world axes projected into
  // the lower-id loop's plane. Nodes on both loops: arcs between them. A sharp far loop
  // without nodes (a hole's rim) gets its far nodes by the loop-node rule too, at the
  // directions where the reference's gradient arcs land (straight across in the annulus'
  // square map where two landings crowd; gradient arcs if the rim is not star-shaped).
  //
  // Corner transfer (paper, "Feature-aware cuboid decomposition"): the annuli are processed in
  // waves. Each wave cuts the mesh along everything so far, so nodes a processed neighbour
  // placed on a loop are loop points of the next wave's annuli and are respected (arcs between
  // the nodes of both loops, equal counts or a named error). Within a wave an annulus that
  // shares a mesh loop with one processed earlier in the wave waits for the next (its view of
  // that loop's nodes is stale). Order: by the ids of the nodes on its loops, deterministic.
  std::string annuli() {
    for (;;) {
      std::vector<SurfaceCurve> curves = out_.closed_sharp;
      for (auto& a : out_.arcs) curves.push_back(a.curve);
      auto regions = featureRegions(mesh_, loops_, curves);
      if (!regions) return regions.error;
      if (auto e = annuliWave(regions.value); e != "more") return e;
    }
  }

  // One wave of annuli(): "" when no annulus is left, "more" when some were processed, else an error.
  std::string annuliWave(const FeatureRegions& fr) {
    struct Job { std::vector<int> key; int region; std::array<std::vector<std::pair<int, int>>, 2> found; };
    std::vector<Job> jobs;
    std::string waiting;  // the first annulus with no node on either loop, no rule for it yet
    for (size_t i = 0; i < fr.regions.size(); ++i) {
      const Region& g = fr.regions[i];
      const Patch& P = fr.cut.patches[g.patch];
      if (g.kind == "disk") continue;  // a finished patch (four-cuboid pant); the embedding checks its corners
      if (g.kind != "annulus")
        return "after the pant rings, region " + std::to_string(i) + " (" + std::to_string(P.mesh.n_faces()) +
               " faces) is a " + g.kind + ", expected an annulus";
      Job job{{}, int(i), {}};
      for (size_t l = 0; l < 2; ++l) {
        for (int v : g.loops[l].vertices)
          for (size_t n = 0; n < out_.nodes.size(); ++n)
            if ((P.mesh.point(VertexHandle(v)) - position(mesh_, out_.nodes[n])).norm() <= tol_) job.found[l].emplace_back(int(n), v);
        std::sort(job.found[l].begin(), job.found[l].end());
        for (auto& s : job.found[l]) job.key.push_back(s.first);
      }
      if (job.key.empty()) {
        if (!isBoundaryLoop(g.loops[0], loops_) || !isBoundaryLoop(g.loops[1], loops_)) {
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
    if (jobs.empty()) return waiting;
    std::sort(jobs.begin(), jobs.end(), [](const Job& a, const Job& b) { return a.key < b.key; });
    std::vector<char> touched(loops_.size(), 0);
    for (const Job& job : jobs) {
      const Region& g = fr.regions[job.region];
      const Patch& P = fr.cut.patches[g.patch];
      const std::string where = "annulus region " + std::to_string(job.region) + " (" + loopName(g.loops[0].mesh_loop) +
                                " and " + loopName(g.loops[1].mesh_loop) + ")";
      bool stale = false;
      for (const RegionLoop& l : g.loops) stale = stale || (l.mesh_loop >= 0 && touched[size_t(l.mesh_loop)]);
      if (stale) continue;
      for (const RegionLoop& l : g.loops)
        if (l.mesh_loop >= 0) touched[size_t(l.mesh_loop)] = 1;
      if (!job.found[0].empty() && !job.found[1].empty()) {
        if (job.found[0].size() != job.found[1].size())
          return where + " has " + std::to_string(job.found[0].size()) + " nodes on one loop and " +
                 std::to_string(job.found[1].size()) + " on the other: arcs between them need equal counts (loops " +
                 loopName(g.loops[0].mesh_loop) + ", " + loopName(g.loops[1].mesh_loop) + ")";
        std::vector<SurfacePoint> pts[2];
        std::vector<int> ids[2];
        for (int l = 0; l < 2; ++l)
          for (auto [node, v] : job.found[l]) ids[l].push_back(node), pts[l].push_back(SurfacePoint::at_vertex(VertexHandle(v)));
        if (auto e = arcsAcross(fr.cut, g.patch, pts[0], ids[0], pts[1], ids[1], nullptr, where); !e.empty()) return e;
        continue;
      }
      std::vector<SurfacePoint> near;
      std::vector<int> near_ids;
      std::vector<Vec3> far_dirs;  // reference: initial directions of the far nodes
      int s = job.found[0].empty() ? 1 : 0;  // the loop with nodes
      if (job.found[0].empty() && job.found[1].empty()) {  // open cylinder: nodes by the rule on the lower-id loop
        s = g.loops[0].mesh_loop < g.loops[1].mesh_loop ? 0 : 1;
        const RegionLoop& rl = g.loops[size_t(s)];
        std::vector<Vec3> dirs;
        if (rec_) {
          auto d = recordedDirections(rl.mesh_loop, 4);
          if (!d) return where + ": " + d.error;
          dirs = d.value;
        } else {
          auto f = loopFrame(P.mesh, rl.vertices, loopName(rl.mesh_loop));
          if (!f) return where + ": " + f.error;
          dirs = loopAxisDirections(f.value);
        }
        auto pts = loopNodesFromDirections(P.mesh, rl.vertices, dirs, loopName(rl.mesh_loop));
        if (!pts) return where + ": " + pts.error;
        out_.record.loop_directions[size_t(rl.mesh_loop)] = dirs;
        near = pts.value;
        for (auto& p : near) near_ids.push_back(addNode(to_original(mesh_, fr.cut, g.patch, p), false));
        far_dirs = dirs;  // the other rim starts at the same world directions
      } else {
        for (auto [node, v] : job.found[size_t(s)]) near_ids.push_back(node), near.push_back(SurfacePoint::at_vertex(VertexHandle(v)));
      }
      const RegionLoop& start = g.loops[size_t(s)];
      const RegionLoop& other = g.loops[size_t(1 - s)];
      const bool far_rule = isBoundaryLoop(other, loops_);
      // A sharp mesh loop as far loop (a hole's rim): the far nodes at the world directions
      // where the reference's gradient arcs landed (recorded), so they land on corresponding
      // points across the family; arcs between the nodes by annulus_arcs.h.
      const bool sharp_far = !far_rule && other.mesh_loop >= 0 && size_t(other.mesh_loop) < loops_.size() &&
                             loops_[size_t(other.mesh_loop)].sharp;
      const bool sharp_recorded = sharp_far && rec_ && size_t(other.mesh_loop) < rec_->loop_directions.size() &&
                                  !rec_->loop_directions[size_t(other.mesh_loop)].empty();
      std::vector<SurfacePoint> landing;
      std::vector<SurfaceCurve> descents;
      if ((!far_rule && !sharp_recorded) || (!rec_ && far_dirs.empty())) {  // gradient arcs: the arcs themselves, or (reference) where they land
        auto h = harmonic_function(P.mesh, other.vertices, start.vertices);
        if (!h) return "annulus harmonic function: " + h.error;
        const auto& lv = start.vertices;
        for (auto [node, v] : job.found[size_t(s)]) {
          const size_t i = size_t(std::find(lv.begin(), lv.end(), v) - lv.begin());
          auto tr = descendFrom(P.mesh, h.value, lv, i);
          if (!tr) return "gradient arc from node " + std::to_string(node) + ": " + tr.error;
          const auto& pts = tr.value.curve.points;
          if (pts.size() < 2 || interpolate(P.mesh, h.value, pts.back()) > 1e-6)
            return "the gradient arc from node " + std::to_string(node) + " stopped before the annulus' other loop (" +
                   std::to_string(pts.size()) + " points, stop " + std::to_string(int(tr.value.stop)) + ", h = " +
                   std::to_string(pts.empty() ? 1.0 : interpolate(P.mesh, h.value, pts.back())) + ")";
          landing.push_back(pts.back());
          descents.push_back(std::move(tr.value.curve));
        }
      }
      // Gradient lines can converge (towards a concave stretch of the far loop): landings closer
      // than a quarter of the loop's mean node spacing would give (nearly) one node twice (the
      // casting: two on one vertex of a bolt hole's rim). Then the far nodes sit straight across
      // in the annulus' square map instead. Decided per instance, not recorded: either way the
      // annulus gets the same arcs and nodes, only their places differ.
      const bool crowded = !landing.empty() && landingsCrowded(P.mesh, other.vertices, landing);
      if (sharp_recorded || (sharp_far && !rec_ && !crowded)) {
        const std::string far_name = loopName(other.mesh_loop);
        std::vector<Vec3> dirs;
        if (rec_) {
          auto d = recordedDirections(other.mesh_loop, near.size());
          if (!d) return where + ": " + d.error;
          dirs = d.value;
        } else if (auto f = loopFrame(P.mesh, other.vertices, far_name)) {
          for (auto& p : landing) {
            auto d = loopDirection(f.value, position(P.mesh, p), far_name);
            if (!d) break;
            dirs.push_back(d.value);
          }
        }
        // Reference: a rim that is not star-shaped round its centroid keeps the gradient arcs (nothing recorded).
        auto far = dirs.size() == near.size() ? loopNodesFromDirections(P.mesh, other.vertices, dirs, far_name)
                                              : Result<std::vector<SurfacePoint>>::failure("no direction for every landing");
        if (far || rec_) {
          if (!far) return where + ": " + far.error;
          if (auto e = arcsAcross(fr.cut, g.patch, near, near_ids, far.value, {}, &dirs, where, true, true); !e.empty()) return e;
          out_.record.loop_directions[size_t(other.mesh_loop)] = dirs;
          continue;
        }
      }
      if (!far_rule) {  // a sharp far loop without nodes: the gradient arcs, landing where they land
        if (crowded) {
          if (auto e = arcsAcross(fr.cut, g.patch, near, near_ids, {}, {}, nullptr, where, true); !e.empty()) return e;
          continue;
        }
        const bool end_sharp = other.mesh_loop >= 0 && loops_[size_t(other.mesh_loop)].sharp;
        for (size_t i = 0; i < descents.size(); ++i) {
          const int end = addNode(to_original(mesh_, fr.cut, g.patch, landing[i]), end_sharp);
          addArc(to_original(mesh_, fr.cut, g.patch, descents[i]), near_ids[i], end, false);
        }
        continue;
      }
      const std::string far_name = loopName(other.mesh_loop);
      if (rec_) {
        auto d = recordedDirections(other.mesh_loop, near.size());
        if (!d) return where + ": " + d.error;
        far_dirs = d.value;
      } else if (far_dirs.empty()) {
        auto f = loopFrame(P.mesh, other.vertices, far_name);
        if (!f) return where + ": " + f.error;
        if (crowded) {  // as above; the directions of the straight-across nodes are recorded
          auto across = oppositeRimPoints(P.mesh, near);
          if (!across) return where + ": far nodes straight across: " + across.error;
          landing = std::move(across.value);
        }
        for (auto& p : landing) {
          auto d = loopDirection(f.value, position(P.mesh, p), far_name);
          if (!d) return where + ": " + d.error;
          far_dirs.push_back(d.value);
        }
      }
      auto far = loopNodesFromDirections(P.mesh, other.vertices, far_dirs, far_name);
      if (!far) return where + ": " + far.error;
      if (auto e = arcsAcross(fr.cut, g.patch, near, near_ids, far.value, {}, &far_dirs, where); !e.empty()) return e;
      out_.record.loop_directions[size_t(other.mesh_loop)] = far_dirs;
    }
    return "more";
  }

  TriMesh& mesh_;
  const DecomposeOptions& opt_;
  const DecompositionRecord* rec_;
  double tol_;
  std::vector<MeshLoop> loops_;
  std::vector<int> corners_;  // feature-graph corners of the input
  std::vector<SurfaceCurve> open_sharp_;  // its open sharp curves (corner to corner)
  std::map<int, int> corner_node_;        // input vertex -> node (cornerNode)
  std::set<std::vector<int>> sides_;      // arcs along loops between corners, as vertex lists (sideArc)
  size_t levels_used_ = 0;             // replay: pant_levels taken so far
  std::vector<SurfaceCurve> cycles_;  // loop L + k: cycle k of the pants decompositions, on the input
  std::set<int> cycle_square_;        // cycles that are a pant's hub square (their nodes are given to the other side)
  std::vector<Vec3> cycle_centroids_;
  std::vector<double> cycle_lengths_;
  std::vector<Vec3> cycle_areas_;   // vector area of cycle k as run on the input (handle_sides.h)
  std::vector<char> cycle_handle_;  // cycle k is a handle loop: its two sides are loops L + k and L + C + k
  LayoutCurves out_;
};

}  // namespace

Result<LayoutCurves> decomposeReference(TriMesh& mesh, const DecomposeOptions& options) {
  return Builder(mesh, options, nullptr).run();
}

Result<LayoutCurves> decomposeReplay(TriMesh& mesh, const DecomposeOptions& options, const DecompositionRecord& record) {
  return Builder(mesh, options, &record).run();
}

}  // namespace isoquad
