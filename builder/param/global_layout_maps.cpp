// The layout's patch maps from one seamless parameterization: field, cut, translations off the
// per-patch maps, solve, and per-patch point location.
#include "param/global_layout_maps.h"

#include <chrono>
#include <cmath>
#include <map>
#include <string>


namespace isoquad {

namespace {

using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;

UV sub(UV a, UV b) { return {a[0] - b[0], a[1] - b[1]}; }
UV add(UV a, UV b) { return {a[0] + b[0], a[1] + b[1]}; }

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

Result<std::shared_ptr<GlobalLayoutMaps>> globalLayoutMaps(std::shared_ptr<const EmbeddedLayout> embedded,
                                                           const GlobalSolveOptions& options) {
  using R = Result<std::shared_ptr<GlobalLayoutMaps>>;
  const auto t0 = std::chrono::steady_clock::now();
  const EmbeddedLayout& E = *embedded;
  const QuadLayout& L = E.layout;
  const TriMesh& Ref = E.cut.refined.mesh;
  auto out = std::make_shared<GlobalLayoutMaps>();
  out->embedded = embedded;
  GlobalLayoutReport& rep = out->report;
  const std::string where = "global parameterization: ";

  for (size_t p = 0; p < L.patches.size(); ++p)
    out->size.push_back({L.arcs[size_t(L.patches[p].sides[0].arc)].count, L.arcs[size_t(L.patches[p].sides[1].arc)].count});
  auto solved = solveGlobal(E, nullptr, options);
  if (!solved) return R::failure(solved.error);
  out->solve = std::make_shared<GlobalSolve>(std::move(solved.value));
  const GlobalSolve& G = *out->solve;
  const SplitMesh& S = G.split;
  const TriMesh& M = S.mesh;
  const CutGraph& C = G.cut;
  const std::vector<int>& layout_patch = G.layout_patch;
  const std::vector<int>& patch_face = G.patch_face;
  rep.faces = M.n_faces();
  rep.field_unexpected = G.field.report.unexpected;
  rep.cones = C.cones.size(), rep.cut_arcs = C.arcs.size();
  rep.seamless = G.param.report;
  const SeamlessParam* param = &G.param;
  const ChartTranslations* charts = &G.charts;
  // Face f's reference chart (its patch's map scaled to n x m, "local") and the developed
  // reference differ by a quarter turn and a translation, dev = R^k local + t; the global map
  // is in the developed reference's gauge, so local = R^-k (uv - t). Faces of one patch that
  // the cut does not separate share (k, t); across the cut they differ by its transition.
  const std::vector<UV>& dev = charts->wedge_uv;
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
  std::vector<UV> uv = param->uv;
  for (int cv = int(Ref.n_vertices()); cv < int(M.n_vertices()); ++cv) {
    if (!S.centroid[size_t(cv)]) continue;
    std::map<int, UV> corner;  // vertex -> local uv
    for (auto f : M.vf_range(VertexHandle(cv)))
      for (int hi : corners(f)) {
        const int v = M.from_vertex_handle(HalfedgeHandle(hi)).idx();
        if (v != cv) corner[v] = toLocal(f.idx(), param->uv[size_t(C.corner_wedge[size_t(hi)])]);
      }
    if (corner.size() != 3) continue;
    UV c{0, 0};
    for (auto& [v, x] : corner) c = add(c, x);
    c = {c[0] / 3, c[1] / 3};
    for (auto f : M.vf_range(VertexHandle(cv)))
      for (int hi : corners(f))
        if (M.from_vertex_handle(HalfedgeHandle(hi)).idx() == cv) uv[size_t(C.corner_wedge[size_t(hi)])] = fromLocal(f.idx(), c);
  }
  // Vertices the refinement round the cones added inside or on a flat triangle (three corners
  // on one arc, flattened by every map where the arc is an iso-line) are as free in the solve
  // as the split vertices: put each at its barycentric point of that triangle's corners'
  // images, on the arc's line, so the pieces of the flat triangle stay flat and fold nothing
  // (one on an edge the flat triangle shares moves along that edge's image, both of whose
  // ends are on the line; only within one patch, whose frame the point is taken in).
  for (int cv = int(Ref.n_vertices()); cv < int(M.n_vertices()); ++cv) {
    int rf = -1;
    bool one_patch = true;
    const int patch = layout_patch[size_t(S.face_origin[size_t((*M.vf_range(VertexHandle(cv)).begin()).idx())])];
    for (auto f : M.vf_range(VertexHandle(cv))) {
      if (G.input.flat_face[size_t(f.idx())]) rf = S.face_origin[size_t(f.idx())];
      one_patch &= layout_patch[size_t(S.face_origin[size_t(f.idx())])] == patch;
    }
    if (rf < 0 || !one_patch) continue;
    std::array<Vec3, 3> p;
    std::array<UV, 3> x{};
    int i = 0, found = 0;
    for (auto rv : Ref.fv_range(FaceHandle(rf))) {
      p[size_t(i)] = Ref.point(rv);
      for (auto f : M.vf_range(rv)) {
        if (S.face_origin[size_t(f.idx())] != rf) continue;
        for (int hi : corners(f))
          if (M.from_vertex_handle(HalfedgeHandle(hi)).idx() == rv.idx())
            x[size_t(i)] = toLocal(f.idx(), param->uv[size_t(C.corner_wedge[size_t(hi)])]), ++found;
        break;
      }
      ++i;
    }
    if (found != 3) continue;
    const std::array<double, 3> b = barycentric3(p, M.point(VertexHandle(cv)));
    UV c{0, 0};
    for (int k = 0; k < 3; ++k) c = add(c, {b[size_t(k)] * x[size_t(k)][0], b[size_t(k)] * x[size_t(k)][1]});
    for (auto f : M.vf_range(VertexHandle(cv)))
      for (int hi : corners(f))
        if (M.from_vertex_handle(HalfedgeHandle(hi)).idx() == cv) uv[size_t(C.corner_wedge[size_t(hi)])] = fromLocal(f.idx(), c);
  }
  // Ears: triangles with all three corners on one arc have zero area in every map in which
  // that arc is an iso-line (the per-patch maps exempt them too). Their flips, when their
  // global area is below a millionth of a quad, cover nothing and are counted apart.
  {
    std::vector<char> flipped;
    countFlipped(M, C, uv, &flipped);
    auto area = [](UV a, UV b, UV c) { return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]); };
    for (auto f : M.faces()) {
      if (!flipped[size_t(f.idx())]) continue;
      std::array<int, 3> h{};
      int i = 0;
      for (auto fh : M.fh_range(f)) h[size_t(i++)] = fh.idx();
      auto ref = [&](int k) { return S.corner_uv[size_t(h[size_t(k)])]; };
      auto glob = [&](int k) { return uv[size_t(C.corner_wedge[size_t(h[size_t(k)])])]; };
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
