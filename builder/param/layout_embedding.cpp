// Reading the quad layout off the mesh cut along its curves, and the patch maps.
#include "param/layout_embedding.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <tuple>

#include "surface/harmonic.h"

namespace isoquad {

namespace {

using OpenMesh::VertexHandle;

struct Side {
  std::vector<int> refined;  // refined vertices from corner k to corner k+1
};

struct RawPatch {
  int cut_patch = -1;
  std::array<int, 4> corner_nodes;     // counter-clockwise, smallest node first
  std::array<int, 4> corner_vertices;  // patch vertices, same order
  std::array<std::vector<int>, 4> sides;
  std::array<int, 4> side_arcs{-1, -1, -1, -1};  // the decomposition's arc under each side (-1: none found)
};

// Names a piece of the cut, with its centroid so that it can be found on the surface.
std::string patchName(const CutMesh& cut, int p) {
  const TriMesh& m = cut.patches[p].mesh;
  Vec3 c(0, 0, 0);
  for (auto v : m.vertices()) c += m.point(v);
  if (m.n_vertices()) c /= double(m.n_vertices());
  char at[96];
  std::snprintf(at, sizeof at, " round (%.4g, %.4g, %.4g)", c[0], c[1], c[2]);
  return "layout patch (cut piece " + std::to_string(p) + ", " + std::to_string(m.n_faces()) + " faces" + at + ")";
}

}  // namespace

std::function<Vec3(double, double)> EmbeddedLayout::patchMap(int p) const {
  const UvLocator* loc = locators[p].get();
  const TriMesh* mesh = &cut.patches[cut_patch[p]].mesh;
  return [loc, mesh, p](double u, double v) {
    auto s = loc->locate(Eigen::Vector2d(u, v), 1e-7);
    if (!s) throw LayoutError("patch " + std::to_string(p) + " map: (" + std::to_string(u) + ", " + std::to_string(v) + "): " + s.error);
    return position(*mesh, s.value);
  };
}

Result<std::shared_ptr<EmbeddedLayout>> embedLayout(const TriMesh& mesh, const LayoutCurves& curves) {
  using R = Result<std::shared_ptr<EmbeddedLayout>>;
  auto out = std::make_shared<EmbeddedLayout>();
  std::vector<SurfaceCurve> all = curves.closed_sharp;
  for (const CurveArc& a : curves.arcs) all.push_back(a.curve);
  auto cut = cut_along(mesh, all);
  if (!cut) return R::failure("cutting along the layout arcs failed: " + cut.error);
  out->cut = std::move(cut.value);
  const CutMesh& C = out->cut;
  const size_t nclosed = curves.closed_sharp.size();

  std::map<int, int> node_of_refined;
  for (size_t a = 0; a < curves.arcs.size(); ++a) {
    const auto& ids = C.refined.curve_vertices[nclosed + a];
    for (auto [r, n] : {std::pair{ids.front(), curves.arcs[a].from}, std::pair{ids.back(), curves.arcs[a].to}}) {
      auto [it, fresh] = node_of_refined.emplace(r, n);
      if (!fresh && it->second != n)
        return R::failure("nodes " + std::to_string(it->second) + " and " + std::to_string(n) + " fall on the same point");
    }
  }
  std::set<int> sharp_refined;  // refined vertices on closed sharp curves
  for (size_t c = 0; c < nclosed; ++c) sharp_refined.insert(C.refined.curve_vertices[c].begin(), C.refined.curve_vertices[c].end());
  std::set<std::pair<int, int>> sharp_pairs;
  for (const CurveArc& a : curves.arcs)
    if (a.sharp) sharp_pairs.insert({std::min(a.from, a.to), std::max(a.from, a.to)});
  // Loop arcs (from == to, the torus) and arcs sharing both end nodes (genus g: two pants
  // glued along two loops): their end nodes cannot order or orient them, their curves do
  // (the decomposition makes them in the same order on every instance). Refined vertex inside
  // an arc -> (arc, position along its curve).
  std::map<int, std::pair<int, size_t>> loop_pos;
  for (size_t a = 0; a < curves.arcs.size(); ++a) {
    const auto& ids = C.refined.curve_vertices[nclosed + a];
    for (size_t i = 1; i + 1 < ids.size(); ++i) loop_pos[ids[i]] = {int(a), i};
  }
  // The arc a side (refined vertices, corner to corner) runs along, and whether it walks the
  // curve's direction; (-1, true) for a side with no inner vertex on an arc.
  auto loopSide = [&](const std::vector<int>& side) -> std::pair<int, bool> {
    if (side.size() < 3 || !loop_pos.count(side[1]) || !loop_pos.count(side[side.size() - 2])) return {-1, true};
    return {loop_pos[side[1]].first, loop_pos[side[1]].second < loop_pos[side[side.size() - 2]].second};
  };

  // Patches: one boundary loop, four corners, counter-clockwise sides.
  std::vector<RawPatch> raw;
  for (size_t p = 0; p < C.patches.size(); ++p) {
    const Patch& P = C.patches[p];
    if (auto d = check_disk(P.mesh); !d) return R::failure(patchName(C, int(p)) + ": " + d.error);
    std::vector<int> loop = boundary_loops(P.mesh).front();
    std::reverse(loop.begin(), loop.end());  // boundary halfedges run clockwise; faces counter-clockwise
    std::vector<size_t> at;
    for (size_t i = 0; i < loop.size(); ++i)
      if (node_of_refined.count(P.vertex_refined[loop[i]])) at.push_back(i);
    if (at.size() != 4)
      return R::failure(patchName(C, int(p)) + " has " + std::to_string(at.size()) + " corner nodes, a quad layout patch needs 4");
    // Corner 0: the smallest node; among copies of one node (the torus' patch), the corner
    // where the lowest loop arc starts walked along its curve.
    auto cornerKey = [&](size_t k) {
      std::vector<int> side;
      for (size_t i = at[k];; i = (i + 1) % loop.size()) {
        side.push_back(P.vertex_refined[loop[i]]);
        if (i == at[(k + 1) % 4]) break;
      }
      auto [arc, forward] = loopSide(side);
      return std::tuple{node_of_refined[P.vertex_refined[loop[at[k]]]], arc, !forward};
    };
    size_t first = 0;
    for (size_t k = 1; k < 4; ++k)
      if (cornerKey(k) < cornerKey(first)) first = k;
    RawPatch rp;
    rp.cut_patch = int(p);
    for (size_t k = 0; k < 4; ++k) {
      size_t i0 = at[(first + k) % 4], i1 = at[(first + k + 1) % 4];
      rp.corner_vertices[k] = loop[i0];
      rp.corner_nodes[k] = node_of_refined[P.vertex_refined[loop[i0]]];
      for (size_t i = i0;; i = (i + 1) % loop.size()) {
        rp.sides[k].push_back(P.vertex_refined[loop[i]]);
        if (i == i1) break;
      }
    }
    raw.push_back(std::move(rp));
  }
  // Patches with the same corner nodes (possible once arcs share end nodes) by their sides' arcs.
  for (RawPatch& rp : raw)
    for (int k = 0; k < 4; ++k) rp.side_arcs[size_t(k)] = loopSide(rp.sides[size_t(k)]).first;
  std::sort(raw.begin(), raw.end(), [](const RawPatch& a, const RawPatch& b) {
    return std::tie(a.corner_nodes, a.side_arcs) < std::tie(b.corner_nodes, b.side_arcs);
  });
  for (size_t i = 1; i < raw.size(); ++i)
    if (raw[i].corner_nodes == raw[i - 1].corner_nodes && raw[i].side_arcs == raw[i - 1].side_arcs)
      return R::failure("two patches have the same corner nodes: their order would not be the same on every instance");

  // Arcs: one per distinct side, keyed by its refined vertices, ordered by their end nodes.
  std::map<std::vector<int>, std::pair<int, int>> sides;  // canonical vertices -> (from, to)
  for (const RawPatch& rp : raw)
    for (int k = 0; k < 4; ++k) {
      std::vector<int> s = rp.sides[k];
      int a = rp.corner_nodes[k], b = rp.corner_nodes[(k + 1) % 4];
      if (a > b) std::reverse(s.begin(), s.end()), std::swap(a, b);
      if (a == b) {
        auto [arc, forward] = loopSide(s);
        if (arc < 0) return R::failure("a patch side starts and ends at node " + std::to_string(a));
        if (!forward) std::reverse(s.begin(), s.end());
      }
      sides.emplace(std::move(s), std::pair{a, b});
    }
  // Keyed by the end nodes, and for loop arcs also by the arc (two loops share their ends).
  std::map<std::pair<int, int>, int> between;  // sides per pair of end nodes
  for (auto& [verts, ends] : sides) ++between[ends];
  std::map<std::tuple<int, int, int>, const std::vector<int>*> by_nodes;
  for (auto& [verts, ends] : sides)
    if (!by_nodes.emplace(std::tuple{ends.first, ends.second, between[ends] > 1 || ends.first == ends.second ? loopSide(verts).first : -1}, &verts).second)
      return R::failure("two arcs join nodes " + std::to_string(ends.first) + " and " + std::to_string(ends.second) +
                        ": their order would not be the same on every instance");
  QuadLayout& L = out->layout;
  L.nodes.resize(curves.nodes.size());
  out->node_refined.assign(curves.nodes.size(), -1);
  for (auto [r, n] : node_of_refined) {
    out->node_refined[size_t(n)] = r;
    L.nodes[n].position = C.refined.mesh.point(VertexHandle(r));
    L.nodes[n].on_sharp = curves.node_sharp[n];
    const SurfacePoint& sp = curves.nodes[n];
    auto faces = incident_faces(mesh, sp);
    if (!faces.empty()) {
      FaceLocation fl;
      fl.face = faces.front().idx();
      barycentric_in_face(mesh, sp, faces.front(), fl.bary);
      L.nodes[n].location = fl;
    }
  }
  std::map<const std::vector<int>*, int> arc_of;
  for (auto& [key, verts] : by_nodes) {
    const std::pair<int, int> ends{std::get<0>(key), std::get<1>(key)};
    LayoutArc arc;
    arc.from = ends.first, arc.to = ends.second;
    bool on_closed = true;
    for (int r : *verts) {
      arc.polyline.push_back(C.refined.mesh.point(VertexHandle(r)));
      on_closed = on_closed && sharp_refined.count(r);
    }
    arc.sharp = sharp_pairs.count(ends) || (nclosed && on_closed);
    arc_of[verts] = int(L.arcs.size());
    L.arcs.push_back(std::move(arc));
  }
  for (size_t p = 0; p < raw.size(); ++p) {
    LayoutPatch lp;
    lp.id = int(p);
    for (int k = 0; k < 4; ++k) {
      std::vector<int> s = raw[p].sides[k];
      const bool forward = sides.count(s) > 0;  // arcs run from the smaller node (loop arcs: along their curve)
      if (!forward) std::reverse(s.begin(), s.end());
      lp.sides[k] = {arc_of[&sides.find(s)->first], forward};
    }
    for (int f : C.patches[raw[p].cut_patch].face_refined) lp.faces.push_back(C.refined.face_origin[f]);
    L.patches.push_back(std::move(lp));
    out->cut_patch.push_back(raw[p].cut_patch);
  }
  annotateLayout(L);

  // Patch maps onto the unit square and their inverses.
  for (size_t p = 0; p < raw.size(); ++p) {
    const Patch& P = C.patches[raw[p].cut_patch];
    auto m = map_to_square(P.mesh, raw[p].corner_vertices);
    if (!m) return R::failure("patch " + std::to_string(p) + " square map: " + m.error);
    // A triangle with its three corners on one side of the patch (an ear the cut left) has
    // zero uv area by construction: harmless, it covers no part of the square. Every other
    // flipped or collapsed triangle counts.
    for (int f : m.value.flipped) {
      auto c = face_corners(P.mesh, OpenMesh::FaceHandle(f));
      const auto &a = m.value.uv[c[0].idx()], &b = m.value.uv[c[1].idx()], &d = m.value.uv[c[2].idx()];
      const double area = (b - a).x() * (d - a).y() - (b - a).y() * (d - a).x();
      const bool ear = std::abs(area) < 1e-14 && P.mesh.is_boundary(c[0]) && P.mesh.is_boundary(c[1]) && P.mesh.is_boundary(c[2]);
      out->flipped += !ear;
    }
    out->locators.push_back(std::make_unique<UvLocator>(P.mesh, m.value.uv));
    out->maps.push_back(std::move(m.value));
  }
  return R::success(std::move(out));
}

}  // namespace isoquad
