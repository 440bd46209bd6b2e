// Pants decomposition (paper Algorithms 1-3) on edge paths of the input mesh.
#include "decompose/pants/pants_decomposition.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <queue>
#include <set>

#include "decompose/loops.h"
#include "decompose/pants/pants_criteria.h"
#include "mesh/topology.h"
#include "surface/harmonic.h"
#include "surface/point_location.h"
#include "surface/square_map.h"

namespace isoquad {

using OpenMesh::FaceHandle;
using OpenMesh::VertexHandle;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double edgeLength(const TriMesh& m, int a, int b) {
  return (m.point(VertexHandle(a)) - m.point(VertexHandle(b))).norm();
}

double vertexPathLength(const TriMesh& m, const std::vector<int>& p, bool closed) {
  double s = 0;
  for (size_t k = 0; k + 1 < p.size(); ++k) s += edgeLength(m, p[k], p[k + 1]);
  if (closed && p.size() > 1) s += edgeLength(m, p.back(), p.front());
  return s;
}

double meshArea(const TriMesh& m) {
  double a = 0;
  for (FaceHandle f : m.faces()) a += m.calc_face_area(f);
  return a;
}

// Shortest edge path from any `source` vertex to the nearest `target` vertex, never entering a
// `blocked` vertex (sources and targets are never blocked); with `interior`, never a single
// edge from a source to a target. Empty if there is none.
std::vector<int> shortestPath(const TriMesh& m, const std::vector<int>& sources, const std::vector<char>& is_target,
                              const std::vector<char>& blocked, bool interior = false,
                              const std::vector<double>* penalty = nullptr) {
  const size_t n = m.n_vertices();
  std::vector<double> dist(n, kInf);
  std::vector<int> prev(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (int s : sources) {
    dist[s] = 0;
    queue.push({0.0, s});
  }
  while (!queue.empty()) {
    auto [d, v] = queue.top();
    queue.pop();
    if (d > dist[v]) continue;
    if (is_target[v]) {
      std::vector<int> path;
      for (int x = v; x >= 0; x = prev[x]) path.push_back(x);
      std::reverse(path.begin(), path.end());
      return path;
    }
    for (VertexHandle w : m.vv_range(VertexHandle(v))) {
      int wi = w.idx();
      if (blocked[wi] && !is_target[wi]) continue;
      if (interior && is_target[wi] && prev[v] < 0) continue;
      double nd = d + edgeLength(m, v, wi) * (penalty ? (*penalty)[wi] : 1.0);
      if (nd < dist[wi]) {
        dist[wi] = nd;
        prev[wi] = v;
        queue.push({nd, wi});
      }
    }
  }
  return {};
}

std::vector<char> mask(size_t n, const std::vector<int>& vertices) {
  std::vector<char> out(n, 0);
  for (int v : vertices) out[v] = 1;
  return out;
}

// The mesh sliced into a disk (Algorithm 2, steps 1-8): path_a joins w_i and w_j, paths_b join
// the other boundaries into one tree, gamma joins the two trees; the disk's boundary holds
// gamma twice, as run1 (p_0 .. p_n) and run2 (p̄_0 .. p̄_n).
struct SlicedDisk {
  CutMesh cut;
  std::vector<int> to_mesh;    // disk vertex -> mesh vertex
  std::vector<int> gamma;      // mesh vertices p_0 (on the w_i-w_j tree) .. p_n (on the other tree)
  std::vector<int> run1, run2; // disk vertices: copies of gamma[k] on either side
  std::vector<char> a_side;    // disk vertex -> 1 if its mesh vertex is on w_i or w_j
  const TriMesh& disk() const { return cut.patches[0].mesh; }
};

Result<SlicedDisk> sliceToDisk(const TriMesh& m, const std::vector<std::vector<int>>& loops, int i, int j) {
  using R = Result<SlicedDisk>;
  const size_t n = m.n_vertices();
  const int nl = int(loops.size());
  if (i < 0 || j < 0 || i >= nl || j >= nl || i == j)
    return R::failure("boundary pair (" + std::to_string(i) + ", " + std::to_string(j) + ") is not two of the " +
                      std::to_string(nl) + " boundaries");
  std::vector<char> blocked(n, 0);
  for (const auto& l : loops)
    for (int v : l) blocked[v] = 1;
  std::vector<SurfaceCurve> slices;
  // Step 1: w_i to w_j.
  auto path_a = shortestPath(m, loops[i], mask(n, loops[j]), blocked);
  if (path_a.empty()) return R::failure("no edge path joins boundaries " + std::to_string(i) + " and " + std::to_string(j));
  std::vector<char> tree_a = mask(n, loops[i]);
  for (int v : loops[j]) tree_a[v] = 1;
  for (int v : path_a) tree_a[v] = blocked[v] = 1;
  slices.push_back(curve_from_vertices(path_a, false));
  // Step 3: the other boundaries into one tree, nearest first (Prim).
  std::vector<int> rest;
  for (int k = 0; k < nl; ++k)
    if (k != i && k != j) rest.push_back(k);
  std::vector<char> tree_b = mask(n, loops[rest[0]]);
  std::vector<int> tree_b_loops = loops[rest[0]];
  std::vector<int> pending(rest.begin() + 1, rest.end());
  while (!pending.empty()) {
    std::vector<char> target(n, 0);
    for (int k : pending)
      for (int v : loops[k]) target[v] = 1;
    auto p = shortestPath(m, tree_b_loops, target, blocked);
    if (p.empty()) return R::failure("the boundaries other than " + std::to_string(i) + " and " + std::to_string(j) +
                                     " cannot be joined by edge paths avoiding the others (mesh too coarse?)");
    int reached = -1;
    for (int k : pending)
      if (std::find(loops[k].begin(), loops[k].end(), p.back()) != loops[k].end()) reached = k;
    pending.erase(std::find(pending.begin(), pending.end(), reached));
    for (int v : loops[reached]) tree_b[v] = 1, tree_b_loops.push_back(v);
    for (int v : p) tree_b[v] = blocked[v] = 1;
    slices.push_back(curve_from_vertices(p, false));
  }
  // Step 6: gamma from tree A to tree B.
  std::vector<int> sources;
  for (size_t v = 0; v < n; ++v)
    if (tree_a[v]) sources.push_back(int(v));
  std::vector<char> no_block(n, 0);
  for (size_t v = 0; v < n; ++v) no_block[v] = tree_a[v] && !tree_b[v];
  // Gamma needs an interior vertex for the cycle to cross it (the trees may be one edge apart).
  auto gamma = shortestPath(m, sources, tree_b, no_block, true);
  if (gamma.size() < 3) return R::failure("no edge path with an interior vertex joins the two boundary trees");
  slices.push_back(curve_from_vertices(gamma, false));
  auto cut = cut_along(m, slices);
  if (!cut) return R::failure("slicing to a disk: " + cut.error);
  if (cut.value.patches.size() != 1) return R::failure("slicing along the paths gave " +
                                                       std::to_string(cut.value.patches.size()) + " pieces, not one disk");
  SlicedDisk out;
  out.cut = std::move(cut.value);
  out.gamma = gamma;
  const Patch& P = out.cut.patches[0];
  auto disk_ok = check_disk(P.mesh);
  if (!disk_ok) return R::failure("the sliced surface is not a disk: " + disk_ok.error);
  out.to_mesh.resize(P.mesh.n_vertices());
  out.a_side.assign(P.mesh.n_vertices(), 0);
  std::vector<char> on_ij = mask(n, loops[i]);
  for (int v : loops[j]) on_ij[v] = 1;
  for (size_t v = 0; v < out.to_mesh.size(); ++v) {
    const SurfacePoint& o = out.cut.refined.vertex_origin[P.vertex_refined[v]];
    if (!o.is_vertex()) return R::failure("slicing inserted a vertex inside an edge or face");
    out.to_mesh[v] = o.index;
    out.a_side[v] = on_ij[o.index];
  }
  // The two copies of gamma: the boundary runs matching gamma forwards from a copy of p_0.
  auto loop = boundary_loops(P.mesh)[0];
  const int L = int(loop.size()), G = int(gamma.size());
  std::vector<std::vector<int>> runs;
  for (int q = 0; q < L; ++q) {
    auto at = [&](int k) { return out.to_mesh[loop[((q + k) % L + L) % L]]; };
    for (int dir : {1, -1}) {
      bool match = true;
      for (int k = 0; k < G && match; ++k) match = at(dir * k) == gamma[k];
      if (!match) continue;
      std::vector<int> run;
      for (int k = 0; k < G; ++k) run.push_back(loop[((q + dir * k) % L + L) % L]);
      runs.push_back(run);
    }
  }
  if (runs.size() != 2) return R::failure("the disk's boundary holds gamma " + std::to_string(runs.size()) + " times, not twice");
  // run1 is the copy the boundary walks from p_0 to p_n.
  auto pos = [&](int v) { return int(std::find(loop.begin(), loop.end(), v) - loop.begin()); };
  bool first_forward = (pos(runs[0][1]) - pos(runs[0][0]) + L) % L == 1;
  out.run1 = first_forward ? runs[0] : runs[1];
  out.run2 = first_forward ? runs[1] : runs[0];
  return R::success(std::move(out));
}

struct Candidate {
  std::vector<int> cycle;  // mesh vertices, closed
  double length = kInf;
  double area_a = 0;       // area of the side holding w_i and w_j
  double score = kInf;
};

// Area of the disk's faces reachable from w_i / w_j without crossing the disk path.
double sideArea(const TriMesh& d, const std::vector<char>& a_side, const std::vector<int>& path) {
  std::set<std::pair<int, int>> wall;
  for (size_t k = 0; k + 1 < path.size(); ++k) wall.insert(std::minmax(path[k], path[k + 1]));
  std::vector<char> seen(d.n_faces(), 0);
  std::vector<int> stack;
  for (FaceHandle f : d.faces())
    for (VertexHandle v : d.fv_range(f))
      if (a_side[v.idx()] && !seen[f.idx()]) seen[f.idx()] = 1, stack.push_back(f.idx());
  double area = 0;
  while (!stack.empty()) {
    FaceHandle f(stack.back());
    stack.pop_back();
    area += d.calc_face_area(f);
    for (auto h : d.fh_range(f)) {
      FaceHandle g = d.opposite_face_handle(h);
      if (!g.is_valid() || seen[g.idx()]) continue;
      if (wall.count(std::minmax(d.from_vertex_handle(h).idx(), d.to_vertex_handle(h).idx()))) continue;
      seen[g.idx()] = 1;
      stack.push_back(g.idx());
    }
  }
  return area;
}

// How candidates are scored: the criterion and what it needs (Balance: the target area;
// Symmetry: the surface's mirror planes and the resampling step).
struct Scoring {
  PantsCriterion criterion = PantsCriterion::Length;
  double target_area = 0;
  const std::vector<MirrorPlane>* planes = nullptr;
  double spacing = 0;  // resampling step of cycles measured as space curves (3 mean edge lengths)
};

Scoring scoring(const TriMesh& m, PantsCriterion c, double target_area, const std::vector<MirrorPlane>* planes) {
  return {c, target_area, planes, 3.0 * meanEdgeLength(m)};
}

// Smaller is better; length breaks ties. The tie-break is in the criterion's own unit, so a
// scaled mesh ranks alike: the length in spacings beside the (dimensionless) turning, times a
// spacing beside the balance's area; the asymmetry is a length like the tie-break.
double score(const TriMesh& m, const Candidate& c, const Scoring& s) {
  std::vector<Vec3> pts;
  if (s.criterion == PantsCriterion::Curvature || s.criterion == PantsCriterion::Symmetry)
    for (int v : c.cycle) pts.push_back(m.point(VertexHandle(v)));
  switch (s.criterion) {
    case PantsCriterion::Length: return c.length;
    case PantsCriterion::Balance: return std::abs(c.area_a - s.target_area) + 1e-9 * c.length * s.spacing;
    case PantsCriterion::Curvature: return totalTurning(pts, s.spacing) + 1e-9 * c.length / s.spacing;
    case PantsCriterion::Symmetry: {
      double a = 0;
      for (const MirrorPlane& p : *s.planes) a += mirrorAsymmetry(pts, p, s.spacing);
      return a + 1e-6 * c.length;
    }
  }
  return c.length;
}

// Steps 9-10 of Algorithm 2: for each interior point p_k of gamma, the shortest interior path
// from p_k to p̄_k in the disk; the best by the criterion (Scoring). With
// `keep_away` the paths avoid vertices next to the disk's boundary (edges into them cost 4x), so
// the cycle does not hug the boundaries and leaves room for the next steps' paths.
Result<Candidate> bestCycle(const TriMesh& m, const std::vector<std::vector<int>>& loops, int i, int j,
                            const Scoring& scoring, bool keep_away = false) {
  using R = Result<Candidate>;
  auto sliced = sliceToDisk(m, loops, i, j);
  if (!sliced) return R::failure(sliced.error);
  const SlicedDisk& s = sliced.value;
  const TriMesh& d = s.disk();
  std::vector<char> blocked(d.n_vertices(), 0);
  for (VertexHandle v : d.vertices()) blocked[v.idx()] = d.is_boundary(v);
  std::vector<double> penalty(d.n_vertices(), 1.0);
  if (keep_away)
    for (VertexHandle v : d.vertices())
      if (!d.is_boundary(v))
        for (VertexHandle w : d.vv_range(v))
          if (d.is_boundary(w)) penalty[v.idx()] = 4.0;
  Candidate best;
  for (size_t k = 1; k + 1 < s.gamma.size(); ++k) {
    std::vector<char> target(d.n_vertices(), 0);
    target[s.run2[k]] = 1;
    auto p = shortestPath(d, {s.run1[k]}, target, blocked, false, keep_away ? &penalty : nullptr);
    if (p.size() < 3) continue;  // p_k and p̄_k adjacent: no interior path
    Candidate c;
    for (size_t q = 0; q + 1 < p.size(); ++q) c.cycle.push_back(s.to_mesh[p[q]]);
    c.length = vertexPathLength(m, c.cycle, true);
    c.area_a = sideArea(d, s.a_side, p);
    c.score = score(m, c, scoring);
    if (c.score < best.score) best = std::move(c);
  }
  if (best.cycle.empty())
    return R::failure("no cycle: from no interior vertex of gamma (" + std::to_string(s.gamma.size()) +
                      " vertices) does an interior path close around (mesh too coarse?)");
  return R::success(std::move(best));
}

Vec3 loopCentroid(const TriMesh& m, const std::vector<int>& loop) {
  Vec3 c(0, 0, 0);
  double total = 0;
  for (size_t k = 0; k < loop.size(); ++k) {
    Vec3 a = m.point(VertexHandle(loop[k])), b = m.point(VertexHandle(loop[(k + 1) % loop.size()]));
    double l = (b - a).norm();
    c += 0.5 * l * (a + b);
    total += l;
  }
  return total > 0 ? Vec3(c / total) : c;
}

Result<bool> checkPant(const TriMesh& pant, const std::string& what) {
  Topology t = computeTopology(pant);
  if (t.components != 1 || t.genus != 0 || t.boundaries.size() != 3)
    return Result<bool>::failure(what + " is not a pant: " + std::to_string(t.components) + " components, genus " +
                                 std::to_string(t.genus) + ", " + std::to_string(t.boundaries.size()) + " boundaries");
  return Result<bool>::success(true);
}

// The surface left to decompose, with maps onto the input.
struct Piece {
  TriMesh mesh;
  std::vector<SurfacePoint> origin;  // vertex -> input point
  std::vector<int> face_origin;      // face -> input face
  std::vector<int> id;               // vertex -> id of the boundary through it, or -1
};

// Algorithm 1 on the input, choosing pairs (record == nullptr) or replaying a record's pairs.
class PantsRun {
 public:
  PantsRun(const TriMesh& input, PantsCriterion c, const PantsRecord* replay, std::string who,
           std::vector<ForcedCycle> forced, std::vector<std::vector<int>> forced_points, std::vector<int> boundary_ids = {})
      : input_(input), criterion_(c), replay_(replay), who_(std::move(who)), forced_(std::move(forced)),
        forced_points_(std::move(forced_points)), boundary_ids_(std::move(boundary_ids)) {}

  Result<PantsDecomposition> run() {
    using R = Result<PantsDecomposition>;
    Topology t = computeTopology(input_);
    if (t.components != 1 || t.genus != 0 || t.boundaries.size() < 3)
      return R::failure(who_ + "pants decomposition needs one connected genus-0 surface with >= 3 boundaries, got " +
                        std::to_string(t.components) + " components, genus " + std::to_string(t.genus) + ", " +
                        std::to_string(t.boundaries.size()) + " boundaries");
    // Symmetry: the mirror planes of this instance's surface (on replay too: an instance of a
    // family that lost the reference's symmetry stops here rather than pick other cycles).
    if (criterion_ == PantsCriterion::Symmetry) {
      planes_ = mirrorPlanes(input_);
      if (planes_.empty())
        return R::failure(who_ + "pants decomposition by symmetry: the surface has no mirror plane (mirrored vertices "
                                 "lie on average more than 5 % of an edge off the surface for every candidate plane)");
    }
    // Edge paths need room: on a coarse CAD mesh (one triangle between two holes) a cycle may
    // find no interior vertex. Midpoint subdivision keeps the surface exactly and adds room.
    work_ = input_;
    origin_.clear();
    for (VertexHandle v : input_.vertices()) origin_.push_back(SurfacePoint::at_vertex(v));
    // Attempts: shortest cycles, then cycles kept off the boundaries, on each subdivision level.
    std::string errors;
    for (int attempt = 0; attempt < 2 * (kMaxSubdivisions + 1); ++attempt) {
      const int level = attempt / 2;
      keep_away_ = attempt % 2 == 1;
      if (attempt > 0 && !keep_away_) subdivide();
      out_ = PantsDecomposition();
      auto r = runOn();
      if (!r && r.error.rfind("pants replay:", 0) == 0) return R::failure(who_ + r.error);  // retrying cannot help
      if (r) {
        r.value.subdivisions = level;
        r.value.kept_off_boundaries = keep_away_;
        return r;
      }
      errors += (errors.empty() ? "" : "; ") + std::string(keep_away_ ? "kept off the boundaries" : "shortest") +
                (level ? ", subdivided " + std::to_string(level) + "x: " : ": ") + r.error;
    }
    return R::failure(who_ + errors);
  }

 private:
  static constexpr int kMaxSubdivisions = 2;

  // Algorithm 1 on work_, then the cycles mapped onto the input and the input cut along them.
  Result<PantsDecomposition> runOn() {
    using R = Result<PantsDecomposition>;
    auto ok = assignInputIds();
    if (!ok) return R::failure(ok.error);
    out_.record.criterion = criterion_;
    Piece current;
    current.mesh = work_;
    current.origin = origin_;
    current.id = id_;
    current.face_origin = work_face_origin_;
    if (current.face_origin.empty())
      for (FaceHandle f : work_.faces()) current.face_origin.push_back(f.idx());
    forced_used_ = 0;
    const int n = int(out_.boundaries.size());
    if (!replay_ && forced_.size() > size_t(std::max(0, n - 3)))
      return R::failure(std::to_string(forced_.size()) + " forced cycles for " + std::to_string(n - 3) + " steps");
    for (int step = 0; step + 3 < n; ++step) {
      auto r = cutOnePant(current, step);
      if (!r) return R::failure("step " + std::to_string(step + 1) + ": " + r.error);
    }
    auto cut = cut_along(input_, out_.cycles);
    if (!cut) return R::failure("cutting along the cycles: " + cut.error);
    out_.cut = std::move(cut.value);
    if (out_.cut.patches.size() != size_t(n - 2))
      return R::failure("cutting along the " + std::to_string(out_.cycles.size()) + " cycles gave " +
                        std::to_string(out_.cut.patches.size()) + " pieces, expected " + std::to_string(n - 2));
    // Refined vertex -> boundary id: input boundary vertices, then the inserted cycles.
    std::vector<int> refined_id(out_.cut.refined.mesh.n_vertices(), -1);
    for (size_t v = 0; v < refined_id.size(); ++v) {
      const SurfacePoint& o = out_.cut.refined.vertex_origin[v];
      if (o.is_vertex()) refined_id[v] = id_[o.index];
    }
    for (size_t c = 0; c < out_.cut.refined.curve_vertices.size(); ++c)
      for (int v : out_.cut.refined.curve_vertices[c]) refined_id[v] = n + int(c);
    for (size_t p = 0; p < out_.cut.patches.size(); ++p) {
      const Patch& P = out_.cut.patches[p];
      auto pant = checkPant(P.mesh, "piece " + std::to_string(p));
      if (!pant) return R::failure(pant.error);
      std::vector<int> ids;
      for (const auto& l : boundary_loops(P.mesh)) ids.push_back(refined_id[P.vertex_refined[l[0]]]);
      std::sort(ids.begin(), ids.end());
      out_.pant_loops.push_back(ids);
    }
    return R::success(std::move(out_));
  }

  // One 1-to-4 midpoint subdivision of work_; origin_ follows (midpoints of input points).
  void subdivide() {
    TriMesh s;
    std::vector<SurfacePoint> origin = origin_;
    for (VertexHandle v : work_.vertices()) s.add_vertex(work_.point(v));
    std::vector<VertexHandle> mid(work_.n_edges());
    for (auto e : work_.edges()) {
      auto h = work_.halfedge_handle(e, 0);
      if (work_.is_boundary(h)) h = work_.opposite_halfedge_handle(h);
      int a = work_.from_vertex_handle(h).idx(), b = work_.to_vertex_handle(h).idx();
      mid[e.idx()] = s.add_vertex(0.5 * (work_.point(VertexHandle(a)) + work_.point(VertexHandle(b))));
      // Both ends lie on the closure of the input face under work_'s face of h.
      FaceHandle f(work_face_origin_.empty() ? work_.face_handle(h).idx() : work_face_origin_[work_.face_handle(h).idx()]);
      std::array<double, 3> ba{}, bb{};
      barycentric_in_face(input_, origin_[a], f, ba);
      barycentric_in_face(input_, origin_[b], f, bb);
      origin.push_back(from_barycentric(input_, f, {0.5 * (ba[0] + bb[0]), 0.5 * (ba[1] + bb[1]), 0.5 * (ba[2] + bb[2])}));
    }
    std::vector<int> face_origin;
    for (FaceHandle f : work_.faces()) {
      std::array<VertexHandle, 3> c, m;
      int k = 0;
      for (auto h : work_.fh_range(f)) {
        c[k] = work_.from_vertex_handle(h);
        m[k++] = mid[work_.edge_handle(h).idx()];
      }
      int fo = work_face_origin_.empty() ? f.idx() : work_face_origin_[f.idx()];
      s.add_face(c[0], m[0], m[2]);
      s.add_face(c[1], m[1], m[0]);
      s.add_face(c[2], m[2], m[1]);
      s.add_face(m[0], m[1], m[2]);
      for (int q = 0; q < 4; ++q) face_origin.push_back(fo);
    }
    work_ = std::move(s);
    origin_ = std::move(origin);
    work_face_origin_ = std::move(face_origin);
  }

  // Input boundary loops get ids 0..n-1: their own order, or the record's by nearest
  // (centroid, length / 2 pi): concentric loops (a rim around a bore) share a centroid and are
  // told apart by their size.
  Result<bool> assignInputIds() {
    auto loops = boundary_loops(work_);
    id_.assign(work_.n_vertices(), -1);
    if (replay_) {
      if (loops.size() != replay_->centroids.size())
        return Result<bool>::failure("pants replay: " + std::to_string(loops.size()) + " boundary loops, reference has " +
                                     std::to_string(replay_->centroids.size()));
      std::vector<std::vector<int>> ordered(loops.size());
      if (!boundary_ids_.empty()) {  // the caller matched them (two sides of one handle loop look alike)
        if (boundary_ids_.size() != loops.size())
          return Result<bool>::failure("pants replay: " + std::to_string(boundary_ids_.size()) + " given boundary ids for " +
                                       std::to_string(loops.size()) + " boundary loops");
        std::vector<int> input_loop(input_.n_vertices(), -1);
        auto in = boundary_loops(input_);
        for (size_t k = 0; k < in.size(); ++k)
          for (int v : in[k]) input_loop[size_t(v)] = int(k);
        for (const auto& l : loops) {  // subdivision keeps the input's vertex ids
          int k = -1;
          for (int v : l)
            if (size_t(v) < input_loop.size()) { k = input_loop[size_t(v)]; break; }
          const int id = k < 0 ? -1 : boundary_ids_[size_t(k)];
          if (id < 0 || size_t(id) >= ordered.size() || !ordered[size_t(id)].empty())
            return Result<bool>::failure("pants replay: the given boundary ids are not a permutation of the boundaries");
          ordered[size_t(id)] = l;
        }
      } else {
        std::vector<Vec3> c;
        std::vector<double> len;
        for (const auto& l : loops) c.push_back(loopCentroid(work_, l)), len.push_back(vertexPathLength(work_, l, true));
        auto m = matchByCentroidAndLength(c, len, replay_->centroids, replay_->lengths);
        if (!m) return Result<bool>::failure("pants replay: boundary " + m.error);
        for (size_t r = 0; r < loops.size(); ++r) ordered[r] = loops[size_t(m.value[r])];
      }
      loops = std::move(ordered);
    }
    for (size_t k = 0; k < loops.size(); ++k) {
      for (int v : loops[k]) id_[v] = int(k);
      out_.record.centroids.push_back(loopCentroid(work_, loops[k]));
      out_.record.lengths.push_back(vertexPathLength(work_, loops[k], true));
      // The input's own vertices keep their indices through subdivision.
      std::vector<int> own;
      for (int v : loops[k])
        if (v < int(input_.n_vertices())) own.push_back(v);
      out_.boundaries.push_back(own);
    }
    return Result<bool>::success(true);
  }

  // The input point under point p of the piece (through the piece's face and its corners' origins).
  SurfacePoint toInput(const Piece& cur, const SurfacePoint& p) const {
    if (p.is_vertex()) return cur.origin[p.index];
    FaceHandle f = incident_faces(cur.mesh, p).front();
    std::array<double, 3> b{}, sum{0, 0, 0};
    barycentric_in_face(cur.mesh, p, f, b);
    FaceHandle F(cur.face_origin[f.idx()]);
    auto corners = face_corners(cur.mesh, f);
    for (int k = 0; k < 3; ++k) {
      std::array<double, 3> bk{};
      barycentric_in_face(input_, cur.origin[corners[k].idx()], F, bk);
      for (int q = 0; q < 3; ++q) sum[q] += b[k] * bk[q];
    }
    return from_barycentric(input_, F, sum);
  }

  // The cycle of a forced step (Algorithm 3) on the piece: its feature vertices are input vertices.
  Result<SurfaceCurve> forcedCycle(const Piece& cur, int a, int b, const std::vector<int>& features) const {
    std::vector<int> on_piece;
    for (int f : features) {
      int found = -1;
      for (size_t v = 0; v < cur.origin.size(); ++v)
        if (cur.origin[v].is_vertex() && cur.origin[v].index == f) found = int(v);
      if (found < 0) return Result<SurfaceCurve>::failure("feature vertex " + std::to_string(f) + " is not inside the surface left");
      on_piece.push_back(found);
    }
    return featureCycle(cur.mesh, a, b, on_piece);
  }

  Result<bool> cutOnePant(Piece& cur, int step) {
    using R = Result<bool>;
    auto loops = boundary_loops(cur.mesh);
    std::vector<int> ids;
    for (const auto& l : loops) ids.push_back(cur.id[l[0]]);
    auto position_of = [&](int id) { return int(std::find(ids.begin(), ids.end(), id) - ids.begin()); };
    const double target = meshArea(cur.mesh) / double(loops.size() - 2);
    const Scoring sc = scoring(cur.mesh, criterion_, target, &planes_);  // one step: every pair scored alike
    const int new_id = int(out_.boundaries.size()) + step;
    int bi = -1, bj = -1;
    SurfaceCurve cycle;
    double cycle_length = 0;
    // Which pair, and whether it is forced through feature points.
    const std::vector<int>* features = nullptr;
    int fa = -1, fb = -1;
    if (replay_) {
      const PantsStep& s = replay_->steps.at(size_t(step));
      fa = s.a, fb = s.b;
      if (s.forced) {
        if (forced_used_ >= forced_points_.size())
          return R::failure("the record's step {" + std::to_string(s.a) + "," + std::to_string(s.b) +
                            "} passes through feature points, and this instance's points were not given");
        features = &forced_points_[forced_used_++];
      }
    } else if (size_t(step) < forced_.size()) {
      fa = forced_[step].a, fb = forced_[step].b;
      features = &forced_[step].vertices;
    }
    if (fa >= 0) {
      int a = position_of(fa), b = position_of(fb);
      if (a == int(ids.size()) || b == int(ids.size()) || a == b)
        return R::failure("boundaries " + std::to_string(fa) + " and " + std::to_string(fb) + " are not both left");
      if (features) {
        auto c = forcedCycle(cur, a, b, *features);
        if (!c) return R::failure("pair {" + std::to_string(fa) + "," + std::to_string(fb) + "} through feature points: " + c.error);
        cycle = std::move(c.value);
        cycle_length = length(cur.mesh, cycle);
      } else {
        auto c = bestCycle(cur.mesh, loops, a, b, sc, keep_away_);
        if (!c) return R::failure("pair {" + std::to_string(fa) + "," + std::to_string(fb) + "}: " + c.error);
        cycle = curve_from_vertices(c.value.cycle, true);
        cycle_length = c.value.length;
      }
      bi = a, bj = b;
    } else {
      Candidate best;
      std::string errors;
      for (int a = 0; a < int(loops.size()); ++a)
        for (int b = a + 1; b < int(loops.size()); ++b) {
          auto c = bestCycle(cur.mesh, loops, a, b, sc, keep_away_);
          if (!c) {
            errors += (errors.empty() ? "" : "; ") + std::string("pair {") + std::to_string(ids[a]) + "," +
                      std::to_string(ids[b]) + "}: " + c.error;
            continue;
          }
          if (c.value.score < best.score) best = std::move(c.value), bi = a, bj = b;
        }
      if (bi < 0) return R::failure(errors);
      cycle = curve_from_vertices(best.cycle, true);
      cycle_length = best.length;
    }
    PantsStep s{std::min(ids[bi], ids[bj]), std::max(ids[bi], ids[bj]), new_id, features != nullptr};
    out_.record.steps.push_back(s);
    // Cut the pant off; the other piece is the next step's surface.
    auto cut = cut_along(cur.mesh, {cycle});
    if (!cut) return R::failure("cutting along the cycle: " + cut.error);
    const CutMesh& C = cut.value;
    if (C.patches.size() != 2)
      return R::failure("the cycle around boundaries " + std::to_string(s.a) + " and " + std::to_string(s.b) +
                        " does not separate the surface (" + std::to_string(C.patches.size()) + " pieces)");
    std::vector<char> on_cycle(C.refined.mesh.n_vertices(), 0);
    for (int r : C.refined.curve_vertices[0]) on_cycle[r] = 1;
    auto id_of = [&](int r) {
      const SurfacePoint& o = C.refined.vertex_origin[r];
      return on_cycle[r] ? new_id : o.is_vertex() ? cur.id[o.index] : -1;
    };
    int rest = -1;
    for (int p = 0; p < 2; ++p) {
      const Patch& P = C.patches[p];
      bool holds_pair = false;
      for (const auto& l : boundary_loops(P.mesh)) {
        int id = id_of(P.vertex_refined[l[0]]);
        holds_pair |= id == s.a || id == s.b;
      }
      if (!holds_pair) rest = p;
      else {
        auto pant = checkPant(P.mesh, "the piece cut off around boundaries " + std::to_string(s.a) + " and " +
                                          std::to_string(s.b));
        if (!pant) return R::failure(pant.error);
      }
    }
    if (rest < 0) return R::failure("both pieces hold boundary " + std::to_string(s.a) + " or " + std::to_string(s.b));
    SurfaceCurve on_input;
    on_input.closed = true;
    for (const SurfacePoint& p : cycle.points) on_input.points.push_back(toInput(cur, p));
    const Patch& P = C.patches[rest];
    Piece next;
    next.mesh = P.mesh;
    for (size_t v = 0; v < P.vertex_refined.size(); ++v) {
      int r = P.vertex_refined[v];
      next.origin.push_back(toInput(cur, C.refined.vertex_origin[r]));
      next.id.push_back(id_of(r));
    }
    for (int f : P.face_refined) next.face_origin.push_back(cur.face_origin[C.refined.face_origin[f]]);
    cur = std::move(next);
    out_.cycles.push_back(std::move(on_input));
    out_.cycle_lengths.push_back(cycle_length);
    return R::success(true);
  }

  const TriMesh& input_;
  PantsCriterion criterion_;
  std::vector<MirrorPlane> planes_;  // Symmetry only
  const PantsRecord* replay_;
  std::string who_;
  bool keep_away_ = false;
  TriMesh work_;                         // the input, subdivided when it is too coarse
  std::vector<SurfacePoint> origin_;     // work_ vertex -> point on the input
  std::vector<int> work_face_origin_;    // work_ face -> input face (empty: work_ is the input)
  std::vector<int> id_;  // work_ vertex -> id of the boundary through it, or -1
  std::vector<ForcedCycle> forced_;                // choosing: the first steps, through feature points
  std::vector<std::vector<int>> forced_points_;    // replaying: the instance's points of the forced steps
  std::vector<int> boundary_ids_;                  // replaying: per input boundary loop, its record id (empty: matched)
  size_t forced_used_ = 0;
  PantsDecomposition out_;
};

}  // namespace

Result<PantsDecomposition> decomposePants(const TriMesh& mesh, PantsCriterion criterion,
                                          const std::vector<ForcedCycle>& forced) {
  return PantsRun(mesh, criterion, nullptr, "", forced, {}).run();
}

Result<PantsDecomposition> replayPants(const TriMesh& mesh, const PantsRecord& record, const std::string& instance,
                                       const std::vector<std::vector<int>>& forced_points, const std::vector<int>& boundary_ids) {
  const std::string who = instance + ": ";
  if (record.centroids.size() != record.steps.size() + 3 || record.lengths.size() != record.centroids.size())
    return Result<PantsDecomposition>::failure(who + "pants record is inconsistent: " + std::to_string(record.steps.size()) +
                                               " steps for " + std::to_string(record.centroids.size()) + " boundaries");
  return PantsRun(mesh, record.criterion, &record, who, {}, forced_points, boundary_ids).run();
}

Result<SurfaceCurve> homotopicCycle(const TriMesh& mesh, int i, int j, PantsCriterion criterion) {
  auto loops = boundary_loops(mesh);
  if (loops.size() < 3) return Result<SurfaceCurve>::failure("a cycle around two boundaries needs >= 3 boundaries");
  const auto planes = criterion == PantsCriterion::Symmetry ? mirrorPlanes(mesh) : std::vector<MirrorPlane>{};
  if (criterion == PantsCriterion::Symmetry && planes.empty()) return Result<SurfaceCurve>::failure("symmetry: the surface has no mirror plane");
  auto c = bestCycle(mesh, loops, i, j, scoring(mesh, criterion, meshArea(mesh) / double(loops.size() - 2), &planes));
  if (!c) return Result<SurfaceCurve>::failure(c.error);
  return Result<SurfaceCurve>::success(curve_from_vertices(c.value.cycle, true));
}

Result<SurfaceCurve> featureCycle(const TriMesh& mesh, int i, int j, const std::vector<int>& feature_vertices) {
  using R = Result<SurfaceCurve>;
  auto loops = boundary_loops(mesh);
  if (loops.size() < 3) return R::failure("a cycle around two boundaries needs >= 3 boundaries");
  if (feature_vertices.empty()) return R::failure("no feature points given");
  auto sliced = sliceToDisk(mesh, loops, i, j);
  if (!sliced) return R::failure(sliced.error);
  const SlicedDisk& s = sliced.value;
  const TriMesh& d = s.disk();
  const int G = int(s.gamma.size());
  // Steps 9-10: the square map with corners p_0, p_n, p̄_n, p̄_0: gamma's copies become the sides
  // y = 0 and y = 1 with the same arc-length x, so (x, 0) and (x, 1) are one point of the mesh.
  auto map = map_to_square(d, {s.run1[0], s.run1[G - 1], s.run2[G - 1], s.run2[0]});
  if (!map) return R::failure("square map of the sliced cylinder: " + map.error);
  // Faces with all three corners on the disk's boundary (where a slicing path leaves a
  // boundary) can be flat on one side of the square; only faces with an interior corner count.
  size_t folded = 0;
  for (int f : map.value.flipped) {
    bool interior = false;
    for (VertexHandle v : d.fv_range(FaceHandle(f))) interior |= !d.is_boundary(v);
    folded += interior;
  }
  if (folded) return R::failure("square map of the sliced cylinder has " + std::to_string(folded) + " flipped faces");
  std::vector<Eigen::Vector2d> images;
  for (int f : feature_vertices) {
    if (f < 0 || f >= int(mesh.n_vertices())) return R::failure("feature point " + std::to_string(f) + " is not a vertex");
    int copy = -1, copies = 0;
    for (size_t v = 0; v < s.to_mesh.size(); ++v)
      if (s.to_mesh[v] == f) copy = int(v), ++copies;
    if (copies != 1 || d.is_boundary(VertexHandle(copy)))
      return R::failure("feature point " + std::to_string(f) + " lies on a boundary or on the slicing paths");
    images.push_back(map.value.uv[copy]);
  }
  std::sort(images.begin(), images.end(), [](auto& a, auto& b) { return a.y() < b.y(); });
  double x = 0;
  for (auto& p : images) x += p.x();
  x /= double(images.size());
  std::vector<Eigen::Vector2d> poly{Eigen::Vector2d(x, 0.0)};
  poly.insert(poly.end(), images.begin(), images.end());
  poly.push_back(Eigen::Vector2d(x, 1.0));
  UvLocator locator(d, map.value.uv);
  SurfaceCurve on_disk;
  for (size_t k = 0; k + 1 < poly.size(); ++k) {
    auto seg = locator.inverse_segment(poly[k], poly[k + 1]);
    if (!seg) return R::failure("partial line inverse mapping: " + seg.error);
    auto& pts = seg.value.points;
    on_disk.points.insert(on_disk.points.end(), pts.begin() + (k ? 1 : 0), pts.end());
  }
  SurfaceCurve c = to_original(mesh, s.cut, 0, on_disk);
  for (const auto& p : c.points)
    if (p.index < 0) return R::failure("the cycle could not be mapped back onto the mesh");
  Vec3 a = position(mesh, c.points.front()), b = position(mesh, c.points.back());
  if ((a - b).norm() > 1e-7 * boundingBoxDiagonal(mesh))
    return R::failure("the cycle's two ends on gamma do not meet (" + std::to_string((a - b).norm()) + " apart)");
  c.points.pop_back();
  c.closed = true;
  return R::success(std::move(c));
}

}  // namespace isoquad
