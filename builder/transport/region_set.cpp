// Feature regions keyed by their loops and sides; loops parameterised by arc length.
#include "transport/region_set.h"

#include <algorithm>
#include <cmath>

#include "surface/harmonic.h"

namespace isoquad::transport {

using OpenMesh::EdgeHandle;
using OpenMesh::VertexHandle;

namespace {

Vec3 vectorArea(const TriMesh& mesh, const std::vector<int>& loop) {
  Vec3 a(0, 0, 0);
  for (size_t i = 0; i < loop.size(); ++i)
    a += OpenMesh::cross(mesh.point(VertexHandle(loop[i])), mesh.point(VertexHandle(loop[(i + 1) % loop.size()])));
  return 0.5 * a;
}

}  // namespace

LoopParam loopParam(const TriMesh& mesh, const MeshLoop& loop) {
  LoopParam p;
  p.vertices = loop.vertices;
  const size_t n = p.vertices.size();
  p.s.assign(n, 0.0);
  for (size_t i = 0; i < n; ++i) {
    p.at[p.vertices[i]] = int(i);
    const double e = (mesh.point(VertexHandle(p.vertices[(i + 1) % n])) - mesh.point(VertexHandle(p.vertices[i]))).norm();
    if (i + 1 < n) p.s[i + 1] = p.s[i] + e;
    else p.length = p.s[i] + e;
  }
  for (int c : loop.corners) p.corners.push_back(p.at.at(c));
  p.vector_area = vectorArea(mesh, p.vertices);
  return p;
}

double arcLength(const TriMesh& mesh, const LoopParam& loop, const SurfacePoint& p) {
  const double pos = loopPosition(mesh, loop.at, loop.vertices.size(), p);
  if (pos < 0) return -1;
  const size_t i = size_t(std::floor(pos)), n = loop.vertices.size();
  const double t = pos - double(i);
  const double next = i + 1 < n ? loop.s[i + 1] : loop.length;
  return loop.s[i % n] + t * (next - loop.s[i % n]);
}

SurfacePoint pointAt(const TriMesh& mesh, const LoopParam& loop, double s) {
  s = std::fmod(s, loop.length);
  if (s < 0) s += loop.length;
  const size_t n = loop.vertices.size();
  size_t i = size_t(std::upper_bound(loop.s.begin(), loop.s.end(), s) - loop.s.begin()) - 1;
  const double next = i + 1 < n ? loop.s[i + 1] : loop.length;
  const double t = next > loop.s[i] ? (s - loop.s[i]) / (next - loop.s[i]) : 0.0;
  const VertexHandle a(loop.vertices[i]), b(loop.vertices[(i + 1) % n]);
  const auto h = mesh.find_halfedge(a, b);
  if (!h.is_valid()) return SurfacePoint::at_vertex(a);
  const EdgeHandle e = mesh.edge_handle(h);
  const bool forward = mesh.halfedge_handle(e, 0) == h;
  return canonical(mesh, SurfacePoint::on_edge(e, forward ? t : 1 - t), 1e-9);
}

int vertexOriginal(const RegionSet& s, int region, int v) {
  const Patch& P = s.split.cut.patches[size_t(s.split.regions[size_t(region)].patch)];
  const SurfacePoint& o = s.split.cut.refined.vertex_origin[size_t(P.vertex_refined[size_t(v)])];
  return o.is_vertex() ? o.index : -1;
}

int faceOriginal(const RegionSet& s, int region, int f) {
  const Patch& P = s.split.cut.patches[size_t(s.split.regions[size_t(region)].patch)];
  return s.split.cut.refined.face_origin[size_t(P.face_refined[size_t(f)])];
}

namespace {

// +1 when the region loop (patch vertices in boundary order) walks the mesh loop in its
// vertex order, -1 against it, 0 when it cannot be told.
int walkSign(const RegionSet& s, int region, const RegionLoop& rl, const LoopParam& loop) {
  if (rl.vertices.size() < 2) return 0;
  const int a = vertexOriginal(s, region, rl.vertices[0]), b = vertexOriginal(s, region, rl.vertices[1]);
  auto ia = loop.at.find(a), ib = loop.at.find(b);
  if (ia == loop.at.end() || ib == loop.at.end()) return 0;
  const int n = int(loop.vertices.size());
  if (ib->second == (ia->second + 1) % n) return 1;
  if (ia->second == (ib->second + 1) % n) return -1;
  return 0;
}

// The sorted loop ids of the region walking loop k with sign `sign` (empty if none).
std::vector<int> sideLoops(const RegionSet& s, int k, int sign) {
  for (const RegionInfo& r : s.regions)
    for (size_t i = 0; i < r.loops.size(); ++i)
      if (r.loops[i] == k && r.sign[i] == sign) {
        std::vector<int> ids = r.loops;
        std::sort(ids.begin(), ids.end());
        return ids;
      }
  return {};
}

std::string describe(const RegionSet& s, size_t i) {
  std::string out = "region " + std::to_string(i) + " (" + s.split.regions[i].kind.name() + ", loops";
  for (int k : s.regions[i].loops) out += " " + std::to_string(k);
  return out + ")";
}

void signRegions(RegionSet& s) {
  s.regions.assign(s.split.regions.size(), {});
  for (size_t i = 0; i < s.split.regions.size(); ++i) {
    const Region& g = s.split.regions[i];
    RegionInfo& r = s.regions[i];
    for (const RegionLoop& rl : g.loops) {
      r.loops.push_back(rl.mesh_loop);
      r.sign.push_back(rl.mesh_loop >= 0 ? walkSign(s, int(i), rl, s.params[size_t(rl.mesh_loop)]) : 0);
      r.key.emplace_back(r.loops.back(), r.sign.back());
    }
    std::sort(r.key.begin(), r.key.end());
    r.name = describe(s, i);
  }
}

}  // namespace

Result<RegionSet> regionSet(TriMesh& mesh, const FeatureOptions& features, const RegionSet* reference) {
  using R = Result<RegionSet>;
  RegionSet s;
  FeatureGraph fg = detectSharpFeatures(mesh, features);
  if (auto e = featureRefusal(fg); !e.empty()) return R::failure(e);
  std::vector<SurfaceCurve> open;
  for (const FeatureCurve& c : fg.curves)
    if (!c.closed && !c.boundary) open.push_back(curve_from_vertices(c.vertices, false));
  auto loops = meshLoops(mesh, fg);
  if (!loops) return R::failure(loops.error);
  s.loops = std::move(loops.value);
  if (reference) {
    auto m = matchLoops(std::move(s.loops), reference->loops);
    if (!m) return R::failure(m.error);
    s.loops = std::move(m.value);
  }
  std::vector<SurfaceCurve> sharp;
  for (const MeshLoop& l : s.loops)
    if (l.sharp && !isCornerLoop(l)) sharp.push_back(loopCurve(l));
  sharp.insert(sharp.end(), open.begin(), open.end());
  auto cut = featureRegions(mesh, s.loops, sharp);
  if (!cut) return R::failure(cut.error);
  s.split = std::move(cut.value);
  for (const MeshLoop& l : s.loops) s.params.push_back(loopParam(mesh, l));
  signRegions(s);
  if (reference) {
    // A closed sharp curve found in the other direction is turned round: its left side must
    // be the region bounded by the same loops as the reference's left side.
    bool turned = false;
    for (size_t k = 0; k < s.loops.size(); ++k) {
      if (!s.loops[k].sharp || isCornerLoop(s.loops[k])) continue;
      const auto ref_plus = sideLoops(*reference, int(k), 1), ref_minus = sideLoops(*reference, int(k), -1);
      const auto plus = sideLoops(s, int(k), 1);
      bool reverse = false;
      if (ref_plus != ref_minus) {
        if (plus == ref_minus) reverse = true;
        else if (plus != ref_plus) return R::failure("loop " + std::to_string(k) + " (sharp curve) bounds other regions than on the reference");
      } else {
        // Both sides bounded by the same loops (a sphere cut in two): the vector area tells.
        reverse = OpenMesh::dot(s.params[k].vector_area, reference->params[k].vector_area) < 0;
      }
      if (!reverse) continue;
      std::vector<int>& v = s.loops[k].vertices;
      std::reverse(v.begin() + 1, v.end());
      s.params[k] = loopParam(mesh, s.loops[k]);
      turned = true;
    }
    if (turned) signRegions(s);
  }
  s.face_region.assign(mesh.n_faces(), -1);
  for (size_t i = 0; i < s.split.regions.size(); ++i) {
    const Patch& P = s.split.cut.patches[size_t(s.split.regions[i].patch)];
    for (size_t f = 0; f < P.mesh.n_faces(); ++f) {
      const int of = faceOriginal(s, int(i), int(f));
      if (s.face_region[size_t(of)] >= 0) return R::failure("face " + std::to_string(of) + " was split by the cut along the sharp curves");
      s.face_region[size_t(of)] = int(i);
    }
    for (size_t v = 0; v < P.mesh.n_vertices(); ++v) {
      const int ov = vertexOriginal(s, int(i), int(v));
      if (ov < 0) return R::failure(s.regions[i].name + ": a vertex of the cut is not a mesh vertex");
      if (!s.regions[i].patch_vertex.emplace(ov, int(v)).second)
        return R::failure(s.regions[i].name + ": the region meets vertex " + std::to_string(ov) + " twice (it lies on both sides of a curve)");
    }
  }
  return R::success(std::move(s));
}

}  // namespace isoquad::transport
