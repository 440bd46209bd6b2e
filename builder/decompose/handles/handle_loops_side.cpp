// Handle or tunnel, decided homologically by linking numbers (Alexander duality): a loop L on
// the surface spans a (singular) disk inside the solid I only if L pushed into I is
// null-homologous there, which holds exactly when it has linking number 0 with every cycle of
// the outside O; the surface's own homology basis pushed outwards spans H1(O). So:
//   handle  <=> lk(L - e n, b_k + e n) = 0 for every tree–cotree generator b_k,
//   tunnel  <=> lk(L + e n, b_k - e n) = 0 for every b_k,
// with n the outward vertex normals and e a small offset; a loop of mixed class is Unknown.
// (A fan-from-the-centroid disk sampled with an inside/outside test was tried first: it calls
// the outer equator of a torus a handle, because the flat disk it spans crosses the tube.)
#include <algorithm>
#include <cmath>
#include <string>

#include "decompose/handles/handle_loops.h"
#include "decompose/handles/homology.h"
#include "surface/hole_fill.h"

namespace isoquad {

struct LoopSideTest::Impl {
  std::vector<Vec3> position, normal;          // per input vertex; normals point out of the solid
  std::vector<std::vector<int>> generators;    // the input's homology basis
  double offset = 0;
};

namespace {

// Signed solid angle term of two segments (Klenin & Langowski 2000): their contribution to
// 4 pi times the Gauss linking integral, exact for straight segments.
double segmentLinking(const Vec3& p1, const Vec3& p2, const Vec3& p3, const Vec3& p4) {
  Vec3 r13 = p3 - p1, r14 = p4 - p1, r23 = p3 - p2, r24 = p4 - p2;
  Vec3 n[4] = {OpenMesh::cross(r13, r14), OpenMesh::cross(r14, r24), OpenMesh::cross(r24, r23),
               OpenMesh::cross(r23, r13)};
  for (auto& v : n) {
    double l = v.norm();
    if (l < 1e-300) return 0;  // a degenerate quadrilateral spans no solid angle
    v /= l;
  }
  double omega = 0;
  for (int i = 0; i < 4; ++i) omega += std::asin(std::clamp(OpenMesh::dot(n[i], n[(i + 1) % 4]), -1.0, 1.0));
  double s = OpenMesh::dot(OpenMesh::cross(p4 - p3, p2 - p1), r13);
  return s > 0 ? omega : (s < 0 ? -omega : 0);
}

long linking(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double sum = 0;
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = 0; j < b.size(); ++j)
      sum += segmentLinking(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()]);
  return std::lround(sum / (4 * M_PI));
}

std::vector<Vec3> pushed(const LoopSideTest::Impl& t, const std::vector<int>& loop, double sign) {
  std::vector<Vec3> p;
  for (int v : loop) p.push_back(t.position[v] + sign * t.offset * t.normal[v]);
  return p;
}

}  // namespace

Result<LoopSideTest> LoopSideTest::build(const TriMesh& mesh) {
  using R = Result<LoopSideTest>;
  if (mesh.n_faces() == 0) return R::failure("handle/tunnel test: the mesh has no faces");
  // An open surface is judged as the solid its hole-filled version bounds: fill a copy to
  // learn whether the faces are oriented outwards (positive enclosed volume).
  TriMesh closed = mesh;
  for (size_t guard = 0; guard <= mesh.n_halfedges(); ++guard) {
    OpenMesh::HalfedgeHandle open;
    for (auto h : closed.halfedges())
      if (closed.is_boundary(h)) { open = h; break; }
    if (!open.is_valid()) break;
    auto fill = fill_hole(closed, open);
    if (!fill) return R::failure("handle/tunnel test: " + fill.error);
  }
  double volume = 0;
  for (auto f : closed.faces()) {
    auto c = face_corners(closed, f);
    volume += OpenMesh::dot(closed.point(c[0]), OpenMesh::cross(closed.point(c[1]), closed.point(c[2])));
  }
  if (std::abs(volume) < 1e-300) return R::failure("handle/tunnel test: the surface encloses no volume");
  const double out = volume > 0 ? 1.0 : -1.0;

  auto impl = std::make_shared<Impl>();
  // Far below the edge length: the pushed copies stay on their side of the surface.
  impl->offset = 0.02 * meanEdgeLength(mesh);
  impl->normal.assign(mesh.n_vertices(), Vec3(0, 0, 0));
  for (auto f : mesh.faces()) {
    auto c = face_corners(mesh, f);
    Vec3 n = OpenMesh::cross(mesh.point(c[1]) - mesh.point(c[0]), mesh.point(c[2]) - mesh.point(c[0]));
    for (auto v : c) impl->normal[v.idx()] += out * n;
  }
  for (auto v : mesh.vertices()) {
    impl->position.push_back(mesh.point(v));
    double l = impl->normal[v.idx()].norm();
    if (l > 0) impl->normal[v.idx()] /= l;
  }
  int root = -1;
  for (auto v : mesh.vertices())
    if (!mesh.is_boundary(v)) { root = v.idx(); break; }
  if (root < 0) return R::failure("handle/tunnel test: every vertex is on the boundary");
  auto basis = homologyBasis(mesh, root);
  if (!basis) return R::failure("handle/tunnel test: " + basis.error);
  impl->generators = basis.value.loops;
  LoopSideTest t;
  t.impl_ = impl;
  return R::success(std::move(t));
}

LoopKind LoopSideTest::classify(const std::vector<int>& loop) const {
  if (!impl_ || loop.size() < 3) return LoopKind::Unknown;
  for (int v : loop)
    if (v < 0 || v >= int(impl_->position.size())) return LoopKind::Unknown;
  auto in = pushed(*impl_, loop, -1), out = pushed(*impl_, loop, +1);
  bool handle = true, tunnel = true;
  for (const auto& b : impl_->generators) {
    if (handle && linking(in, pushed(*impl_, b, +1)) != 0) handle = false;
    if (tunnel && linking(out, pushed(*impl_, b, -1)) != 0) tunnel = false;
  }
  if (handle && !tunnel) return LoopKind::Handle;
  if (tunnel && !handle) return LoopKind::Tunnel;
  return LoopKind::Unknown;  // mixed class (or null-homologous: both)
}

}  // namespace isoquad
