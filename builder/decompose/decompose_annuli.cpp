// The annuli of a decomposition, in waves: gradient arcs, loop-node rule, arcs between given
// nodes (corner transfer; decompose_builder.h); faces split where a neighbour's lines end.
#include "decompose/decompose_builder.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "decompose/annulus_arcs.h"
#include "decompose/loop_nodes.h"
#include "surface/harmonic.h"
#include "surface/trace.h"

namespace isoquad::detail {

using OpenMesh::VertexHandle;

namespace {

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
  double wedge = 0;
  std::vector<double> star;
  for (auto hh : m.voh_range(vh)) {
    star.push_back(m.calc_edge_length(hh));
    if (m.face_handle(hh).is_valid()) {
      Vec3 a = m.point(m.to_vertex_handle(hh)) - p, b = m.point(m.to_vertex_handle(m.next_halfedge_handle(hh))) - p;
      wedge += std::acos(std::clamp(a.dot(b) / (a.norm() * b.norm()), -1.0, 1.0));
    }
  }
  const bool corner = wedge < 150.0 * M_PI / 180.0;
  auto tr = trace_gradient(m, h, SurfacePoint::at_vertex(vh), to);
  if (!corner && (!tr || tr.value.curve.points.size() > 1)) return tr;
  // Two edge lengths: of v's star, or of the whole patch where the star is a sliver's (a node
  // inserted a hair from a vertex: casting, a 0.26 mm run left the arc hugging one side).
  double edge = 0;
  for (double l : star) edge += l;
  edge /= double(std::max<size_t>(star.size(), 1));
  const double mean_edge = corner ? meanEdgeLength(m) : 0.0;
  const double run = corner ? 2.0 * std::max(edge, mean_edge) : 0.0;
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

}  // namespace

bool Builder::isBoundaryLoop(const RegionLoop& l, const std::vector<MeshLoop>& loops) {
  return l.mesh_loop >= 0 && !loops[size_t(l.mesh_loop)].sharp;
}

// True if two of the points are closer than a quarter of the loop's length / their count.
bool Builder::landingsCrowded(const TriMesh& m, const std::vector<int>& loop, const std::vector<SurfacePoint>& points) {
  const double spacing = loopShape(m, loop).length / double(std::max<size_t>(points.size(), 1));
  for (size_t i = 0; i < points.size(); ++i)
    for (size_t j = i + 1; j < points.size(); ++j)
      if ((position(m, points[i]) - position(m, points[j])).norm() < 0.25 * spacing) return true;
  return false;
}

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

// The reference's node directions of loop `id` (replay only); error if the record lacks them.
Result<std::vector<Vec3>> Builder::recordedDirections(int id, size_t count) const {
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
std::string Builder::arcsAcross(const CutMesh& cut, int patch, const std::vector<SurfacePoint>& near, const std::vector<int>& near_ids,
                       std::vector<SurfacePoint> far, std::vector<int> far_ids, std::vector<Vec3>* far_dirs,
                       const std::string& where, bool far_sharp, bool in_order) {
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
// A face (disk region) whose rim carries more nodes than its 4 corners (a corner-grid face's
// lines reach it) is split in the same waves (splitCornerPatch).
std::string Builder::annuli() {
  for (;;) {
    std::vector<SurfaceCurve> curves = out_.closed_sharp;
    for (auto& a : out_.arcs) curves.push_back(a.curve);
    auto regions = featureRegions(mesh_, loops_, curves);
    if (!regions) return regions.error;
    if (auto e = annuliWave(regions.value); e != "more") return e;
  }
}

// One wave of annuli(): "" when no annulus is left, "more" when some were processed, else an error.
std::string Builder::annuliWave(const FeatureRegions& fr) {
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
      if (auto e = splitCornerPatch(fr.cut, g.patch, g.loops[0].vertices, found, "disk region " + std::to_string(i)); !e.empty()) return e;
      split = true;
      continue;
    }
    if (!g.kind.is(RegionClass::Annulus))
      return "after the pant rings, region " + std::to_string(i) + " (" + std::to_string(P.mesh.n_faces()) +
             " faces) is a " + g.kind.name() + ", expected an annulus";
    Job job{{}, int(i), {}};
    for (size_t l = 0; l < 2; ++l) {
      job.found[l] = nodesOnLoop(P.mesh, g.loops[l].vertices);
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
  if (jobs.empty()) return split ? "more" : waiting;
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

}  // namespace isoquad::detail
