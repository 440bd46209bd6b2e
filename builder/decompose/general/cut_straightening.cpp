#include "decompose/general/cut_straightening.h"

#include <algorithm>
#include <set>

#include "decompose/general/plane_segments.h"
#include "surface/point_location.h"

namespace isoquad::general {

namespace {

using OpenMesh::EdgeHandle;
using OpenMesh::VertexHandle;

// A piece of an arc (consecutive points) in the region's plane.
struct PlanePiece {
  int arc = -1;
  Eigen::Vector2d a, b;
};

}  // namespace

size_t straightenCutPaths(const std::vector<std::unique_ptr<RegionDisk>>& disks, const EdgePathArcs& arcs, LayoutSink& sink) {
  size_t replaced = 0;
  LayoutCurves& out = sink.curves();
  for (const auto& dp : disks) {
    const RegionDisk& d = *dp;
    if (!d.planar || d.cut_paths.empty()) continue;
    const TriMesh& input = *d.input;
    const Region& g = d.regions->regions[size_t(d.region)];
    const CutMesh& cut = d.regions->cut;
    const Patch& patch = cut.patches[size_t(g.patch)];
    const TriMesh& rm = patch.mesh;  // the region, not cut open: one copy of every point in the plane
    auto plane = [&](const Vec3& x) { return Eigen::Vector2d(x | d.plane_u, x | d.plane_w); };
    std::vector<Eigen::Vector2d> uv;
    for (auto v : rm.vertices()) uv.push_back(plane(rm.point(v)));
    const UvLocator loc(rm, uv);
    std::set<int> faces;  // the region's input faces
    for (size_t f = 0; f < rm.n_faces(); ++f) faces.insert(cut.refined.face_origin[size_t(patch.face_refined[f])]);
    auto inRegion = [&](const SurfacePoint& p) {
      for (auto f : incident_faces(input, p))
        if (faces.count(f.idx())) return true;
      return false;
    };
    std::vector<PlanePiece> pieces;  // every arc's pieces in the region
    auto addPieces = [&](int a) {
      const auto& pts = out.arcs[size_t(a)].curve.points;
      for (size_t i = 0; i + 1 < pts.size(); ++i) {
        const auto f = common_face(input, pts[i], pts[i + 1]);
        if (f.is_valid() && faces.count(f.idx())) pieces.push_back({a, plane(position(input, pts[i])), plane(position(input, pts[i + 1]))});
      }
    };
    for (size_t a = 0; a < out.arcs.size(); ++a) addPieces(int(a));
    for (const auto& path : d.cut_paths) {
      const int e = arcs.find(path);
      if (e < 0) continue;
      for (int h : arcs.arcs()[size_t(e)].halves) {
        if (h < 0) continue;
        CurveArc& arc = out.arcs[size_t(h)];
        const SurfacePoint &A = out.nodes[size_t(arc.from)], &B = out.nodes[size_t(arc.to)];
        const Eigen::Vector2d pa = plane(position(input, A)), pb = plane(position(input, B));
        const double len = (pb - pa).norm();
        if (!(len > 0)) continue;
        auto seg = loc.inverse_segment(pa, pb);
        if (!seg) continue;  // it leaves the region
        bool ok = true;
        // Between its ends it stays off the loops (an arc along a loop piece would double it).
        for (size_t i = 1; i + 1 < seg.value.points.size() && ok; ++i) {
          const SurfacePoint& q = seg.value.points[i];
          ok = q.is_vertex() ? !rm.is_boundary(VertexHandle(q.index)) : !(q.is_edge() && rm.is_boundary(EdgeHandle(q.index)));
        }
        // It passes through no other node (within a millionth of its length: nodes in a line).
        for (size_t n = 0; n < out.nodes.size() && ok; ++n) {
          if (int(n) == arc.from || int(n) == arc.to || !inRegion(out.nodes[n])) continue;
          const Eigen::Vector2d q = plane(position(input, out.nodes[n]));
          const double t = std::clamp((q - pa).dot(pb - pa) / (len * len), 0.0, 1.0);
          ok = (pa + t * (pb - pa) - q).norm() >= 1e-6 * len;
        }
        for (size_t i = 0; i < pieces.size() && ok; ++i) ok = pieces[i].arc == h || !segmentsCross(pa, pb, pieces[i].a, pieces[i].b);
        if (!ok) continue;
        SurfaceCurve curve = to_original(input, cut, g.patch, seg.value);
        curve.points.front() = A, curve.points.back() = B;  // located a rounding away: the nodes themselves
        if (curve.points.size() < 2 || first_broken_segment(input, curve) >= 0) continue;
        arc.curve = std::move(curve);
        pieces.erase(std::remove_if(pieces.begin(), pieces.end(), [&](const PlanePiece& p) { return p.arc == h; }), pieces.end());
        addPieces(h);
        ++replaced;
      }
    }
  }
  return replaced;
}

}  // namespace isoquad::general
