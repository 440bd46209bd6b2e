// Arcs across an annulus region between the nodes on its loops (templates.h "gradient-arcs",
// extended; annulus_arcs.h, loop_nodes.h) as a RegionLayout. Nodes on one loop and a boundary
// loop opposite: far nodes by the loop-node rule (on the reference at the directions where the
// gradient arcs land). Nodes on neither loop (an open cylinder): four nodes per loop by the
// rule, at the world axes projected into the lower-id loop's plane. Nodes on both loops: arcs
// between them. A sharp far loop without nodes (a hole's rim) gets its far nodes by the
// loop-node rule too, at the directions where the reference's gradient arcs land (straight
// across in the annulus' square map where two landings crowd; gradient arcs if the rim is not
// star-shaped). The builder runs it in waves (corner transfer, decompose_annuli.cpp).
#include "decompose/constructions.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "decompose/cuboid/annulus_arcs.h"
#include "decompose/cuboid/loop_nodes.h"
#include "surface/harmonic.h"
#include "surface/trace.h"

namespace isoquad {

namespace {

using OpenMesh::VertexHandle;

// Steepest descent of h from boundary vertex v. At a corner of the start loop (a ring end,
// where the region's angle at v is below AnnulusOptions::corner_wedge_deg) the continuous descent leaves
// along the wedge's bisector, but the discrete gradient of the first triangles there is
// dominated by the triangulation (some are flat: all corners on the loop). So from a corner
// the arc first runs straight along the bisector of (prev, v, next) for
// AnnulusOptions::bisector_run_edges edge lengths, then descends. Elsewhere it descends from v directly.
Result<Trace> descendFrom(const TriMesh& m, const std::vector<double>& h, const std::vector<int>& loop, size_t at,
                          const AnnulusOptions& o) {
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
  const bool corner = wedge < o.corner_wedge_deg * M_PI / 180.0;
  auto tr = trace_gradient(m, h, SurfacePoint::at_vertex(vh), to);
  if (!corner && (!tr || tr.value.curve.points.size() > 1)) return tr;
  // Edge lengths of v's star, or of the whole patch where the star is a sliver's (a node
  // inserted a hair from a vertex: a run of the sliver's width leaves the arc hugging one side).
  double edge = 0;
  for (double l : star) edge += l;
  edge /= double(std::max<size_t>(star.size(), 1));
  const double mean_edge = corner ? meanEdgeLength(m) : 0.0;
  const double run = corner ? o.bisector_run_edges * std::max(edge, mean_edge) : 0.0;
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


bool isBoundaryLoopOf(const RegionLoop& l, const std::vector<MeshLoop>& loops) {
  return l.mesh_loop >= 0 && !loops[size_t(l.mesh_loop)].sharp;
}

// True if two of the points are closer than `fraction` of the loop's length / their count.
bool landingsCrowded(const TriMesh& m, const std::vector<int>& loop, const std::vector<SurfacePoint>& points, double fraction) {
  const double spacing = loopShape(m, loop).length / double(std::max<size_t>(points.size(), 1));
  for (size_t i = 0; i < points.size(); ++i)
    for (size_t j = i + 1; j < points.size(); ++j)
      if ((position(m, points[i]) - position(m, points[j])).norm() < fraction * spacing) return true;
  return false;
}

// One annulus laid out: the pieces grow as the rules run; node ids are those the builder will
// give (existing nodes keep theirs, new ones follow in.first_new_node), so messages name them.
struct AnnulusBuild {
  const RegionInput& in;
  const TriMesh& pm;
  const Region& g;
  const DecompositionRecord* rec;
  const std::vector<std::vector<std::pair<int, int>>>& found;
  const std::string& where;
  RegionPieces out;
  std::map<int, int> piece_of;  // node id -> index into out.nodes
  int next_id;

  explicit AnnulusBuild(const RegionInput& i)
      : in(i), pm(i.patch()), g(*i.region), rec(i.reference), found(i.loop_nodes), where(i.name), next_id(i.first_new_node) {}

  int newNode(const SurfacePoint& p, bool sharp) {
    piece_of[next_id] = out.node({p, sharp});
    return next_id++;
  }
  int pieceOf(int id) {
    if (auto it = piece_of.find(id); it != piece_of.end()) return it->second;
    PieceNode n;
    n.existing = id;
    return piece_of[id] = out.node(n);
  }
  void addArc(const SurfaceCurve& c, int from, int to, bool sharp) { out.arcs.push_back({c, pieceOf(from), pieceOf(to), sharp}); }
  bool isBoundaryLoop(const RegionLoop& l) const { return isBoundaryLoopOf(l, *in.loops); }

  // The reference's node directions of loop `id` (replay only); error if the record lacks them.
  Result<std::vector<Vec3>> recordedDirections(int id, size_t count) const {
    using R = Result<std::vector<Vec3>>;
    if (size_t(id) >= rec->loop_directions.size() || rec->loop_directions[size_t(id)].size() != count)
      return R::failure(in.loopName(id) + ": the layout records " +
                        std::to_string(size_t(id) < rec->loop_directions.size() ? rec->loop_directions[size_t(id)].size() : 0) +
                        " node directions for it, this annulus needs " + std::to_string(count) +
                        (rec->loop_directions.empty() ? " (layout written before loop-node directions: rerun 'isoquad layout')" : ""));
    return R::success(rec->loop_directions[size_t(id)]);
  }

  // Arcs (annulus_arcs.h) between near nodes `near_ids` and far points `far`; the far points
  // become new nodes unless `far_ids` names them; no far points: the arcs run straight across
  // and their ends are the new far nodes. On the reference the far points (and `far_dirs`) are
  // reordered so that far i pairs with near i (`in_order`: they are given so); an instance
  // pairs the same way.
  Status arcsAcross(const std::vector<SurfacePoint>& near, const std::vector<int>& near_ids, std::vector<SurfacePoint> far,
                    std::vector<int> far_ids, std::vector<Vec3>* far_dirs, const std::string& where, bool far_sharp = false,
                    bool in_order = false) {
    AnnulusArcsOptions ao;
    for (int id : near_ids) ao.near_names.push_back("node " + std::to_string(id));
    for (size_t k = 0; k < far.size(); ++k)
      ao.far_names.push_back(far_ids.empty() ? "far node " + std::to_string(k) : "node " + std::to_string(far_ids[k]));
    ao.straight_across = far.empty();
    // An instance pairs as the reference did (far i with near i); so does the reference when
    // far i is where near i's gradient arc landed (`in_order`).
    ao.pair_in_order = (rec || in_order) && far_ids.empty();
    // Straight corner arcs (annulus_arcs.h) in the annuli of CAD faces with vertices: those
    // whose near loop holds a feature-graph corner (a face's corner, where the gradient arcs
    // leave along the triangulation; elsewhere they follow the harmonic field, which keeps
    // quads square better than straight arcs do).
    const bool cad_vertex = std::any_of(near_ids.begin(), near_ids.end(), [&](int id) { return in.corner_nodes.count(id) > 0; });
    ao.straight_from.assign(near_ids.size(), cad_vertex);
    auto arcs = annulusArcs(pm, near, far, ao);
    if (!arcs) return Status::failure(where + ": " + arcs.error);
    if (ao.straight_across)
      for (const SurfaceCurve& c : arcs.value.arcs) far.push_back(c.points.back());
    const auto& partner = arcs.value.partner;
    if (far_ids.empty()) {
      for (size_t i = 0; i < partner.size(); ++i)
        if (rec && partner[i] != int(i))
          return Status::failure(where + ": the least-twist pairing of the loops' nodes differs from the reference's (node " +
                                 std::to_string(near_ids[i]) + " pairs with far node " + std::to_string(partner[i]) + ", not " +
                                 std::to_string(i) + ")");
      std::vector<SurfacePoint> sorted;
      std::vector<Vec3> dirs;
      for (size_t i = 0; i < partner.size(); ++i) {
        sorted.push_back(far[size_t(partner[i])]);
        if (far_dirs) dirs.push_back((*far_dirs)[size_t(partner[i])]);
      }
      far = std::move(sorted);
      if (far_dirs) *far_dirs = std::move(dirs);
      for (auto& p : far) far_ids.push_back(newNode(p, far_sharp));
      for (size_t i = 0; i < partner.size(); ++i) addArc(arcs.value.arcs[i], near_ids[i], far_ids[i], false);
      return Status::success({});
    }
    for (size_t i = 0; i < partner.size(); ++i) addArc(arcs.value.arcs[i], near_ids[i], far_ids[size_t(partner[i])], false);
    return Status::success({});
  }

  Status run() {
    if (!found[0].empty() && !found[1].empty()) {
      if (found[0].size() != found[1].size())
        return Status::failure(where + " has " + std::to_string(found[0].size()) + " nodes on one loop and " +
               std::to_string(found[1].size()) + " on the other: arcs between them need equal counts (loops " +
               in.loopName(g.loops[0].mesh_loop) + ", " + in.loopName(g.loops[1].mesh_loop) + ")");
      std::vector<SurfacePoint> pts[2];
      std::vector<int> ids[2];
      for (int l = 0; l < 2; ++l)
        for (auto [node, v] : found[l]) ids[l].push_back(node), pts[l].push_back(SurfacePoint::at_vertex(VertexHandle(v)));
      if (auto e = arcsAcross(pts[0], ids[0], pts[1], ids[1], nullptr, where); !e) return e;
      return Status::success({});
    }
    std::vector<SurfacePoint> near;
    std::vector<int> near_ids;
    std::vector<Vec3> far_dirs;  // reference: initial directions of the far nodes
    int s = found[0].empty() ? 1 : 0;  // the loop with nodes
    if (found[0].empty() && found[1].empty()) {  // open cylinder: nodes by the rule on the lower-id loop
      s = g.loops[0].mesh_loop < g.loops[1].mesh_loop ? 0 : 1;
      const RegionLoop& rl = g.loops[size_t(s)];
      std::vector<Vec3> dirs;
      if (rec) {
        auto d = recordedDirections(rl.mesh_loop, 4);
        if (!d) return Status::failure(where + ": " + d.error);
        dirs = d.value;
      } else {
        auto f = loopFrame(pm, rl.vertices, in.loopName(rl.mesh_loop));
        if (!f) return Status::failure(where + ": " + f.error);
        dirs = loopAxisDirections(f.value);
      }
      auto pts = loopNodesFromDirections(pm, rl.vertices, dirs, in.loopName(rl.mesh_loop));
      if (!pts) return Status::failure(where + ": " + pts.error);
      out.loop_directions.emplace_back(rl.mesh_loop, dirs);
      near = pts.value;
      for (auto& p : near) near_ids.push_back(newNode(p, false));
      far_dirs = dirs;  // the other rim starts at the same world directions
    } else {
      for (auto [node, v] : found[size_t(s)]) near_ids.push_back(node), near.push_back(SurfacePoint::at_vertex(VertexHandle(v)));
    }
    const RegionLoop& start = g.loops[size_t(s)];
    const RegionLoop& other = g.loops[size_t(1 - s)];
    const bool far_rule = isBoundaryLoop(other);
    // A sharp mesh loop as far loop (a hole's rim): the far nodes at the world directions
    // where the reference's gradient arcs landed (recorded), so they land on corresponding
    // points across the family; arcs between the nodes by annulus_arcs.h.
    const bool sharp_far = !far_rule && other.mesh_loop >= 0 && size_t(other.mesh_loop) < in.loops->size() &&
                           (*in.loops)[size_t(other.mesh_loop)].sharp;
    const bool sharp_recorded = sharp_far && rec && size_t(other.mesh_loop) < rec->loop_directions.size() &&
                                !rec->loop_directions[size_t(other.mesh_loop)].empty();
    std::vector<SurfacePoint> landing;
    std::vector<SurfaceCurve> descents;
    if ((!far_rule && !sharp_recorded) || (!rec && far_dirs.empty())) {  // gradient arcs: the arcs themselves, or (reference) where they land
      auto h = harmonic_function(pm, other.vertices, start.vertices);
      if (!h) return Status::failure("annulus harmonic function: " + h.error);
      const auto& lv = start.vertices;
      for (auto [node, v] : found[size_t(s)]) {
        const size_t i = size_t(std::find(lv.begin(), lv.end(), v) - lv.begin());
        auto tr = descendFrom(pm, h.value, lv, i, in.options->annulus);
        if (!tr) return Status::failure("gradient arc from node " + std::to_string(node) + ": " + tr.error);
        const auto& pts = tr.value.curve.points;
        if (pts.size() < 2 || interpolate(pm, h.value, pts.back()) > 1e-6)
          return Status::failure("the gradient arc from node " + std::to_string(node) + " stopped before the annulus' other loop (" +
                 std::to_string(pts.size()) + " points, stop " + std::to_string(int(tr.value.stop)) + ", h = " +
                 std::to_string(pts.empty() ? 1.0 : interpolate(pm, h.value, pts.back())) + ")");
        landing.push_back(pts.back());
        descents.push_back(std::move(tr.value.curve));
      }
    }
    // Gradient lines can converge (towards a concave stretch of the far loop): landings closer
    // than AnnulusOptions::crowded_landing of the loop's mean node spacing would give (nearly)
    // one node twice (two on one vertex of a hole's rim). Then the far nodes sit straight across
    // in the annulus' square map instead. Decided per instance, not recorded: either way the
    // annulus gets the same arcs and nodes, only their places differ.
    const bool crowded = !landing.empty() && landingsCrowded(pm, other.vertices, landing, in.options->annulus.crowded_landing);
    if (sharp_recorded || (sharp_far && !rec && !crowded)) {
      const std::string far_name = in.loopName(other.mesh_loop);
      std::vector<Vec3> dirs;
      if (rec) {
        auto d = recordedDirections(other.mesh_loop, near.size());
        if (!d) return Status::failure(where + ": " + d.error);
        dirs = d.value;
      } else if (auto f = loopFrame(pm, other.vertices, far_name)) {
        for (auto& p : landing) {
          auto d = loopDirection(f.value, position(pm, p), far_name);
          if (!d) break;
          dirs.push_back(d.value);
        }
      }
      // Reference: a rim that is not star-shaped round its centroid keeps the gradient arcs (nothing recorded).
      auto far = dirs.size() == near.size() ? loopNodesFromDirections(pm, other.vertices, dirs, far_name)
                                            : Result<std::vector<SurfacePoint>>::failure("no direction for every landing");
      if (far || rec) {
        if (!far) return Status::failure(where + ": " + far.error);
        if (auto e = arcsAcross(near, near_ids, far.value, {}, &dirs, where, true, true); !e) return e;
        out.loop_directions.emplace_back(other.mesh_loop, dirs);
        return Status::success({});
      }
    }
    if (!far_rule) {  // a sharp far loop without nodes: the gradient arcs, landing where they land
      if (crowded) {
        if (auto e = arcsAcross(near, near_ids, {}, {}, nullptr, where, true); !e) return e;
        return Status::success({});
      }
      const bool end_sharp = other.mesh_loop >= 0 && (*in.loops)[size_t(other.mesh_loop)].sharp;
      for (size_t i = 0; i < descents.size(); ++i) {
        const int end = newNode(landing[i], end_sharp);
        addArc(descents[i], near_ids[i], end, false);
      }
      return Status::success({});
    }
    const std::string far_name = in.loopName(other.mesh_loop);
    if (rec) {
      auto d = recordedDirections(other.mesh_loop, near.size());
      if (!d) return Status::failure(where + ": " + d.error);
      far_dirs = d.value;
    } else if (far_dirs.empty()) {
      auto f = loopFrame(pm, other.vertices, far_name);
      if (!f) return Status::failure(where + ": " + f.error);
      if (crowded) {  // as above; the directions of the straight-across nodes are recorded
        auto across = oppositeRimPoints(pm, near);
        if (!across) return Status::failure(where + ": far nodes straight across: " + across.error);
        landing = std::move(across.value);
      }
      for (auto& p : landing) {
        auto d = loopDirection(f.value, position(pm, p), far_name);
        if (!d) return Status::failure(where + ": " + d.error);
        far_dirs.push_back(d.value);
      }
    }
    auto far = loopNodesFromDirections(pm, other.vertices, far_dirs, far_name);
    if (!far) return Status::failure(where + ": " + far.error);
    if (auto e = arcsAcross(near, near_ids, far.value, {}, &far_dirs, where); !e) return e;
    out.loop_directions.emplace_back(other.mesh_loop, far_dirs);
    return Status::success({});
  }
};

class AnnulusArcsLayout final : public RegionLayout {
 public:
  ConstructionInfo info() const override {
    return {"annulus arcs", "Cuboid decomposition templates: branch cuboids; Feature-aware cuboid decomposition: corner transfer", true};
  }
  Result<RegionPieces> layout(const RegionInput& in) const override {
    AnnulusBuild b(in);
    if (auto s = b.run(); !s) return Result<RegionPieces>::failure(s.error, s.code);
    return Result<RegionPieces>::success(std::move(b.out));
  }
};

}  // namespace

const RegionLayout& annulusArcsLayout() {
  static const AnnulusArcsLayout c;
  return c;
}

}  // namespace isoquad
