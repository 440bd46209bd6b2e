// Red-green refinement round seed vertices (builder/param/refine_round_vertices.h) on a folded
// strip: the result is a conforming manifold mesh, every new vertex lies on the input surface,
// the charts carry over linearly, feature edges stay features, and only faces near the seed
// are split finer than the limit.
#include <gtest/gtest.h>

#include <cmath>

#include "param/refine_round_vertices.h"

namespace isoquad {
namespace {

// An n x n grid over [0, 2] x [0, 1], folded 90 degrees along x = 1 (the fold a feature), with
// the chart (x, y) on every face.
SplitMesh foldedStrip(int n) {
  TriMesh R;
  std::vector<TriMesh::VertexHandle> v;
  auto lift = [](double x, double y) { return x <= 1 ? Vec3(x, y, 0) : Vec3(1, y, x - 1); };
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= 2 * n; ++i) v.push_back(R.add_vertex(lift(double(i) / n, double(j) / n)));
  auto at = [&](int i, int j) { return v[size_t(j * (2 * n + 1) + i)]; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < 2 * n; ++i) {
      R.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      R.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  std::vector<char> on_curve(R.n_edges(), 0);
  std::vector<UV> uv(R.n_halfedges(), UV{0, 0});
  for (auto e : R.edges()) {
    const auto h = R.halfedge_handle(e, 0);
    const Vec3 a = R.point(R.from_vertex_handle(h)), b = R.point(R.to_vertex_handle(h));
    on_curve[size_t(e.idx())] = a[0] == 1 && b[0] == 1 && a[2] == 0 && b[2] == 0;
  }
  for (auto h : R.halfedges()) {
    const int k = R.from_vertex_handle(h).idx();
    uv[size_t(h.idx())] = {double(k % (2 * n + 1)) / n, double(k / (2 * n + 1)) / n};
  }
  return splitFeatureCorners(R, on_curve, uv);
}

// The chart point (x, y) of a point on the folded strip.
UV unfold(const Vec3& p) { return p[2] > 0 ? UV{1 + p[2], p[1]} : UV{p[0], p[1]}; }

TEST(RefineRoundVertices, ConformingOnTheSurfaceChartsAndFeaturesKept) {
  const int n = 4;
  SplitMesh S = foldedStrip(n);
  const size_t faces = S.mesh.n_faces();
  double feature_length = 0;
  for (auto e : S.mesh.edges())
    if (S.feature[size_t(e.idx())]) feature_length += S.mesh.calc_edge_length(e);
  const int seed = 2 * (2 * n + 1) + n;  // (1, 0.5), on the fold
  ASSERT_EQ(S.mesh.point(TriMesh::VertexHandle(seed)), Vec3(1, 0.5, 0));
  const RefineRoundOptions o{0.3, 0.1, 3};
  const RefineRoundReport r = refineRoundVertices(S, {seed}, o);
  EXPECT_EQ(r.levels, 2);  // edges of 0.25 and 0.35 need two halvings to reach 0.1
  EXPECT_EQ(r.faces_before, faces);
  EXPECT_EQ(r.faces_after, S.mesh.n_faces());
  EXPECT_GT(S.mesh.n_faces(), faces);
  EXPECT_EQ(S.mesh.point(TriMesh::VertexHandle(seed)), Vec3(1, 0.5, 0));  // vertices keep their indices
  ASSERT_EQ(S.face_origin.size(), S.mesh.n_faces());
  ASSERT_EQ(S.centroid.size(), S.mesh.n_vertices());
  // Conforming: every edge has two faces except the strip's outline (length 6).
  double outline = 0, refined_feature = 0;
  for (auto e : S.mesh.edges()) {
    if (S.mesh.is_boundary(e)) outline += S.mesh.calc_edge_length(e);
    if (S.feature[size_t(e.idx())]) refined_feature += S.mesh.calc_edge_length(e);
  }
  EXPECT_NEAR(outline, 6, 1e-12);
  EXPECT_NEAR(refined_feature, feature_length, 1e-12);
  for (auto e : S.mesh.edges())  // the fold's edges are exactly the features
    if (!S.mesh.is_boundary(e)) {
      const auto h = S.mesh.halfedge_handle(e, 0);
      const Vec3 a = S.mesh.point(S.mesh.from_vertex_handle(h)), b = S.mesh.point(S.mesh.to_vertex_handle(h));
      EXPECT_EQ(bool(S.feature[size_t(e.idx())]), a[0] == 1 && b[0] == 1 && a[2] == 0 && b[2] == 0);
    }
  // On the surface (the fold's two planes), the chart linear, faces near the seed fine enough.
  for (auto f : S.mesh.faces()) {
    double longest = 0;
    bool near = false;
    for (auto h : S.mesh.fh_range(f)) {
      const Vec3 p = S.mesh.point(S.mesh.from_vertex_handle(h));
      EXPECT_TRUE(p[2] == 0 || p[0] == 1) << "vertex off the input surface";
      const UV c = unfold(p), x = S.corner_uv[size_t(h.idx())];
      EXPECT_NEAR(x[0], c[0], 1e-12);
      EXPECT_NEAR(x[1], c[1], 1e-12);
      near |= (p - Vec3(1, 0.5, 0)).norm() <= o.radius;
      longest = std::max(longest, double(S.mesh.calc_edge_length(S.mesh.edge_handle(h))));
    }
    if (near) EXPECT_LE(longest, o.max_edge + 1e-12);
  }
  // Far from the seed (the strip's far end, x > 1.75) the faces are the input's.
  auto farFaces = [](const SplitMesh& X) {
    size_t k = 0;
    for (auto f : X.mesh.faces()) {
      bool all = true;
      for (auto v : X.mesh.fv_range(f)) all &= X.mesh.point(v)[2] >= 0.75;
      k += all;
    }
    return k;
  };
  EXPECT_EQ(farFaces(S), farFaces(foldedStrip(n)));
  EXPECT_GT(farFaces(S), 0u);
  // No seed, or no radius: nothing changes.
  SplitMesh T = foldedStrip(n);
  EXPECT_EQ(refineRoundVertices(T, {}, o).levels, 0);
  EXPECT_EQ(refineRoundVertices(T, {seed}, {0, 0.1, 3}).levels, 0);
  EXPECT_EQ(T.mesh.n_faces(), faces);
}

}  // namespace
}  // namespace isoquad
