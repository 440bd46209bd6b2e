// Layout embedding optimization: nodes to their integer points, free arcs re-traced as iso-lines.
#include "param/embedding_optimization.h"

#include <chrono>
#include <cmath>
#include <set>

#include "layout/arc_counts.h"
#include "param/global/seamless_walk.h"

namespace isoquad {

namespace {

using OpenMesh::FaceHandle;
using OpenMesh::VertexHandle;

// Refined faces per original face, for finding an original point in the refined mesh.
std::vector<std::vector<int>> refinedFacesOf(const TriMesh& mesh, const RefinedMesh& R) {
  std::vector<std::vector<int>> out(mesh.n_faces());
  for (size_t f = 0; f < R.face_origin.size(); ++f) out[size_t(R.face_origin[f])].push_back(int(f));
  return out;
}

// Barycentrics (w.r.t. original face F) of refined vertex v.
std::array<double, 3> originBary(const TriMesh& mesh, const RefinedMesh& R, int v, int F) {
  std::array<double, 3> b{1.0 / 3, 1.0 / 3, 1.0 / 3};
  barycentric_in_face(mesh, R.vertex_origin[size_t(v)], FaceHandle(F), b);
  return b;
}

// The refined face holding original point p, with barycentrics in its fh_range corner order.
std::pair<int, std::array<double, 3>> refinedPoint(const TriMesh& mesh, const RefinedMesh& R,
                                                   const std::vector<std::vector<int>>& faces_of, const SurfacePoint& p) {
  int best = -1;
  std::array<double, 3> best_b{};
  double best_min = -1e300;
  for (auto F : incident_faces(mesh, p)) {
    std::array<double, 3> x{};
    if (!barycentric_in_face(mesh, p, F, x)) continue;
    for (int rf : faces_of[size_t(F.idx())]) {
      std::array<std::array<double, 3>, 3> c{};
      int i = 0;
      for (auto h : R.mesh.fh_range(FaceHandle(rf))) c[size_t(i++)] = originBary(mesh, R, R.mesh.from_vertex_handle(h).idx(), F.idx());
      // 2D barycentrics in the plane of the (b1, b2) coordinates.
      auto at = [&](int k) { return std::array<double, 2>{c[size_t(k)][1], c[size_t(k)][2]}; };
      const std::array<double, 2> q{x[1], x[2]};
      auto cr = [](std::array<double, 2> a, std::array<double, 2> b, std::array<double, 2> o) {
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
      };
      const double A = cr(at(1), at(2), at(0));
      if (A == 0) continue;
      const std::array<double, 3> b{cr(at(1), at(2), q) / A, cr(at(2), at(0), q) / A, cr(at(0), at(1), q) / A};
      const double lo = std::min({b[0], b[1], b[2]});
      if (lo > best_min) best_min = lo, best = rf, best_b = b;
    }
  }
  return {best, best_b};
}

// A point of the split mesh as a point of the original mesh.
SurfacePoint originalPoint(const TriMesh& mesh, const RefinedMesh& R, const GlobalSolve& g, const FacePoint& fp) {
  const TriMesh& M = g.split.mesh;
  const int rf = g.split.face_origin[size_t(fp.face)];
  const int F = R.face_origin[size_t(rf)];
  std::array<double, 3> rb{};  // the refined face's corners' mean, for the split vertices
  std::array<double, 3> centroid{0, 0, 0};
  for (auto v : R.mesh.fv_range(FaceHandle(rf))) {
    const auto b = originBary(mesh, R, v.idx(), F);
    for (int k = 0; k < 3; ++k) centroid[size_t(k)] += b[size_t(k)] / 3;
  }
  std::array<double, 3> out{0, 0, 0};
  int i = 0;
  for (auto h : M.fh_range(FaceHandle(fp.face))) {
    const int v = M.from_vertex_handle(h).idx();
    rb = v < int(R.mesh.n_vertices()) ? originBary(mesh, R, v, F) : centroid;
    for (int k = 0; k < 3; ++k) out[size_t(k)] += fp.bary[size_t(i)] * rb[size_t(k)];
    ++i;
  }
  return canonical(mesh, SurfacePoint::in_face(FaceHandle(F), out));
}

Vec3 pointOf(const TriMesh& M, const FacePoint& fp) {
  Vec3 x(0, 0, 0);
  int i = 0;
  for (auto h : M.fh_range(FaceHandle(fp.face))) x += fp.bary[size_t(i++)] * M.point(M.from_vertex_handle(h));
  return x;
}

// The wedge of vertex v in face f.
int wedgeAt(const TriMesh& M, const CutGraph& C, int f, int v) {
  for (auto h : M.fh_range(FaceHandle(f)))
    if (M.from_vertex_handle(h).idx() == v) return C.corner_wedge[size_t(h.idx())];
  return -1;
}

// The map from face b's frame into face a's, both round interior vertex v (not a cone: either
// way round gives the same), carried through the fan.
std::optional<SheetMap> fanMap(const TriMesh& M, const SeamlessWalk& walk, int v, int a, int b) {
  std::vector<std::pair<int, SheetMap>> seen{{a, SheetMap{}}};
  for (size_t i = 0; i < seen.size(); ++i) {
    const auto [f, m] = seen[i];
    if (f == b) return m;
    for (auto h : M.fh_range(FaceHandle(f))) {
      const auto o = M.opposite_halfedge_handle(h);
      if (M.is_boundary(o)) continue;
      if (M.from_vertex_handle(h).idx() != v && M.to_vertex_handle(h).idx() != v) continue;
      const int g = M.face_handle(o).idx();
      bool known = false;
      for (auto& s : seen) known |= s.first == g;
      if (!known) seen.emplace_back(g, m.after(walk.across(h)));
    }
  }
  return std::nullopt;
}

// A face with edge (a, b) on it.
int faceWithEdge(const TriMesh& M, int a, int b) {
  auto h = M.find_halfedge(VertexHandle(a), VertexHandle(b));
  if (!h.is_valid()) return -1;
  if (M.is_boundary(h)) h = M.opposite_halfedge_handle(h);
  return M.is_boundary(h) ? -1 : M.face_handle(h).idx();
}

struct State {
  LayoutCurves curves;
  std::shared_ptr<EmbeddedLayout> embedded;
  std::shared_ptr<GlobalLayoutMaps> maps;
  double energy = 0, anchor = 0;
  size_t folds = 0;
};

// anchor_weight * sum over nodes of (scale * |x - anchor|)^2, and the largest distance (quads).
std::pair<double, double> anchorTerm(const TriMesh& mesh, const LayoutCurves& now, const LayoutCurves& start, double scale,
                                     double weight) {
  double e = 0, worst = 0;
  for (size_t n = 0; n < now.nodes.size(); ++n) {
    const double d = scale * (position(mesh, now.nodes[n]) - position(mesh, start.nodes[n])).norm();
    e += weight * d * d, worst = std::max(worst, d);
  }
  return {e, worst};
}

// Splits the polyline P (SurfacePoints, consecutive ones in a common face) at point q lying on
// it: the parts before and after q.
std::pair<SurfaceCurve, SurfaceCurve> splitAt(const TriMesh& mesh, const std::vector<SurfacePoint>& P, const SurfacePoint& q) {
  const Vec3 x = position(mesh, q);
  size_t best = 0;
  double best_d = 1e300;
  for (size_t i = 0; i + 1 < P.size(); ++i) {
    const Vec3 a = position(mesh, P[i]), b = position(mesh, P[i + 1]);
    const Vec3 d = b - a;
    const double len2 = d.sqrnorm();
    const double t = len2 > 0 ? std::clamp(OpenMesh::dot(x - a, d) / len2, 0.0, 1.0) : 0.0;
    const double dist = (a + t * d - x).norm();
    if (dist < best_d) best_d = dist, best = i;
  }
  SurfaceCurve first, second;
  for (size_t i = 0; i <= best; ++i)
    if (!same_point(mesh, P[i], q)) first.points.push_back(P[i]);
  first.points.push_back(q);
  second.points.push_back(q);
  for (size_t i = best + 1; i < P.size(); ++i)
    if (!same_point(mesh, P[i], q)) second.points.push_back(P[i]);
  return {first, second};
}

}  // namespace

OptimizedEmbedding optimizeEmbedding(const TriMesh& mesh, const LayoutCurves& curves, std::shared_ptr<EmbeddedLayout> embedded,
                                     std::shared_ptr<GlobalLayoutMaps> maps, const QuadLayout& reference,
                                     const EmbeddingOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  OptimizedEmbedding out;
  EmbeddingReport& rep = out.report;
  const double scale = maps->solve->input.scale;
  State cur{curves, embedded, maps, maps->report.seamless.energy, 0, maps->report.folds};
  rep.initial_energy = cur.energy;
  const size_t nclosed = curves.closed_sharp.size();
  const double mean_edge = meanEdgeLength(mesh);

  for (int it = 0; it < options.max_iterations; ++it) {
    EmbeddingIteration step;
    auto stop = [&](const std::string& why) {
      step.note = why;
      rep.history.push_back(step);
    };
    const EmbeddedLayout& E = *cur.embedded;
    const RefinedMesh& R = E.cut.refined;
    // Sharp refined edges, nodes that may slide, anchors.
    RelaxedMode mode;
    mode.anchor_weight = options.anchor_weight;
    mode.sharp_edge.assign(R.mesh.n_edges(), 0);
    std::vector<char> on_loop(R.mesh.n_vertices(), 0);
    for (size_t c = 0; c < R.curve_vertices.size(); ++c) {
      const bool sharp = c < nclosed || cur.curves.arcs[c - nclosed].sharp;
      const auto& vs = R.curve_vertices[c];
      for (size_t i = 0; i + 1 < vs.size() + (c < nclosed ? 1 : 0); ++i) {
        const auto h = R.mesh.find_halfedge(VertexHandle(vs[i]), VertexHandle(vs[(i + 1) % vs.size()]));
        if (h.is_valid() && sharp) mode.sharp_edge[size_t(R.mesh.edge_handle(h).idx())] = 1;
      }
      if (c < nclosed)
        for (int v : vs) on_loop[size_t(v)] = 1;
    }
    std::vector<std::vector<int>> sharp_arcs(cur.curves.nodes.size());
    for (size_t a = 0; a < cur.curves.arcs.size(); ++a)
      if (cur.curves.arcs[a].sharp) {
        sharp_arcs[size_t(cur.curves.arcs[a].from)].push_back(int(a));
        sharp_arcs[size_t(cur.curves.arcs[a].to)].push_back(int(a));
      }
    mode.node_slides.assign(cur.curves.nodes.size(), 0);
    for (size_t n = 0; n < cur.curves.nodes.size(); ++n) {
      const int r = E.node_refined[n];
      const size_t s = sharp_arcs[n].size();
      mode.node_slides[n] = r >= 0 && !on_loop[size_t(r)] && (s == 0 || (s == 2 && sharp_arcs[n][0] != sharp_arcs[n][1]));
    }
    const auto faces_of = refinedFacesOf(mesh, R);
    for (const SurfacePoint& p : curves.nodes) mode.anchor.push_back(refinedPoint(mesh, R, faces_of, p));

    auto relaxed = solveGlobal(E, &mode);
    if (!relaxed) {
      stop("relaxed parameterization: " + relaxed.error);
      break;
    }
    const GlobalSolve& G = relaxed.value;
    const TriMesh& M = G.split.mesh;
    step.relaxed_energy = G.param.report.energy;
    step.relaxed_folds = G.param.report.folds;
    if (step.relaxed_folds) {
      stop("the relaxed map folds " + std::to_string(step.relaxed_folds) + " triangles");
      break;
    }
    const SeamlessWalk walk(M, G.cut, G.translation, G.param.uv);
    const std::vector<UV>& dev = G.charts.wedge_uv;
    // Nodes to the preimages of their integer points.
    LayoutCurves next = cur.curves;
    std::vector<char> moved(next.nodes.size(), 0);
    bool failed = false;
    for (size_t n = 0; n < next.nodes.size() && !failed; ++n) {
      const int r = E.node_refined[n];
      if (r < 0 || G.node_fixed[n]) continue;
      const int f0 = (*M.vf_range(VertexHandle(r)).begin()).idx();
      const int w0 = wedgeAt(M, G.cut, f0, r);
      const UV p{std::round(dev[size_t(w0)][0]), std::round(dev[size_t(w0)][1])};
      auto at = walk.locate(f0, p, M.n_faces(), 1e-9);
      if (!at) {
        stop("node " + std::to_string(n) + "'s integer point is not in the relaxed map");
        failed = true;
        break;
      }
      const SurfacePoint q = originalPoint(mesh, R, G, at->first);
      const double shift = scale * (position(mesh, q) - position(mesh, next.nodes[n])).norm();
      if (shift > 1e-3) moved[n] = 1, ++step.moved_nodes, step.max_shift = std::max(step.max_shift, shift);
      next.nodes[n] = q;
    }
    if (failed) break;
    // Free arcs as iso-line segments between their nodes' integer points.
    for (size_t a = 0; a < next.arcs.size() && !failed; ++a) {
      CurveArc& arc = next.arcs[a];
      if (arc.sharp) continue;
      const auto& path = R.curve_vertices[nclosed + a];
      const int f = faceWithEdge(M, path[0], path[1]);
      if (f < 0) {
        stop("arc " + std::to_string(a) + "'s first edge is not in the split mesh");
        failed = true;
        break;
      }
      // The far node's integer point in f's frame, developed along the old arc (an iso-line of
      // the per-patch maps through no cone inside it).
      int fc = f;
      SheetMap to_f{};
      for (size_t i = 1; i + 1 < path.size(); ++i) {
        const int g = faceWithEdge(M, path[i], path[i + 1]);
        auto m = g < 0 ? std::nullopt : fanMap(M, walk, path[i], fc, g);
        if (!m) {
          failed = true;
          break;
        }
        to_f = to_f.after(*m), fc = g;
      }
      if (failed) {
        stop("arc " + std::to_string(a) + " cannot be developed along its old path");
        break;
      }
      const UV pa = dev[size_t(wedgeAt(M, G.cut, f, path.front()))];
      const UV pb = to_f(dev[size_t(wedgeAt(M, G.cut, fc, path.back()))]);
      const UV pa_i{std::round(pa[0]), std::round(pa[1])}, pb_i{std::round(pb[0]), std::round(pb[1])};
      const double len = std::hypot(pb_i[0] - pa_i[0], pb_i[1] - pa_i[1]);
      if (!(len > 0.5) || (std::abs(pb_i[0] - pa_i[0]) > 1e-9 && std::abs(pb_i[1] - pa_i[1]) > 1e-9)) {
        stop("arc " + std::to_string(a) + " is no iso-line segment of the per-patch maps");
        failed = true;
        break;
      }
      const UV dir{(pb_i[0] - pa_i[0]) / len, (pb_i[1] - pa_i[1]) / len};
      const double eps = 1e-7;  // quads: a point just inside the arc's first face
      auto start = walk.locate(f, {pa_i[0] + eps * dir[0], pa_i[1] + eps * dir[1]}, M.n_faces(), 1e-12);
      if (!start) {
        stop("arc " + std::to_string(a) + "'s start is not in the relaxed map");
        failed = true;
        break;
      }
      const SheetMap inv = start->second.inverse();
      const auto trace = walk.trace(start->first.face, inv(pa_i), inv(pb_i));
      if (trace.size() < 2) {
        stop("arc " + std::to_string(a) + ": the iso-line trace leaves the mesh or meets a fold");
        failed = true;
        break;
      }
      // Its ends must be the nodes' new points (both are preimages of the same integer points).
      const double tol = 1e-4 * mean_edge;
      const Vec3 xa = pointOf(M, trace.front()), xb = pointOf(M, trace.back());
      if ((xa - position(mesh, next.nodes[size_t(arc.from)])).norm() > tol ||
          (xb - position(mesh, next.nodes[size_t(arc.to)])).norm() > tol) {
        stop("arc " + std::to_string(a) + ": the iso-line from node " + std::to_string(arc.from) + " does not end at node " +
             std::to_string(arc.to) + " (it winds otherwise round a cone)");
        failed = true;
        break;
      }
      SurfaceCurve c;
      c.points.push_back(next.nodes[size_t(arc.from)]);
      for (size_t i = 1; i + 1 < trace.size(); ++i) {
        const SurfacePoint p = originalPoint(mesh, R, G, trace[i]);
        if (!same_point(mesh, p, c.points.back())) c.points.push_back(p);
      }
      if (c.points.size() > 1 && same_point(mesh, c.points.back(), next.nodes[size_t(arc.to)])) c.points.pop_back();
      c.points.push_back(next.nodes[size_t(arc.to)]);
      arc.curve = std::move(c);
      ++step.retraced_arcs;
    }
    if (failed) break;
    // Sharp arcs re-cut at the nodes that slid along them.
    for (size_t n = 0; n < next.nodes.size(); ++n) {
      if (!moved[n] || sharp_arcs[n].size() != 2) continue;
      CurveArc& a1 = next.arcs[size_t(sharp_arcs[n][0])];
      CurveArc& a2 = next.arcs[size_t(sharp_arcs[n][1])];
      std::vector<SurfacePoint> P = a1.curve.points, Q = a2.curve.points;
      const bool a1_ends = a1.to == int(n), a2_starts = a2.from == int(n);
      if (!a1_ends) std::reverse(P.begin(), P.end());
      if (!a2_starts) std::reverse(Q.begin(), Q.end());
      P.insert(P.end(), Q.begin() + 1, Q.end());
      auto [c1, c2] = splitAt(mesh, P, next.nodes[n]);
      if (!a1_ends) std::reverse(c1.points.begin(), c1.points.end());
      if (!a2_starts) std::reverse(c2.points.begin(), c2.points.end());
      a1.curve = std::move(c1), a2.curve = std::move(c2);
    }
    // Embedded again: same graph, then the constrained parameterization on it.
    auto e = embedLayout(mesh, next);
    if (!e) {
      stop("the moved curves do not embed: " + e.error);
      break;
    }
    try {
      applyReferenceCounts(reference, e.value->layout, "the optimized embedding");
    } catch (const LayoutError& err) {
      stop(err.what());
      break;
    }
    auto g = globalLayoutMaps(e.value);
    if (!g) {
      stop("constrained parameterization after the move: " + g.error);
      break;
    }
    step.energy = g.value->report.seamless.energy;
    step.folds = g.value->report.folds;
    step.anchor_energy = anchorTerm(mesh, next, curves, scale, options.anchor_weight).first;
    const double before = cur.energy + cur.anchor, after = step.energy + step.anchor_energy;
    if (step.folds > cur.folds || !(after < before)) {
      stop(step.folds > cur.folds ? "the moved embedding folds " + std::to_string(step.folds) + " triangles"
                                  : "the energy does not decrease");
      break;
    }
    step.kept = true;
    rep.history.push_back(step);
    ++rep.iterations, rep.moves += step.moved_nodes;
    cur = State{std::move(next), e.value, g.value, step.energy, step.anchor_energy, step.folds};
    if (before - after < options.min_gain * before) break;
  }
  rep.final_energy = cur.energy + cur.anchor;
  rep.initial_energy = rep.initial_energy;
  rep.max_anchor_distance = anchorTerm(mesh, cur.curves, curves, scale, options.anchor_weight).second;
  out.curves = std::move(cur.curves);
  out.embedded = cur.embedded;
  out.maps = cur.maps;
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace isoquad
