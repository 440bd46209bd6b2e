// The layout's patch maps from one seamless parameterization: field, cut, translations off the
// per-patch maps, solve, and per-patch point location.
#include "param/global_layout_maps.h"

#include <chrono>
#include <cmath>
#include <map>
#include <string>

#include "param/global/chart_translations.h"
#include "param/global/cut_graph.h"
#include "param/split_feature_corners.h"

namespace isoquad {

namespace {

using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;

UV sub(UV a, UV b) { return {a[0] - b[0], a[1] - b[1]}; }
UV add(UV a, UV b) { return {a[0] + b[0], a[1] + b[1]}; }

// The refined halfedge of face `f` leaving vertex `v` (-1 if v is not a corner of f).
int halfedgeFrom(const TriMesh& m, int f, int v) {
  for (auto h : m.fh_range(FaceHandle(f)))
    if (m.from_vertex_handle(h).idx() == v) return h.idx();
  return -1;
}


}  // namespace

std::function<Vec3(double, double)> GlobalLayoutMaps::patchMap(int p) const {
  const UvLocator* loc = locators[size_t(p)].get();
  const TriMesh* mesh = &patch_mesh[size_t(p)];
  const std::array<int, 2> nm = size[size_t(p)];
  return [loc, mesh, nm, p](double u, double v) {
    // Point location tolerance: a grid point on a patch side lies on the uv domain's border
    // up to the solve's rounding (iso-lines are exact up to it).
    auto s = loc->locate(Eigen::Vector2d(u * nm[0], v * nm[1]), 1e-7 * (1 + nm[0] + nm[1]));
    if (!s)
      throw LayoutError("patch " + std::to_string(p) + " global map: (" + std::to_string(u) + ", " + std::to_string(v) +
                        "): " + s.error);
    return position(*mesh, s.value);
  };
}

Result<std::shared_ptr<GlobalLayoutMaps>> globalLayoutMaps(std::shared_ptr<const EmbeddedLayout> embedded) {
  using R = Result<std::shared_ptr<GlobalLayoutMaps>>;
  const auto t0 = std::chrono::steady_clock::now();
  const EmbeddedLayout& E = *embedded;
  const QuadLayout& L = E.layout;
  const TriMesh& Ref = E.cut.refined.mesh;
  auto out = std::make_shared<GlobalLayoutMaps>();
  out->embedded = embedded;
  GlobalLayoutReport& rep = out->report;
  const std::string where = "global parameterization: ";

  // Patch sizes in quads and the per-patch maps as charts of the refined faces.
  std::vector<UV> refined_uv(Ref.n_halfedges(), UV{0, 0});
  std::vector<char> corner_set(Ref.n_halfedges(), 0);
  std::vector<int> layout_patch(Ref.n_faces(), -1);
  std::vector<int> patch_face(Ref.n_faces(), -1);  // refined face -> its face in its cut patch
  std::vector<std::array<int, 2>> node_corner;  // (vertex on a patch's border, refined face of that patch there)
  std::vector<char> is_node(Ref.n_vertices(), 0);
  for (int r : E.node_refined)
    if (r >= 0) is_node[size_t(r)] = 1;
  for (size_t p = 0; p < L.patches.size(); ++p) {
    const int n = L.arcs[size_t(L.patches[p].sides[0].arc)].count, m = L.arcs[size_t(L.patches[p].sides[1].arc)].count;
    if (n < 1 || m < 1) return R::failure(where + "patch " + std::to_string(p) + " has no counts");
    out->size.push_back({n, m});
    const Patch& P = E.cut.patches[size_t(E.cut_patch[p])];
    const PlanarMap& map = E.maps[p];
    if (map.reversed)
      return R::failure(where + "patch " + std::to_string(p) + "'s square map mirrors its faces: it is no chart of them");
    for (auto pf : P.mesh.faces()) {
      const int rf = P.face_refined[size_t(pf.idx())];
      layout_patch[size_t(rf)] = int(p);
      patch_face[size_t(rf)] = pf.idx();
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

  const SplitMesh S = splitFeatureCorners(Ref, E.cut.refined.on_curve, refined_uv);
  const TriMesh& M = S.mesh;
  rep.faces = M.n_faces();
  CrossFieldInput fin;
  fin.feature_edge = S.feature;
  // Every sector of a patch's border is prescribed, not read off its angle: at a corner one
  // quad corner (one quarter turn, so the node gets the layout's index), elsewhere a straight
  // grid line (two quarters) -- an arc inserted into a coarse mesh zig-zags, and its angles
  // would round to spurious corners.
  for (auto [rv, rf] : node_corner) {
    int face = -1;
    for (auto f : M.vf_range(VertexHandle(rv)))
      if (S.face_origin[size_t(f.idx())] == rf) face = f.idx();
    fin.corners.push_back({rv, face, is_node[size_t(rv)] ? 1 : 2});
  }

  auto field = computeCrossField(M, fin);
  if (!field) return R::failure(where + "cross field: " + field.error);
  rep.field_unexpected = field.value.report.unexpected;
  if (rep.field_unexpected)
    return R::failure(where + "the cross field has " + std::to_string(rep.field_unexpected) +
                      " singularities the layout does not have");
  auto cut = cutThroughCones(M, field.value);
  if (!cut) return R::failure(where + cut.error);
  rep.cones = cut.value.cones.size(), rep.cut_arcs = cut.value.arcs.size();
  // Tolerance in quad units: the two patches of an arc place its vertices by the same arc
  // length fractions times the same count, so they agree up to rounding.
  auto charts = translationsFromCharts(M, cut.value, S.corner_uv, 1e-7);
  if (!charts) return R::failure(where + "the per-patch maps as charts: " + charts.error);
  auto translation = integerTranslations(charts.value);
  if (!translation) return R::failure(where + "the per-patch maps' translations: " + translation.error);

  SeamlessInput sin;
  // One quad per `scale` length: the layout's mean, total count over total arc length.
  double count = 0, length = 0;
  for (const LayoutArc& a : L.arcs) {
    count += a.count;
    for (size_t i = 1; i < a.polyline.size(); ++i) length += (a.polyline[i] - a.polyline[i - 1]).norm();
  }
  if (!(length > 0)) return R::failure(where + "the layout's arcs have no length");
  sin.scale = count / length;
  sin.translation = translation.value;
  sin.iso_edge = S.feature;
  // Every node at its integer point of the per-patch maps (each wedge round it).
  const CutGraph& C = cut.value;
  for (size_t n = 0; n < E.node_refined.size(); ++n) {
    const int r = E.node_refined[n];
    if (r < 0) continue;
    std::map<int, int> face_of_wedge;
    for (auto h : M.voh_range(VertexHandle(r)))
      if (!M.is_boundary(h)) face_of_wedge.emplace(C.corner_wedge[size_t(h.idx())], M.face_handle(h).idx());
    for (auto [w, f] : face_of_wedge)
      for (int c = 0; c < 2; ++c) {
        const double x = charts.value.wedge_uv[size_t(w)][size_t(c)];
        if (std::abs(x - std::round(x)) > 1e-6)
          return R::failure(where + "node " + std::to_string(n) + " is not at an integer point of the per-patch maps (" +
                            std::to_string(x) + ")");
        sin.fixed.push_back({r, f, c, std::round(x)});
      }
  }
  auto param = solveSeamless(M, C, sin);
  if (!param) return R::failure(where + param.error);
  rep.seamless = param.value.report;
  // Face f's reference chart (its patch's map scaled to n x m, "local") and the developed
  // reference differ by a quarter turn and a translation, dev = R^k local + t; the global map
  // is in the developed reference's gauge, so local = R^-k (uv - t). Faces of one patch that
  // the cut does not separate share (k, t); across the cut they differ by its transition.
  const std::vector<UV>& dev = charts.value.wedge_uv;
  std::vector<std::pair<int, UV>> frame(M.n_faces());
  auto corners = [&](OpenMesh::FaceHandle f) {
    std::array<int, 3> h{};
    int i = 0;
    for (auto fh : M.fh_range(f)) h[size_t(i++)] = fh.idx();
    return h;
  };
  for (auto f : M.faces()) {
    const auto h = corners(f);
    auto w = [&](int k) { return size_t(C.corner_wedge[size_t(h[size_t(k)])]); };
    const UV el = sub(S.corner_uv[size_t(h[1])], S.corner_uv[size_t(h[0])]), ed = sub(dev[w(1)], dev[w(0)]);
    const double turn = std::atan2(ed[1], ed[0]) - std::atan2(el[1], el[0]);
    const int k = int(((std::lround(turn / (M_PI / 2)) % 4) + 4) % 4);
    frame[size_t(f.idx())] = {k, sub(dev[w(0)], rotateQuarter(k, S.corner_uv[size_t(h[0])]))};
  }
  auto toLocal = [&](int f, UV x) { return rotateQuarter(4 - frame[size_t(f)].first, sub(x, frame[size_t(f)].second)); };
  auto fromLocal = [&](int f, UV x) { return add(rotateQuarter(frame[size_t(f)].first, x), frame[size_t(f)].second); };
  // The split vertices only let the field turn through a one-triangle corner; their uv is
  // free in the solve, which near a corner can push one out of its triangle's image. Put each
  // at the centroid of its triangle's image instead, so its three triangles are as positive
  // as that image: the centroid is taken in the patch's frame and written into each wedge
  // through its face's frame, which keeps the transitions where the cut runs through it.
  std::vector<UV> uv = param.value.uv;
  for (int cv = int(Ref.n_vertices()); cv < int(M.n_vertices()); ++cv) {
    std::map<int, UV> corner;  // vertex -> local uv
    for (auto f : M.vf_range(VertexHandle(cv)))
      for (int hi : corners(f)) {
        const int v = M.from_vertex_handle(HalfedgeHandle(hi)).idx();
        if (v != cv) corner[v] = toLocal(f.idx(), param.value.uv[size_t(C.corner_wedge[size_t(hi)])]);
      }
    if (corner.size() != 3) continue;
    UV c{0, 0};
    for (auto& [v, x] : corner) c = add(c, x);
    c = {c[0] / 3, c[1] / 3};
    for (auto f : M.vf_range(VertexHandle(cv)))
      for (int hi : corners(f))
        if (M.from_vertex_handle(HalfedgeHandle(hi)).idx() == cv) uv[size_t(C.corner_wedge[size_t(hi)])] = fromLocal(f.idx(), c);
  }
  // Ears: triangles with all three corners on one arc have zero area in every map in which
  // that arc is an iso-line (the per-patch maps exempt them too). Their flips, when their
  // global area is below a millionth of a quad, cover nothing and are counted apart.
  {
    std::vector<char> flipped;
    countFlipped(M, cut.value, uv, &flipped);
    auto area = [](UV a, UV b, UV c) { return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]); };
    for (auto f : M.faces()) {
      if (!flipped[size_t(f.idx())]) continue;
      std::array<int, 3> h{};
      int i = 0;
      for (auto fh : M.fh_range(f)) h[size_t(i++)] = fh.idx();
      auto ref = [&](int k) { return S.corner_uv[size_t(h[size_t(k)])]; };
      auto glob = [&](int k) { return uv[size_t(cut.value.corner_wedge[size_t(h[size_t(k)])])]; };
      const bool ear = std::abs(area(ref(0), ref(1), ref(2))) < 1e-12 && std::abs(area(glob(0), glob(1), glob(2))) < 1e-6;
      rep.ears += ear;

      rep.folds += !ear;
    }
  }

  // Per patch: its faces as one mesh, drawn at the global map in the patch's frame.
  out->patch_mesh.resize(L.patches.size());
  std::vector<std::vector<Eigen::Vector2d>> local(L.patches.size());
  std::vector<std::map<int, int>> vertex_of(L.patches.size());
  for (auto f : M.faces()) {
    const size_t p = size_t(layout_patch[size_t(S.face_origin[size_t(f.idx())])]);
    TriMesh& pm = out->patch_mesh[p];
    const auto h = corners(f);
    auto w = [&](int k) { return size_t(C.corner_wedge[size_t(h[size_t(k)])]); };
    std::array<VertexHandle, 3> pv;
    // A patch vertex per copy the cut made (a patch can meet itself along an arc: the torus'),
    // the split vertices each their own.
    const Patch& P = E.cut.patches[size_t(E.cut_patch[p])];
    const auto pf = OpenMesh::FaceHandle(patch_face[size_t(S.face_origin[size_t(f.idx())])]);
    for (int c = 0; c < 3; ++c) {
      const UV x = toLocal(f.idx(), uv[w(c)]);
      const int mv = M.from_vertex_handle(HalfedgeHandle(h[size_t(c)])).idx();
      int key = int(P.mesh.n_vertices()) + mv;
      if (mv < int(Ref.n_vertices()))
        for (auto v : P.mesh.fv_range(pf))
          if (P.vertex_refined[size_t(v.idx())] == mv) key = v.idx();
      auto [it, fresh] = vertex_of[p].emplace(key, int(pm.n_vertices()));
      if (fresh) {
        pm.add_vertex(M.point(VertexHandle(mv)));
        local[p].emplace_back(x[0], x[1]);
      } else {
        const Eigen::Vector2d& y = local[p][size_t(it->second)];
        rep.frame_mismatch = std::max(rep.frame_mismatch, std::hypot(y.x() - x[0], y.y() - x[1]));
      }
      pv[size_t(c)] = VertexHandle(it->second);
    }
    if (!pm.add_face(pv[0], pv[1], pv[2]).is_valid())
      return R::failure(where + "patch " + std::to_string(p) + "'s faces do not make a manifold mesh");
  }
  // Copies of a patch vertex seen from faces the cut separates must agree: the map is seamless.
  if (rep.frame_mismatch > 1e-6)
    return R::failure(where + "a patch vertex gets points " + std::to_string(rep.frame_mismatch) +
                      " quads apart from its faces: the map is not seamless inside a patch");
  for (size_t p = 0; p < L.patches.size(); ++p)
    out->locators.push_back(std::make_unique<UvLocator>(out->patch_mesh[p], std::move(local[p])));
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return R::success(std::move(out));
}

}  // namespace isoquad
