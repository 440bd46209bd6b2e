// P_T3 and U_T3 of pant_unit_maps.h. The fill is appended by fill_hole, so every handle of the
// core keeps its index in the cylinder: a cylinder curve that avoids the fill is a core curve.
#include "decompose/pant_unit_maps.h"

#include <string>
#include <unordered_map>

#include "surface/harmonic.h"
#include "surface/trace.h"

namespace isoquad {

using R = Result<HubCylinderMap>;

bool onCore(const HubCylinderMap& m, const SurfacePoint& p) {
  if (p.is_vertex()) return size_t(p.index) < m.core_vertices;
  if (p.is_edge()) return size_t(p.index) < m.core_edges;
  return size_t(p.index) < m.core_faces;
}

Result<HubCylinderMap> hubCylinderMap(const TriMesh& core, const std::vector<int>& hub, const std::vector<int>& b1,
                                      const std::vector<int>& b2) {
  if (hub.size() < 3 || b1.empty() || b2.empty()) return R::failure("paper-maps: a pant loop is empty");
  HubCylinderMap out;
  out.cylinder = core;
  out.core_faces = core.n_faces(), out.core_vertices = core.n_vertices(), out.core_edges = core.n_edges();
  OpenMesh::HalfedgeHandle hb;
  for (auto h : out.cylinder.voh_range(OpenMesh::VertexHandle(hub[0])))
    if (out.cylinder.is_boundary(h)) hb = h;
  if (!hb.is_valid()) return R::failure("paper-maps: the hub loop's first vertex is not on the boundary");
  auto fill = fill_hole(out.cylinder, hb);
  if (!fill) return R::failure("paper-maps: filling the hub hole (P_T3): " + fill.error);
  out.fill = fill.value;
  // Step 1 [D]: the gradient line of u through the filled hub; descending from the fill's
  // centre finds its seed on B1, map_annulus ascends from there to B2 and cuts along it.
  auto u = harmonic_function(out.cylinder, b1, b2);
  if (!u) return R::failure("paper-maps: harmonic u on P_T3: " + u.error);
  TraceOptions down;
  down.descend = true;
  auto tr = trace_gradient(out.cylinder, u.value, SurfacePoint::at_vertex(out.fill.centre), down);
  if (!tr || tr.value.stop != TraceStop::Boundary || interpolate(out.cylinder, u.value, tr.value.curve.points.back()) > 1e-6)
    return R::failure("paper-maps: the descent of u from the filled hub did not reach B1" + (tr ? "" : ": " + tr.error));
  out.seed_b1 = tr.value.curve.points.back();
  auto map = map_annulus(out.cylinder, out.seed_b1);
  if (!map) return R::failure("paper-maps: U_T3: " + map.error);
  out.map = std::move(map.value);
  out.seed_b2 = out.map.seam.points.back();
  bool meets_fill = false;
  for (auto& p : out.map.seam.points) meets_fill = meets_fill || !onCore(out, p);
  if (!meets_fill) return R::failure("paper-maps: the seam of U_T3 (s_T13 to s_T23) misses the filled hub B3");
  if (!out.map.map.flipped.empty())
    return R::failure("paper-maps: U_T3 has " + std::to_string(out.map.map.flipped.size()) + " flipped faces");
  return R::success(std::move(out));
}

Result<Eigen::Vector2d> unitSquareImage(const HubCylinderMap& m, const SurfacePoint& p0) {
  using RV = Result<Eigen::Vector2d>;
  const SurfacePoint p = canonical(m.cylinder, p0);
  const Patch& P = m.map.cut.patches[0];
  // The patch copy of a cylinder vertex; -1 if it has none, -2 if the seam doubled it.
  auto copyOf = [&](int v) {
    int found = -1;
    for (size_t i = 0; i < P.vertex_refined.size(); ++i) {
      const SurfacePoint& o = m.map.cut.refined.vertex_origin[size_t(P.vertex_refined[i])];
      if (o.is_vertex() && o.index == v) found = found == -1 ? int(i) : -2;
    }
    return found;
  };
  if (p.is_vertex()) {
    const int a = copyOf(p.index);
    if (a < 0) return RV::failure("vertex " + std::to_string(p.index) + (a == -2 ? " lies on the seam of U_T3" : " is not in U_T3"));
    return RV::success(m.map.map.uv[size_t(a)]);
  }
  if (!p.is_edge()) return RV::failure("a point inside a face has no corner image in U_T3 (expected a loop point)");
  auto h = m.cylinder.halfedge_handle(OpenMesh::EdgeHandle(p.index), 0);
  const int a = copyOf(m.cylinder.from_vertex_handle(h).idx()), b = copyOf(m.cylinder.to_vertex_handle(h).idx());
  bool joined = false;
  if (a >= 0 && b >= 0)
    for (auto vv : P.mesh.vv_range(OpenMesh::VertexHandle(a))) joined = joined || vv.idx() == b;
  if (!joined) return RV::failure("edge " + std::to_string(p.index) + " is crossed by the seam of U_T3");
  return RV::success((1 - p.t) * m.map.map.uv[size_t(a)] + p.t * m.map.map.uv[size_t(b)]);
}

}  // namespace isoquad
