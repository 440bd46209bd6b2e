// Handle loops, their sides on the remainder, and the remainder's pants (genus_cut.h).
#include "decompose/handles/genus_cut.h"

#include <algorithm>
#include <limits>
#include <string>

#include "decompose/handles/handle_sides.h"
#include "surface/harmonic.h"

namespace isoquad {

namespace {

using R = Result<GenusCut>;

// The reference's loops moved from its region's box into this region's box: a family's
// instances differ in size and proportion (a stretched part), and points matched by absolute
// position would drift towards a neighbouring handle.
std::vector<HandleLoop> inBox(const HandleRegionRecord& ref, const Vec3& lo, const Vec3& hi) {
  auto to_box = [&](const Vec3& p) {
    Vec3 q;
    for (int a = 0; a < 3; ++a) {
      const double extent = ref.box_hi[a] - ref.box_lo[a];
      q[a] = lo[a] + (extent > 0 ? (p[a] - ref.box_lo[a]) / extent : 0.5) * (hi[a] - lo[a]);
    }
    return q;
  };
  std::vector<HandleLoop> out;
  for (HandleLoop h : ref.loops) {
    for (Vec3& p : h.points) p = to_box(p);
    h.centroid = to_box(h.centroid);
    out.push_back(std::move(h));
  }
  return out;
}

}  // namespace

Result<GenusCut> cutGenusRegion(const TriMesh& mesh, const std::vector<RegionLoop>& loops, const HandleRegionRecord* rr,
                                PantsCriterion criterion) {
  if (rr && rr->areas.size() != rr->loops.size()) return R::failure("the layout's handle record is inconsistent (loops vs areas)");
  GenusCut out;
  HandleRegionRecord& rec = out.record;
  rec.box_lo = Vec3(std::numeric_limits<double>::max()), rec.box_hi = Vec3(-std::numeric_limits<double>::max());
  for (auto v : mesh.vertices()) rec.box_lo.minimize(mesh.point(v)), rec.box_hi.maximize(mesh.point(v));
  auto hl = rr ? replayHandleLoops(mesh, inBox(*rr, rec.box_lo, rec.box_hi), "handle loops") : handleLoops(mesh);
  if (!hl) return R::failure(rr ? hl.error : "handle loops: " + hl.error);
  std::vector<int> handle_of(mesh.n_vertices(), -1), at(mesh.n_vertices(), -1), sign;
  for (size_t j = 0; j < hl.value.loops.size(); ++j) {
    const HandleLoop& h = hl.value.loops[j];
    const Vec3 area = vectorArea(h.points);
    // An instance's loop may run either way: turned to the reference's direction, so that
    // "left" and "right" name the same side on every instance.
    const int s = rr && area.dot(rr->areas[j]) < 0 ? -1 : 1;
    SurfaceCurve c = h.curve;
    c.closed = true;
    if (s < 0) std::reverse(c.points.begin(), c.points.end());
    out.handles.push_back(std::move(c));
    HandleLoop kept = h;
    kept.vertices.clear(), kept.curve = SurfaceCurve();
    rec.loops.push_back(std::move(kept));
    rec.areas.push_back(double(s) * area);
    sign.push_back(s);
    for (size_t i = 0; i < h.vertices.size(); ++i) handle_of[size_t(h.vertices[i])] = int(j), at[size_t(h.vertices[i])] = int(i);
  }
  // Per boundary of the remainder: (handle loop, side) or (-1, the region loop's mesh loop).
  const TriMesh& cm = hl.value.cut;
  const auto& to_mesh = hl.value.cut_to_input;
  const auto bl = boundary_loops(cm);
  std::vector<std::pair<int, int>> tag;
  for (const auto& l : bl) {
    const int a = to_mesh[size_t(l[0])];
    const int j = handle_of[size_t(a)];
    if (j < 0) {
      int id = -1;
      for (auto& rl : loops)
        if (std::find(rl.vertices.begin(), rl.vertices.end(), a) != rl.vertices.end()) id = rl.mesh_loop;
      tag.emplace_back(-1, id);
      continue;
    }
    // The boundary's points run the way of the handle loop's curve (reversed when s < 0).
    std::vector<int> run = l;
    const size_t n = hl.value.loops[size_t(j)].vertices.size();
    const bool forward = size_t(at[size_t(to_mesh[size_t(l[1])])]) == (size_t(at[size_t(a)]) + 1) % n;
    if (forward != (sign[size_t(j)] > 0)) std::reverse(run.begin(), run.end());
    std::vector<Vec3> pts;
    for (int v : run) pts.push_back(cm.point(OpenMesh::VertexHandle(v)));
    auto side = sideOfCurve(cm, l, vectorArea(pts));
    if (!side) return R::failure("a side of handle loop " + std::to_string(j) + ": " + side.error);
    tag.emplace_back(j, side.value);
  }
  for (size_t a = 0; a < tag.size(); ++a)
    for (size_t b = a + 1; b < tag.size(); ++b)
      if (tag[a] == tag[b])
        return R::failure("two boundaries of the surface cut along its handle loops look alike (" +
                          (tag[a].first < 0 ? "both on mesh loop " + std::to_string(tag[a].second)
                                            : "both side " + std::to_string(tag[a].second) + " of handle loop " + std::to_string(tag[a].first)) + ")");
  if (rr && rr->boundary_loop.size() != tag.size())
    return R::failure("the surface cut along its handle loops has " + std::to_string(tag.size()) + " boundaries, the reference's had " +
                      std::to_string(rr->boundary_loop.size()));
  std::vector<int> ids;  // replay: per boundary loop of the remainder, the reference's id
  if (rr)
    for (auto& t : tag) {
      int id = -1;
      for (size_t r = 0; r < rr->boundary_loop.size(); ++r)
        if (rr->boundary_loop[r] == t.first && rr->boundary_side[r] == t.second) id = int(r);
      if (id < 0)
        return R::failure("a boundary of the remainder (handle loop " + std::to_string(t.first) + ", side " +
                          std::to_string(t.second) + ") is not the reference's");
      ids.push_back(id);
    }
  // With 3 boundaries the decomposition makes no step: it checks the one pant and records its loops.
  auto pd = rr ? replayPants(cm, rr->pants, "the surface cut along its handle loops", {}, ids) : decomposePants(cm, criterion);
  if (!pd) return R::failure((rr ? "" : "the surface cut along its handle loops: ") + std::string("pants decomposition: ") + pd.error);
  // The record's boundary ids follow the decomposition's (its input loops in id order).
  for (const auto& b : pd.value.boundaries) {
    size_t k = 0;
    while (k < bl.size() && (b.empty() || std::find(bl[k].begin(), bl[k].end(), b[0]) == bl[k].end())) ++k;
    if (k == bl.size()) return R::failure("a boundary of the pants decomposition is no boundary of the remainder");
    rec.boundary_loop.push_back(tag[k].first), rec.boundary_side.push_back(tag[k].second);
  }
  for (const SurfaceCurve& c : pd.value.cycles) {
    auto on_mesh = curveOnUncut(mesh, cm, to_mesh, c);
    if (!on_mesh) return R::failure("a pants cycle back across the handle cuts: " + on_mesh.error);
    on_mesh.value.closed = true;
    out.cycles.push_back(std::move(on_mesh.value));
  }
  rec.pants = pd.value.record;
  return R::success(std::move(out));
}

}  // namespace isoquad
