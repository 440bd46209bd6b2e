// The seamless parameterization of an embedded layout, constrained or relaxed.
#include "param/global_solve.h"

#include <cmath>
#include <map>
#include <string>

#include "param/global/seamless_walk.h"

namespace isoquad {

namespace {

using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;

// The refined halfedge of face `f` leaving vertex `v` (-1 if v is not a corner of f).
int halfedgeFrom(const TriMesh& m, int f, int v) {
  for (auto h : m.fh_range(FaceHandle(f)))
    if (m.from_vertex_handle(h).idx() == v) return h.idx();
  return -1;
}

std::array<Vec3, 3> facePoints(const TriMesh& m, int f) {
  std::array<Vec3, 3> p;
  int i = 0;
  for (auto h : m.fh_range(FaceHandle(f))) p[size_t(i++)] = m.point(m.from_vertex_handle(h));
  return p;
}

bool hasFeatureEdge(const TriMesh& m, const std::vector<char>& feature, int v) {
  for (auto e : m.ve_range(VertexHandle(v)))
    if (feature[size_t(e.idx())] || m.is_boundary(e)) return true;
  return false;
}

}  // namespace

std::array<double, 3> barycentric3(const std::array<Vec3, 3>& p, const Vec3& x) {
  const Vec3 n = OpenMesh::cross(p[1] - p[0], p[2] - p[0]);
  const double A = OpenMesh::dot(n, n);
  std::array<double, 3> b{};
  for (int i = 0; i < 3; ++i)
    b[size_t(i)] = A > 0 ? OpenMesh::dot(n, OpenMesh::cross(p[size_t((i + 1) % 3)] - x, p[size_t((i + 2) % 3)] - x)) / A : 1.0 / 3;
  return b;
}

std::pair<int, std::array<double, 3>> splitFacePoint(const GlobalSolve& g, const TriMesh& refined, int rf,
                                                     std::array<double, 3> bary) {
  const std::array<Vec3, 3> rp = facePoints(refined, rf);
  const Vec3 x = bary[0] * rp[0] + bary[1] * rp[1] + bary[2] * rp[2];
  int best = -1;
  std::array<double, 3> best_b{};
  double best_min = -1e300;
  const TriMesh& M = g.split.mesh;
  for (auto f : M.faces()) {
    if (g.split.face_origin[size_t(f.idx())] != rf) continue;
    const auto b = barycentric3(facePoints(M, f.idx()), x);
    const double lo = std::min({b[0], b[1], b[2]});
    if (lo > best_min) best_min = lo, best = f.idx(), best_b = b;
  }
  return {best, best_b};
}

Result<GlobalSolve> solveGlobal(const EmbeddedLayout& E, const RelaxedMode* relaxed, const GlobalSolveOptions& options) {
  using R = Result<GlobalSolve>;
  const QuadLayout& L = E.layout;
  const TriMesh& Ref = E.cut.refined.mesh;
  const std::string where = "global parameterization: ";
  GlobalSolve g;

  // Patch sizes in quads and the per-patch maps as charts of the refined faces.
  std::vector<UV> refined_uv(Ref.n_halfedges(), UV{0, 0});
  std::vector<char> corner_set(Ref.n_halfedges(), 0);
  g.layout_patch.assign(Ref.n_faces(), -1);
  g.patch_face.assign(Ref.n_faces(), -1);
  std::vector<std::array<int, 2>> node_corner;  // (vertex on a patch's border, refined face of that patch there)
  g.node_of_vertex.assign(Ref.n_vertices(), -1);
  for (size_t n = 0; n < E.node_refined.size(); ++n)
    if (E.node_refined[n] >= 0) g.node_of_vertex[size_t(E.node_refined[n])] = int(n);
  for (size_t p = 0; p < L.patches.size(); ++p) {
    const int n = L.arcs[size_t(L.patches[p].sides[0].arc)].count, m = L.arcs[size_t(L.patches[p].sides[1].arc)].count;
    if (n < 1 || m < 1) return R::failure(where + "patch " + std::to_string(p) + " has no counts");
    const Patch& P = E.cut.patches[size_t(E.cut_patch[p])];
    const PlanarMap& map = E.maps[p];
    if (map.reversed)
      return R::failure(where + "patch " + std::to_string(p) + "'s square map mirrors its faces: it is no chart of them");
    for (auto pf : P.mesh.faces()) {
      const int rf = P.face_refined[size_t(pf.idx())];
      g.layout_patch[size_t(rf)] = int(p);
      g.patch_face[size_t(rf)] = pf.idx();
      for (auto ph : P.mesh.fh_range(pf)) {
        const int pv = P.mesh.from_vertex_handle(ph).idx();
        const int h = halfedgeFrom(Ref, rf, P.vertex_refined[size_t(pv)]);
        if (h < 0) return R::failure(where + "patch " + std::to_string(p) + ": a face's corner is not on its refined face");
        refined_uv[size_t(h)] = {map.uv[size_t(pv)].x() * n, map.uv[size_t(pv)].y() * m};
        corner_set[size_t(h)] = 1;
      }
    }
    for (auto pv : P.mesh.vertices())
      if (P.mesh.is_boundary(pv)) {
        const int rv = P.vertex_refined[size_t(pv.idx())];
        node_corner.push_back({rv, P.face_refined[size_t((*P.mesh.vf_range(pv).begin()).idx())]});
      }
  }
  for (auto f : Ref.faces())
    for (auto h : Ref.fh_range(f))
      if (!corner_set[size_t(h.idx())])
        return R::failure(where + "refined face " + std::to_string(f.idx()) + " belongs to no layout patch");

  // Relaxed: the free arcs are no features; sharp curves (and the boundary) still are.
  if (relaxed && relaxed->sharp_edge.size() != Ref.n_edges())
    return R::failure(where + "relaxed mode needs one sharp flag per refined edge");
  g.split = splitFeatureCorners(Ref, relaxed ? relaxed->sharp_edge : E.cut.refined.on_curve, refined_uv);
  // One quad per 1 / scale length: the layout's mean, total count over total arc length.
  double count = 0, length = 0;
  for (const LayoutArc& a : L.arcs) {
    count += a.count;
    for (size_t i = 1; i < a.polyline.size(); ++i) length += (a.polyline[i] - a.polyline[i - 1]).norm();
  }
  if (!(length > 0)) return R::failure(where + "the layout's arcs have no length");
  const double scale = count / length;
  if (options.refine_round_cones) {
    std::vector<int> seeds;
    for (size_t n = 0; n < L.nodes.size(); ++n)
      if (L.nodes[n].irregular && n < E.node_refined.size() && E.node_refined[n] >= 0) seeds.push_back(E.node_refined[n]);
    g.refinement = refineRoundVertices(g.split, seeds,
                                       {options.refine_radius / scale, options.refine_edge / scale, options.refine_levels});
  }
  const SplitMesh& S = g.split;
  const TriMesh& M = S.mesh;
  std::vector<int> valence(Ref.n_vertices(), 0);  // patch corners at each node
  for (auto [rv, rf] : node_corner)
    if (g.node_of_vertex[size_t(rv)] >= 0) ++valence[size_t(rv)];
  CrossFieldInput fin;
  fin.feature_edge = S.feature;
  // Every sector of a feature vertex on a patch's border is prescribed, not read off its angle:
  // at a node one quarter turn per patch corner (so the node gets the layout's index),
  // elsewhere a straight grid line (two quarters per patch) -- an arc inserted into a coarse
  // mesh zig-zags, and its angles would round to spurious corners. Relaxed, the vertices of
  // free arcs are no feature vertices, and an interior irregular node is a prescribed cone.
  for (auto [rv, rf] : node_corner) {
    if (relaxed && !hasFeatureEdge(M, S.feature, rv)) continue;
    int face = -1;
    for (auto f : M.vf_range(VertexHandle(rv)))
      if (S.face_origin[size_t(f.idx())] == rf) face = f.idx();
    fin.corners.push_back({rv, face, g.node_of_vertex[size_t(rv)] >= 0 ? 1 : 2});
  }
  if (relaxed)
    for (size_t v = 0; v < Ref.n_vertices(); ++v)
      if (g.node_of_vertex[v] >= 0 && !hasFeatureEdge(M, S.feature, int(v)) && valence[v] != 4)
        fin.singularities.push_back({int(v), 4 - valence[v]});

  auto field = computeCrossField(M, fin);
  if (!field) return R::failure(where + "cross field: " + field.error);
  g.field = std::move(field.value);
  if (g.field.report.unexpected)
    return R::failure(where + "the cross field has " + std::to_string(g.field.report.unexpected) +
                      " singularities the layout does not have");
  auto cut = cutThroughCones(M, g.field);
  if (!cut) return R::failure(where + cut.error);
  g.cut = std::move(cut.value);
  // Tolerance in quad units: the two patches of an arc place its vertices by the same arc
  // length fractions times the same count, so they agree up to rounding.
  auto charts = translationsFromCharts(M, g.cut, S.corner_uv, 1e-7);
  if (!charts) return R::failure(where + "the per-patch maps as charts: " + charts.error);
  g.charts = std::move(charts.value);
  auto translation = integerTranslations(g.charts);
  if (!translation) return R::failure(where + "the per-patch maps' translations: " + translation.error);
  g.translation = translation.value;

  SeamlessInput& sin = g.input;
  sin.scale = scale;
  sin.translation = g.translation;
  sin.iso_edge = S.feature;
  // Nodes at their integer points of the per-patch maps (each wedge round them): all of them
  // constrained; relaxed, the cones, the feature corners and the coordinate a feature node
  // cannot leave without leaving its feature (the one constant along its feature edges).
  const CutGraph& C = g.cut;
  const std::vector<UV>& dev = g.charts.wedge_uv;
  g.node_fixed.assign(E.node_refined.size(), 0);
  SeamlessWalk walk(M, C, g.translation, dev);
  for (size_t n = 0; n < E.node_refined.size(); ++n) {
    const int r = E.node_refined[n];
    if (r < 0) continue;
    std::map<int, int> face_of_wedge;
    for (auto h : M.voh_range(VertexHandle(r)))
      if (!M.is_boundary(h)) face_of_wedge.emplace(C.corner_wedge[size_t(h.idx())], M.face_handle(h).idx());
    std::array<bool, 2> fix{true, true};
    if (relaxed && !std::binary_search(C.cones.begin(), C.cones.end(), r)) {
      if (!hasFeatureEdge(M, S.feature, r)) {
        fix = {false, false};
      } else if (n < relaxed->node_slides.size() && relaxed->node_slides[n]) {
        fix = {false, false};
        for (auto h : M.voh_range(VertexHandle(r))) {
          if (!S.feature[size_t(M.edge_handle(h).idx())] && !M.is_boundary(M.edge_handle(h))) continue;
          const auto fh = M.is_boundary(h) ? M.opposite_halfedge_handle(h) : h;
          const auto nh = M.next_halfedge_handle(fh);
          // fh runs from r (or into r when h was the boundary side).
          const UV a = dev[size_t(C.corner_wedge[size_t(fh.idx())])], b = dev[size_t(C.corner_wedge[size_t(nh.idx())])];
          const double du = std::abs(a[0] - b[0]), dv = std::abs(a[1] - b[1]);
          if (du <= 1e-6 * (1 + dv)) fix[0] = true;
          if (dv <= 1e-6 * (1 + du)) fix[1] = true;
        }
      }
    }
    g.node_fixed[n] = fix[0] && fix[1];
    for (auto [w, f] : face_of_wedge)
      for (int c = 0; c < 2; ++c) {
        const double x = dev[size_t(w)][size_t(c)];
        if (std::abs(x - std::round(x)) > 1e-6)
          return R::failure(where + "node " + std::to_string(n) + " is not at an integer point of the per-patch maps (" +
                            std::to_string(x) + ")");
        if (fix[size_t(c)]) sin.fixed.push_back({r, f, c, std::round(x)});
      }
    // The anchor: the node's integer point, in the frame of the face holding its anchor.
    if (!relaxed || g.node_fixed[n] || n >= relaxed->anchor.size() || relaxed->anchor[n].first < 0 ||
        !(relaxed->anchor_weight > 0) || face_of_wedge.empty())
      continue;
    const auto [af, ab] = splitFacePoint(g, Ref, relaxed->anchor[n].first, relaxed->anchor[n].second);
    const auto [w0, f0] = *face_of_wedge.begin();
    const auto maps = walk.unfold(f0, M.n_faces());
    if (af < 0 || !maps[size_t(af)]) continue;
    const UV p{std::round(dev[size_t(w0)][0]), std::round(dev[size_t(w0)][1])};
    sin.soft.push_back({af, ab, maps[size_t(af)]->inverse()(p), relaxed->anchor_weight});
  }
  // Constrained, the per-patch maps developed keep every constraint (the nodes' integer points,
  // the arcs' iso-values, the translations read off them): folds that reweighting leaves are
  // pinned to them locally. Relaxed, their arcs are not the map's, so no reference.
  if (!relaxed) sin.reference = dev;
  // Faces whose refined triangle has its three corners on one arc (an arc inserted into a coarse
  // mesh can turn inside a triangle): every map in which that arc is an iso-line flattens it,
  // the per-patch maps too, so its flips (or its split children's) are no folds.
  sin.flat_face.assign(M.n_faces(), 0);
  for (auto f : M.faces()) {
    std::array<UV, 3> r{};
    int i = 0;
    for (auto h : Ref.fh_range(FaceHandle(S.face_origin[size_t(f.idx())]))) r[size_t(i++)] = refined_uv[size_t(h.idx())];
    const double area = (r[1][0] - r[0][0]) * (r[2][1] - r[0][1]) - (r[1][1] - r[0][1]) * (r[2][0] - r[0][0]);
    sin.flat_face[size_t(f.idx())] = std::abs(area) < 1e-12;
  }
  auto param = solveSeamless(M, C, sin);
  if (!param) return R::failure(where + param.error);
  g.param = std::move(param.value);
  return R::success(std::move(g));
}

}  // namespace isoquad
