// The reference's layout curves carried onto an instance through region-wise disk maps.
#include "transport/transport.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>

#include "transport/arc_fairing.h"
#include "transport/chart_relax.h"
#include "transport/loop_map.h"
#include "transport/map_energy.h"
#include "transport/region_chart.h"
#include "transport/region_set.h"
#include "transport/ring_twist.h"

namespace isoquad {

using transport::CutPath;
using transport::LoopMap;
using transport::RegionChart;
using transport::RegionSet;

struct TransportSource {
  DecomposeOptions options;
  transport::RelaxOptions relax;  // the instance maps' relaxation
  bool turn_by_shape = false;     // corner-free loops (and the disks they bound) turn by shape (loop_map.h, ring_twist.h)
  DecompositionRecord record;
  RegionSet regions;
  std::vector<std::vector<CutPath>> paths;  // per region
  std::vector<RegionChart> charts;          // per region
  std::vector<transport::LoopAnchors> anchors;  // per loop: corners and cut ends on the reference
  std::vector<std::vector<Vec3>> loop_samples;  // per loop, for the initial rotation
  std::vector<Vec3> loop_centres;               // per loop, the samples' mean
  std::vector<std::vector<Vec3>> loop_corners;  // per loop, its corners' positions
  struct Node {
    int loop = -1;  // on a loop: its arc length there
    double s = 0;
    int region = -1;  // else: the region and its uv
    Eigen::Vector2d uv{0, 0};
    transport::BoundaryPlace place;  // on the region's cut (its disk's boundary), where
  };
  struct Segment {
    int region = -1;
    Eigen::Vector2d a, b;
    transport::BoundaryPlace pa, pb;  // where a and b lie on the disk's boundary (cut side, loop), if they do
  };
  struct Arc {
    int from = -1, to = -1;
    bool sharp = false;
    int loop = -1, dir = 0;  // along a loop: which, and which way
    double s_from = 0, s_to = 0;  // along a loop: its ends' arc lengths on that loop
    std::vector<Segment> segments;
  };
  std::vector<Node> nodes;
  std::vector<char> node_sharp;
  std::vector<Arc> arcs;
  std::vector<int> closed_sharp;  // loop ids
  std::vector<double> fair_width;  // per region: the reference disk's mean edge length (arc_fairing.h)
};

namespace {

// Width (sigma) of the arc fairing in mean edge lengths of the coarser of the two meshes
// (arc_fairing.h): the map's kinks sit at the edges of either mesh, a few edges apart; a
// Gaussian of two edge lengths leaves under 1 % of a wiggle four edges long and 82 % of one
// twenty edges long.
constexpr double kFairWidth = 2.0;

// The loop that every point of c lies along, consecutive points one loop edge apart at most;
// -1 when c leaves every loop.
int loopOfCurve(const TriMesh& mesh, const RegionSet& s, const SurfaceCurve& c) {
  for (size_t k = 0; k < s.params.size(); ++k) {
    const auto& P = s.params[k];
    const double n = double(P.vertices.size());
    bool along = c.points.size() >= 2;
    double last = -1;
    for (size_t i = 0; i < c.points.size() && along; ++i) {
      const double pos = loopPosition(mesh, P.at, P.vertices.size(), c.points[i]);
      if (pos < 0) along = false;
      else if (i) {
        double d = std::fmod(pos - last + 1.5 * n, n) - 0.5 * n;
        if (std::abs(d) > 1 + 1e-9) along = false;
      }
      last = pos;
    }
    if (along) return int(k);
  }
  return -1;
}

// Returns the loop a node lies on (and its arc length), -1 when it is inside a region.
int loopOfPoint(const TriMesh& mesh, const RegionSet& s, const SurfacePoint& p, double& at) {
  for (size_t k = 0; k < s.params.size(); ++k)
    if (double a = transport::arcLength(mesh, s.params[k], p); a >= 0) return at = a, int(k);
  return -1;
}

// A face of the region set holding p (any, for a point on an edge or vertex).
int faceOf(const TriMesh& mesh, const SurfacePoint& p) {
  auto f = incident_faces(mesh, p);
  return f.empty() ? -1 : f.front().idx();
}

// Where reference point p lies for the maps: on a loop (its arc length there), else in a
// region's disk (its uv, and its place when that is on the disk's boundary).
Result<TransportSource::Node> referencePlace(const TransportSource& src, const TriMesh& reference, const SurfacePoint& p) {
  TransportSource::Node node;
  node.loop = loopOfPoint(reference, src.regions, p, node.s);
  if (node.loop >= 0) return Result<TransportSource::Node>::success(node);
  const int f = faceOf(reference, p);
  node.region = f < 0 ? -1 : src.regions.face_region[size_t(f)];
  if (node.region < 0) return Result<TransportSource::Node>::failure("it lies in no region");
  node.uv = transport::chartUv(reference, src.charts[size_t(node.region)], p, f);
  node.place = transport::placeAt(src.charts[size_t(node.region)], node.uv);
  return Result<TransportSource::Node>::success(node);
}

}  // namespace

Result<std::shared_ptr<const TransportSource>> prepareTransport(TriMesh& reference, const LayoutCurves& curves,
                                                                const DecomposeOptions& options, const std::string& map_strain,
                                                                const std::string& loop_turn) {
  using R = Result<std::shared_ptr<const TransportSource>>;
  if (!knownMapStrain(map_strain)) return R::failure("transport: unknown map strain \"" + map_strain + "\" (known: l2, l1)");
  if (!knownLoopTurn(loop_turn)) return R::failure("transport: unknown loop turn \"" + loop_turn + "\" (known: position, shape)");
  auto src = std::make_shared<TransportSource>();
  src->options = options;
  src->relax = transport::relaxOptionsFor(map_strain);
  src->turn_by_shape = loop_turn == "shape";
  src->record = curves.record;
  auto rs = transport::regionSet(reference, options.features, nullptr);
  if (!rs) return R::failure("transport: " + rs.error);
  src->regions = std::move(rs.value);
  RegionSet& S = src->regions;
  for (size_t r = 0; r < S.regions.size(); ++r) {
    const RegionKind& kind = S.split.regions[r].kind;
    if (kind.is(RegionClass::Sphere) || kind.is(RegionClass::Genus))
      return R::failure("transport: " + S.regions[r].name + ": regions of kind " + kind.name() + " are not mapped yet (genus-0 regions with loops only)");
    for (int k : S.regions[r].loops)
      if (k < 0) return R::failure("transport: " + S.regions[r].name + ": a loop follows no boundary or sharp curve");
    auto p = transport::referenceCutEnds(S, int(r));
    if (!p) return R::failure("transport: " + p.error);
    src->paths.push_back(std::move(p.value));
  }
  src->anchors = transport::referenceAnchors(S, src->paths);
  for (size_t r = 0; r < S.regions.size(); ++r) {
    auto c = transport::chartBetween(reference, S, int(r), src->paths[r]);
    if (!c) return R::failure("transport: " + c.error);
    transport::tauByLength(c.value);
    if (auto m = transport::mapToCircle(c.value); !m) return R::failure("transport: " + S.regions[r].name + ": " + m.error);
    if (!c.value.flipped.empty())
      return R::failure("transport: " + S.regions[r].name + ": " + std::to_string(c.value.flipped.size()) + " triangles flip in the reference's disk map");
    src->fair_width.push_back(meanEdgeLength(*c.value.disk));
    src->charts.push_back(std::move(c.value));
  }
  for (const auto& P : S.params) {
    src->loop_centres.emplace_back();
    src->loop_samples.push_back(transport::loopSamples(reference, P, &src->loop_centres.back()));
    src->loop_corners.emplace_back();
    for (int c : P.corners) src->loop_corners.back().push_back(reference.point(OpenMesh::VertexHandle(P.vertices[size_t(c)])));
  }
  // The layout, in the reference's loops and disk coordinates.
  for (size_t n = 0; n < curves.nodes.size(); ++n) {
    auto node = referencePlace(*src, reference, curves.nodes[n]);
    if (!node) return R::failure("transport: layout node " + std::to_string(n) + " lies in no region");
    src->nodes.push_back(node.value);
  }
  src->node_sharp = curves.node_sharp;
  for (size_t a = 0; a < curves.arcs.size(); ++a) {
    const CurveArc& ca = curves.arcs[a];
    TransportSource::Arc arc;
    arc.from = ca.from, arc.to = ca.to, arc.sharp = ca.sharp;
    arc.loop = loopOfCurve(reference, S, ca.curve);
    if (arc.loop >= 0) {
      const auto& P = S.params[size_t(arc.loop)];
      const double s0 = transport::arcLength(reference, P, ca.curve.points[0]);
      const double s1 = transport::arcLength(reference, P, ca.curve.points[1]);
      arc.dir = std::fmod(s1 - s0 + 1.5 * P.length, P.length) - 0.5 * P.length > 0 ? 1 : -1;
      arc.s_from = transport::arcLength(reference, P, curves.nodes[size_t(ca.from)]);
      arc.s_to = transport::arcLength(reference, P, curves.nodes[size_t(ca.to)]);
      if (arc.s_from < 0 || arc.s_to < 0) return R::failure("transport: layout arc " + std::to_string(a) + " runs along a loop its nodes are not on");
    } else {
      const auto& pts = ca.curve.points;
      for (size_t i = 0; i + 1 < pts.size(); ++i) {
        const auto f = common_face(reference, pts[i], pts[i + 1]);
        if (!f.is_valid())
          return R::failure("transport: layout arc " + std::to_string(a) + ": points " + std::to_string(i) + " and " + std::to_string(i + 1) + " share no face");
        const int region = S.face_region[size_t(f.idx())];
        const RegionChart& C = src->charts[size_t(region)];
        const auto pieces = transport::chartSegments(reference, C, pts[i], pts[i + 1], f.idx());
        if (pieces.empty())
          return R::failure("transport: layout arc " + std::to_string(a) + ": points " + std::to_string(i) + " and " + std::to_string(i + 1) + " have no image in their region's disk");
        for (const auto& piece : pieces) {
          TransportSource::Segment g;
          g.region = region;
          g.a = piece[0], g.b = piece[1];
          g.pa = transport::placeAt(C, g.a);
          g.pb = transport::placeAt(C, g.b);
          arc.segments.push_back(g);
        }
      }
    }
    src->arcs.push_back(std::move(arc));
  }
  for (const SurfaceCurve& c : curves.closed_sharp) {
    const int k = loopOfCurve(reference, S, c);
    if (k < 0) return R::failure("transport: a closed sharp curve of the layout follows no loop");
    src->closed_sharp.push_back(k);
  }
  return R::success(src);
}

namespace {

// The curve's end replaced by (or, when they share no face, joined to) the node. Of the last few
// points, the earliest that shares a face with the node is joined to it straight (inside that
// face): a piece read back off a disk can reach a loop a hair beside its node and would then
// run along the loop to it, a curve on the loop that the cut reads as a junction there.
void attachEnd(const TriMesh& mesh, SurfaceCurve& c, const SurfacePoint& node, bool front) {
  auto& p = c.points;
  if (p.empty()) return p.push_back(node);
  if (front) std::reverse(p.begin(), p.end());
  constexpr size_t kWindow = 4;  // points near the end that may be such a detour
  size_t keep = p.size();        // p[0, keep) stays, then the node
  // From the far end itself (j = 0) when the curve is that short: an arc within one face beside
  // its node, read back as a point a hair along the node's edge, would else end with a piece
  // along that edge, which the cut cannot insert.
  for (size_t j = p.size() > kWindow ? p.size() - kWindow : 0; j < p.size(); ++j) {
    if (j == 0) {
      if (p.size() > 1 && common_face(mesh, node, p[0]).is_valid() && !same_point(mesh, node, p[0], 1e-6)) { keep = 1; break; }
      continue;
    }
    if (same_point(mesh, node, p[j], 1e-6)) { keep = j; break; }
    if (j + 1 < p.size() && common_face(mesh, node, p[j]).is_valid()) { keep = j + 1; break; }
  }
  p.resize(keep);
  if (p.empty() || !same_point(mesh, node, p.back(), 1e-6)) p.push_back(node);
  else p.back() = node;
  if (front) std::reverse(p.begin(), p.end());
}

// Removes reversals along an edge: a point on an edge between two others on it that lies not
// between them (an arc running along a cut or an edge, read back piece by piece, can step a hair
// past a point and come back). The cut would walk that spur on one side of the arc only, and
// the two sides of the arc would differ.
void dropEdgeReversals(SurfaceCurve& c) {
  auto& p = c.points;
  for (size_t i = 1; i + 1 < p.size();) {
    const SurfacePoint &a = p[i - 1], &b = p[i], &d = p[i + 1];
    const bool one_edge = a.is_edge() && b.is_edge() && d.is_edge() && a.index == b.index && b.index == d.index;
    if (one_edge && (b.t - a.t) * (d.t - b.t) < 0) {
      p.erase(p.begin() + long(i));
      i = std::max<size_t>(1, i - 1);
    } else {
      ++i;
    }
  }
}

// Appends q to the curve unless it is the last point again.
bool append(const TriMesh& mesh, SurfaceCurve& c, SurfacePoint q) {
  // Crossings a hair from a vertex (the two sides of a cut at a path vertex) become the vertex,
  // or two edge points beside it would share no face.
  q = canonical(mesh, q, 1e-6);
  if (!c.points.empty() && same_point(mesh, c.points.back(), q, 1e-7)) {
    // The same point twice (a piece's end, the next piece's start; a crossing a hair from a
    // face point): keep the one on the lower element, which touches more faces.
    if (int(q.kind) < int(c.points.back().kind)) c.points.back() = q;
    return true;
  }
  if (!c.points.empty() && !common_face(mesh, c.points.back(), q).is_valid()) {
    // Two crossings at one vertex, a hair off it on two of its edges: the vertex stands for both.
    const SurfacePoint p = c.points.back();
    const Vec3 xp = position(mesh, p), xq = position(mesh, q);
    for (auto f : incident_faces(mesh, p))
      for (auto v : mesh.fv_range(f)) {
        const double tiny = 1e-4 * mesh.calc_edge_length(mesh.halfedge_handle(f));
        if ((mesh.point(v) - xp).norm() > tiny || (mesh.point(v) - xq).norm() > tiny) continue;
        c.points.back() = SurfacePoint::at_vertex(v);
        if (!same_point(mesh, c.points.back(), q, 1e-7) && common_face(mesh, c.points.back(), q).is_valid()) c.points.push_back(q);
        return true;
      }
    return false;
  }
  c.points.push_back(q);
  return true;
}

// Reference region r's chart replayed on instance region ir: the cut paths between the
// loops' matched ends, the boundary parameter through the loop correspondences, the MVC map.
Result<RegionChart> instanceChart(const TransportSource& src, const TriMesh& instance, const RegionSet& I, int r, int ir,
                                  const std::vector<LoopMap>& loops) {
  using R = Result<RegionChart>;
  std::vector<CutPath> ends;
  for (const CutPath& p : src.paths[size_t(r)]) {
    CutPath e;
    e.from = p.from, e.to = p.to;
    e.start = loops[size_t(p.from)].instanceVertex(p.start);
    e.end = loops[size_t(p.to)].instanceVertex(p.end);
    if (e.start < 0 || e.end < 0) return R::failure(I.regions[size_t(ir)].name + ": a cut end has no instance vertex");
    ends.push_back(e);
  }
  auto c = transport::chartBetween(instance, I, ir, ends);
  if (!c) return R::failure(c.error);
  RegionChart& C = c.value;
  C.tau.resize(C.boundary.size());
  for (size_t i = 0; i < C.boundary.size(); ++i) {
    transport::BoundaryPlace q = C.place[i];
    if (q.path < 0) q.s = loops[size_t(q.loop)].toReference(q.s);
    C.tau[i] = transport::tauAt(src.charts[size_t(r)], q);
    if (C.tau[i] < 0)
      return R::failure(I.regions[size_t(ir)].name + ": boundary vertex " + std::to_string(C.boundary[i]) + " has no place on the reference's boundary");
  }
  if (auto m = transport::mapToCircle(C); !m) return R::failure(I.regions[size_t(ir)].name + ": " + m.error);
  return c;
}

}  // namespace

namespace {

// The loops' correspondences on the instance: anchors, rotations (reported), the map of each loop.
Result<std::vector<LoopMap>> mapLoops(const TransportSource& src, const TriMesh& instance, const RegionSet& I, TransportReport& rep) {
  using R = Result<std::vector<LoopMap>>;
  const RegionSet& S = src.regions;
  // The part's corners (each once) fix how corner-free loops correspond.
  std::vector<std::pair<Vec3, Vec3>> corners;
  for (size_t k = 0; k < S.params.size(); ++k)
    for (size_t c = 0; c < src.loop_corners[k].size() && c < I.params[k].corners.size(); ++c) {
      const Vec3& x = src.loop_corners[k][c];
      if (std::none_of(corners.begin(), corners.end(), [&](const auto& p) { return p.first == x; }))
        corners.push_back({x, instance.point(OpenMesh::VertexHandle(I.params[k].vertices[size_t(I.params[k].corners[c])]))});
    }
  const auto part = transport::partAffine(corners);
  std::vector<LoopMap> loops;
  for (size_t k = 0; k < S.params.size(); ++k) {
    auto m = transport::mapLoop(instance, S.params[k], I.params[k], src.anchors[k], src.loop_samples[k], src.loop_centres[k],
                                part ? &*part : nullptr, src.turn_by_shape);
    if (!m) return R::failure("loop " + std::to_string(k) + ": " + m.error);
    loops.push_back(std::move(m.value));
  }
  rep.loop_rotation.clear();
  for (const LoopMap& m : loops) rep.loop_rotation.push_back(m.rotation);
  return R::success(std::move(loops));
}

// Splits the instance's loop edges where the cut ends' images fall, unless an end vertex is
// within kSnap of the edge's length: cut paths start at vertices, and the nearest vertex of an
// input triangulation can be half an input edge (several quad edges) from the image. Only
// images that the part's corners fix (LoopMap::exact_images): one from a loop's shape alignment
// is no nearer the truth than the nearest vertex. Returns how many edges were split.
size_t splitAtCutEnds(TriMesh& instance, const RegionSet& I, const std::vector<LoopMap>& loops) {
  constexpr double kSnap = 0.1;  // nearer than a tenth of the edge: take the vertex (a split would leave a sliver)
  std::vector<std::pair<OpenMesh::EdgeHandle, Vec3>> splits;
  for (size_t k = 0; k < loops.size(); ++k)
    for (double s : loops[k].exact_images ? loops[k].cut_end_image : std::vector<double>{}) {
      const SurfacePoint p = transport::pointAt(instance, I.params[k], s);
      if (!p.is_edge() || std::min(p.t, 1 - p.t) < kSnap) continue;
      const Vec3 x = position(instance, p);
      if (std::none_of(splits.begin(), splits.end(), [&](const auto& e) { return e.first.idx() == p.index; }))
        splits.push_back({OpenMesh::EdgeHandle(p.index), x});
    }
  for (const auto& [e, x] : splits) instance.split(e, x);
  if (!splits.empty() && instance.has_face_normals()) instance.update_normals();
  return splits.size();
}

}  // namespace

namespace {

// The maps reference -> instance, region by region: the instance's regions paired with the
// reference's, its loops' correspondences, its disk charts relaxed against the reference's.
struct InstanceMaps {
  RegionSet I;
  std::vector<int> pair;  // per reference region, the instance's
  std::vector<LoopMap> loops;
  std::vector<RegionChart> charts;  // per reference region
};

Result<InstanceMaps> instanceMaps(const TransportSource& src, TriMesh& instance, TransportReport& rep) {
  using R = Result<InstanceMaps>;
  auto irs = transport::regionSet(instance, src.options.features, &src.regions);
  if (!irs) return R::failure(irs.error);
  const RegionSet& S = src.regions;
  // Regions pair by their loops and sides.
  auto pairRegions = [&](const RegionSet& I) -> Result<std::vector<int>> {
    using P = Result<std::vector<int>>;
    if (I.regions.size() != S.regions.size())
      return P::failure(std::to_string(I.regions.size()) + " feature regions, the reference has " + std::to_string(S.regions.size()));
    std::map<std::vector<std::pair<int, int>>, int> by_key;
    for (size_t r = 0; r < I.regions.size(); ++r) by_key[I.regions[r].key] = int(r);
    std::vector<int> pair(S.regions.size(), -1);
    for (size_t r = 0; r < S.regions.size(); ++r) {
      auto it = by_key.find(S.regions[r].key);
      if (it == by_key.end()) return P::failure(S.regions[r].name + " of the reference has no counterpart bounded by the same loops");
      if (I.split.regions[size_t(it->second)].kind != S.split.regions[r].kind)
        return P::failure(I.regions[size_t(it->second)].name + " is of another kind than the reference's " + S.regions[r].name);
      pair[r] = it->second;
    }
    return P::success(std::move(pair));
  };
  auto paired = pairRegions(irs.value);
  if (!paired) return R::failure(paired.error);
  // Loops: anchors, rotations, the correspondence of each loop; where a cut end's image falls
  // inside a loop edge, the edge is split there and the loops mapped again (the image is then
  // a vertex, and the ends of both cuts correspond exactly).
  auto lm = mapLoops(src, instance, irs.value, rep);
  if (!lm) return R::failure(lm.error);
  if (splitAtCutEnds(instance, irs.value, lm.value) > 0) {
    irs = transport::regionSet(instance, src.options.features, &src.regions);
    if (!irs) return R::failure(irs.error);
    paired = pairRegions(irs.value);
    if (!paired) return R::failure(paired.error);
    lm = mapLoops(src, instance, irs.value, rep);
    if (!lm) return R::failure(lm.error);
  }
  InstanceMaps M;
  M.I = std::move(irs.value);
  M.pair = std::move(paired.value);
  M.loops = std::move(lm.value);
  const RegionSet& I = M.I;
  const std::vector<int>& pair = M.pair;
  const std::vector<LoopMap>& loops = M.loops;
  // Per region: the reference's cut replayed between the matched ends, the disk map.
  std::vector<RegionChart>& charts = M.charts;
  charts.resize(S.regions.size());
  for (size_t r = 0; r < S.regions.size(); ++r) {
    auto c = instanceChart(src, instance, I, int(r), pair[r], loops);
    if (!c) return R::failure(c.error);
    if (!c.value.flipped.empty())
      return R::failure(I.regions[size_t(pair[r])].name + ": " + std::to_string(c.value.flipped.size()) + " triangles flip in its disk map");
    // The interior made as rigid as possible against the reference (chart_relax.h).
    auto relaxed = transport::relaxChart(src.charts[r], c.value, src.relax);
    if (!relaxed) return R::failure(I.regions[size_t(pair[r])].name + ": " + relaxed.error);
    rep.relax_iterations += relaxed.value.iterations;
    // A disk bounded by one corner-free loop turns freely at every depth (ring_twist.h).
    double ring_turn = 0;
    if (src.turn_by_shape && S.regions[r].loops.size() == 1 && S.params[size_t(S.regions[r].loops[0])].corners.empty() && src.paths[r].empty())
      ring_turn = transport::twistRings(src.charts[r], c.value).max_turn;
    rep.ring_turn.push_back(ring_turn);
    rep.flipped += c.value.flipped.size();
    charts[r] = std::move(c.value);
  }
  rep.energy = transport::mapEnergy(src.charts, charts);
  return R::success(std::move(M));
}

// A reference place's image on the instance: through its loop's correspondence, or its region's
// disk maps (a place on a cut to the same place of the instance's cut, as the arcs through it).
Result<SurfacePoint> placeImage(const InstanceMaps& M, TriMesh& instance, const TransportSource::Node& node) {
  if (node.loop >= 0)
    return Result<SurfacePoint>::success(
        transport::pointAt(instance, M.I.params[size_t(node.loop)], M.loops[size_t(node.loop)].toInstance(node.s)));
  const RegionChart& NC = M.charts[size_t(node.region)];
  const Eigen::Vector2d at = node.place.path >= 0 ? transport::uvAt(NC, node.place) : node.uv;
  auto p = transport::chartPoint(instance, NC, at.allFinite() ? at : node.uv);
  if (!p) return Result<SurfacePoint>::failure("in " + M.I.regions[size_t(M.pair[size_t(node.region)])].name + ": " + p.error);
  return p;
}

}  // namespace

Result<LayoutCurves> transportLayout(const TransportSource& src, TriMesh& instance, TransportReport* report, bool fair) {
  using R = Result<LayoutCurves>;
  const auto t0 = std::chrono::steady_clock::now();
  const RegionSet& S = src.regions;
  TransportReport rep;
  auto maps = instanceMaps(src, instance, rep);
  if (!maps) return R::failure(maps.error);
  const RegionSet& I = maps.value.I;
  const std::vector<int>& pair = maps.value.pair;
  const std::vector<LoopMap>& loops = maps.value.loops;
  const std::vector<RegionChart>& charts = maps.value.charts;
  // Per region, the fairing's width: the map kinks at the edges of either mesh (arc_fairing.h).
  std::vector<double> fair_sigma(S.regions.size());
  for (size_t r = 0; r < S.regions.size(); ++r) fair_sigma[r] = kFairWidth * std::max(src.fair_width[r], meanEdgeLength(*charts[r].disk));
  // The layout through the maps.
  LayoutCurves out;
  out.record = src.record;
  out.node_sharp = src.node_sharp;
  for (size_t n = 0; n < src.nodes.size(); ++n) {
    auto p = placeImage(maps.value, instance, src.nodes[n]);
    if (!p) return R::failure("layout node " + std::to_string(n) + " " + p.error);
    // Snapped within 1e-4 (barycentric) as the layout rules snap their nodes: a node a hair off
    // a vertex would otherwise share no face with an arc's point beside that vertex.
    out.nodes.push_back(canonical(instance, p.value, 1e-4));
  }
  // Per arc, the curve as transported where the arc was faired (empty otherwise).
  std::vector<SurfaceCurve> as_transported(src.arcs.size());
  for (size_t a = 0; a < src.arcs.size(); ++a) {
    const auto& arc = src.arcs[a];
    CurveArc ca;
    ca.from = arc.from, ca.to = arc.to, ca.sharp = arc.sharp;
    if (arc.loop >= 0) {
      const auto& P = I.params[size_t(arc.loop)];
      const double s0 = loops[size_t(arc.loop)].toInstance(arc.s_from);
      const double s1 = loops[size_t(arc.loop)].toInstance(arc.s_to);
      const double L = P.length;
      double span = std::fmod(arc.dir * (s1 - s0) + 2 * L, L);
      if (arc.from == arc.to || span < 1e-12 * L) span = L;
      ca.curve.points.push_back(out.nodes[size_t(arc.from)]);
      const size_t n = P.vertices.size();
      for (size_t i = 0; i < n; ++i) {  // loop vertices strictly inside the span, in walking order
        const size_t j = arc.dir > 0 ? i : (n - i) % n;
        const double d = std::fmod(arc.dir * (P.s[j] - s0) + 2 * L, L);
        if (d > 1e-12 * L && d < span - 1e-12 * L) ca.curve.points.push_back(SurfacePoint::at_vertex(OpenMesh::VertexHandle(P.vertices[j])));
      }
      // Sort by walking distance (the index walk starts at vertex 0, not at the node).
      std::stable_sort(ca.curve.points.begin() + 1, ca.curve.points.end(), [&](const SurfacePoint& x, const SurfacePoint& y) {
        auto dist = [&](const SurfacePoint& p) { return std::fmod(arc.dir * (P.s[size_t(P.at.at(p.index))] - s0) + 2 * L, L); };
        return dist(x) < dist(y);
      });
      ca.curve.points.push_back(out.nodes[size_t(arc.to)]);
    } else {
      // The arc's pieces on the instance's disks, grouped in runs: consecutive pieces in one
      // region that meet inside it are faired together (arc_fairing.h); a piece along a cut
      // stays on the cut.
      struct Run {
        int region = -1;
        bool fair = false;
        std::vector<SurfacePoint> points;  // on the region's disk
      };
      std::vector<Run> runs;
      for (size_t g = 0; g < arc.segments.size(); ++g) {
        auto seg = arc.segments[g];
        // The arc's own ends on a loop take their node's arc length there: the piece's end, read
        // back off the disk, can sit a hair beside the node, on the loop's next edge, and the
        // arc would then run along the loop to its node (a patch loses a corner in the cut).
        for (auto [place, node] : {std::pair{&seg.pa, g == 0 ? arc.from : -1}, std::pair{&seg.pb, g + 1 == arc.segments.size() ? arc.to : -1}})
          if (node >= 0 && place->path < 0 && place->loop >= 0 && place->loop == src.nodes[size_t(node)].loop) place->s = src.nodes[size_t(node)].s;
        const RegionChart& C = charts[size_t(seg.region)];
        // An end on the disk's boundary goes to the same place of the instance's boundary (a cut
        // side at the same fraction, a loop through its correspondence): both sides of a cut
        // then meet in one instance point.
        auto end = [&](const Eigen::Vector2d& uv, transport::BoundaryPlace place) {
          if (place.path < 0 && place.loop < 0) return transport::intoDisk(C, uv);
          if (place.path < 0) place.s = loops[size_t(place.loop)].toInstance(place.s);
          const Eigen::Vector2d q = transport::uvAt(C, place);
          return q.allFinite() ? q : transport::intoDisk(C, uv);
        };
        Result<SurfaceCurve> piece;
        const bool along_cut = seg.pa.path >= 0 && seg.pb.path == seg.pa.path && seg.pb.dir == seg.pa.dir;
        if (along_cut) {
          // The reference arc runs along its cut here (a straight arc beside a straight cut on a
          // flat face): the instance's runs along the instance's cut, the same points either side.
          piece.value.points = transport::alongCut(C, seg.pa.path, seg.pa.dir, seg.pa.f, seg.pb.f);
          if (piece.value.points.size() < 2) piece.error = "its piece along a cut has no image";
        } else {
          piece = C.locator->inverse_segment(end(seg.a, seg.pa), end(seg.b, seg.pb));
        }
        if (!piece)
          return R::failure("layout arc " + std::to_string(a) + " in " + I.regions[size_t(pair[size_t(seg.region)])].name + ": " + piece.error);
        const bool joins = !runs.empty() && runs.back().fair && !along_cut && runs.back().region == seg.region &&
                           arc.segments[g - 1].pb.path < 0 && arc.segments[g - 1].pb.loop < 0;
        if (!joins) runs.push_back(Run{seg.region, !along_cut, {}});
        auto& pts = runs.back().points;
        for (const SurfacePoint& q : piece.value.points)
          if (pts.empty() || !same_point(*C.disk, pts.back(), q, 1e-9)) pts.push_back(q);
      }
      // The arc read off the runs, faired or as transported.
      auto assemble = [&](bool fair) -> Result<SurfaceCurve> {
        SurfaceCurve curve;
        for (size_t k = 0; k < runs.size(); ++k) {
          const Run& run = runs[k];
          const RegionChart& C = charts[size_t(run.region)];
          const std::vector<SurfacePoint> pts =
              fair && run.fair ? transport::fairedRun(C, src.charts[size_t(run.region)], run.points, fair_sigma[size_t(run.region)])
                               : run.points;
          for (const SurfacePoint& q : pts)
            if (!append(instance, curve, transport::toOriginal(instance, C, q)))
              return Result<SurfaceCurve>::failure("layout arc " + std::to_string(a) + ": its run " + std::to_string(k) + " of " +
                                                   std::to_string(runs.size()) + " (region " + std::to_string(run.region) +
                                                   ") does not meet the one before on the instance");
        }
        dropEdgeReversals(curve);
        attachEnd(instance, curve, out.nodes[size_t(arc.from)], true);
        attachEnd(instance, curve, out.nodes[size_t(arc.to)], false);
        return Result<SurfaceCurve>::success(std::move(curve));
      };
      auto plain = assemble(false);
      if (!plain) return R::failure(plain.error);
      ca.curve = std::move(plain.value);
      // The faired arc where it holds together (it is put back below if it crosses another).
      if (fair)
        if (auto faired = assemble(true); faired && first_broken_segment(instance, faired.value) < 0) {
          as_transported[a] = std::move(ca.curve);
          ca.curve = std::move(faired.value);
        }
    }
    if (const int broken = first_broken_segment(instance, ca.curve); broken >= 0)
      return R::failure("layout arc " + std::to_string(a) + (arc.loop >= 0 ? " (along loop " + std::to_string(arc.loop) + ")" : std::string()) +
                        ": points " + std::to_string(broken) + " and " + std::to_string(broken + 1) + " of " +
                        std::to_string(ca.curve.points.size()) + " share no face on the instance");
    out.arcs.push_back(std::move(ca));
  }
  rep.unfaired = transport::keepApart(instance, out.arcs, as_transported);
  // An arc counts as moved when a faired point lies off its transported curve's points by more
  // than a millionth of the instance's size: round-off of an affine run is not a move.
  const double moved_eps = 1e-6 * boundingBoxDiagonal(instance);
  for (size_t a = 0; a < out.arcs.size(); ++a) {
    if (as_transported[a].points.empty()) continue;
    const std::vector<Vec3> f = positions(instance, out.arcs[a].curve), t = positions(instance, as_transported[a]);
    bool same = f.size() == t.size();
    for (size_t i = 0; same && i < f.size(); ++i) same = (f[i] - t[i]).norm() <= moved_eps;
    rep.moved += !same;
  }

  for (int k : src.closed_sharp) out.closed_sharp.push_back(loopCurve(I.loops[size_t(k)]));
  for (size_t r = 0; r < I.regions.size(); ++r) out.regions.push_back(I.regions[r].name);
  rep.regions = S.regions.size();
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (report) *report = std::move(rep);
  return R::success(std::move(out));
}

Result<std::vector<SurfacePoint>> transportPoints(const TransportSource& src, const TriMesh& reference, TriMesh& instance,
                                                  const std::vector<SurfacePoint>& points, TransportReport* report) {
  using R = Result<std::vector<SurfacePoint>>;
  const auto t0 = std::chrono::steady_clock::now();
  const RegionSet& S = src.regions;
  TransportReport rep;
  auto maps = instanceMaps(src, instance, rep);
  if (!maps) return R::failure(maps.error);
  std::vector<SurfacePoint> out;
  out.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i) {  // each point as a layout node would go
    auto place = referencePlace(src, reference, points[i]);
    auto p = place ? placeImage(maps.value, instance, place.value) : Result<SurfacePoint>::failure(place.error);
    if (!p) return R::failure("point " + std::to_string(i) + " " + p.error);
    out.push_back(p.value);
  }
  rep.regions = S.regions.size();
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (report) *report = std::move(rep);
  return R::success(std::move(out));
}

}  // namespace isoquad
