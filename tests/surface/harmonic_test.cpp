#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "fixtures.h"
#include "support/shapes.h"
#include "surface/harmonic.h"

using namespace isoquad;

TEST(Harmonic, CylinderRimsZeroOneGiveAFunctionMonotoneInHeightWithNoInteriorExtrema) {
  TriMesh m = test::makeCylinder(24, 8);
  auto f = harmonic_function(m, test::vertices_at_height(m, 0.0), test::vertices_at_height(m, 2.0));
  ASSERT_TRUE(f) << f.error;
  // Rows (equal height) share one value, and the value grows strictly with height.
  std::map<long, std::pair<double, double>> row;  // height * 1e6 -> (min, max)
  for (auto v : m.vertices()) {
    long key = std::lround(m.point(v)[2] * 1e6);
    auto it = row.find(key);
    double x = f.value[v.idx()];
    if (it == row.end()) row[key] = {x, x};
    else it->second = {std::min(it->second.first, x), std::max(it->second.second, x)};
  }
  ASSERT_EQ(row.size(), 9u);
  double prev = -1;
  for (auto& [z, mm] : row) {
    EXPECT_LT(mm.second - mm.first, 1e-9);
    EXPECT_GT(mm.first, prev);
    prev = mm.second;
  }
  // Discrete maximum principle: every interior vertex has a lower and a higher neighbour.
  EXPECT_EQ(test::interior_extremum(m, f.value), -1);
}

TEST(Harmonic, MeanValueWeightsReproduceLinearFunctionsOnAPlanarMesh) {
  TriMesh m = test::makeDisk(16, 5);
  DirichletValues d;
  auto loop = boundary_loops(m).at(0);
  d.vertices = loop;
  d.values.resize(Eigen::Index(loop.size()), 2);
  for (size_t i = 0; i < loop.size(); ++i) {
    Vec3 p = m.point(OpenMesh::VertexHandle(loop[i]));
    d.values(Eigen::Index(i), 0) = p[0];
    d.values(Eigen::Index(i), 1) = 2 * p[1] - p[0];
  }
  auto x = solve_harmonic(m, d);
  ASSERT_TRUE(x) << x.error;
  for (auto v : m.vertices()) {
    Vec3 p = m.point(v);
    EXPECT_NEAR(x.value(v.idx(), 0), p[0], 1e-10);
    EXPECT_NEAR(x.value(v.idx(), 1), 2 * p[1] - p[0], 1e-10);
  }
}

TEST(Harmonic, AllWeightsArePositive) {
  TriMesh m = test::makePants(4);
  auto w = mean_value_weights(m);
  ASSERT_TRUE(w) << w.error;
  for (auto h : m.halfedges()) EXPECT_GT(w.value[h.idx()], 0.0);
}

TEST(Harmonic, MissingOrBadDirichletDataAndDegenerateTrianglesAreErrors) {
  TriMesh m = test::makeCylinder(12, 4);
  EXPECT_FALSE(harmonic_function(m, {}, {}));
  EXPECT_FALSE(harmonic_function(m, {-3}, {1}));
  // Collapse a triangle: move a vertex onto its neighbour.
  TriMesh bad = m;
  auto h = bad.halfedge_handle(OpenMesh::EdgeHandle(7), 0);
  bad.point(bad.to_vertex_handle(h)) = bad.point(bad.from_vertex_handle(h));
  auto r = harmonic_function(bad, test::vertices_at_height(m, 0.0), test::vertices_at_height(m, 2.0));
  EXPECT_FALSE(r);
  // The collapsed edge, or the straight angle it leaves in the neighbouring triangles.
  EXPECT_TRUE(r.error.find("zero-length edge") != std::string::npos || r.error.find("degenerate") != std::string::npos)
      << r.error;
}

TEST(Harmonic, ComponentWithoutDirichletVertexIsAnError) {
  TriMesh m = test::makeDisk(8, 2);
  TriMesh other = test::makeDisk(8, 2);
  // Second, disconnected disk shifted away.
  std::vector<OpenMesh::VertexHandle> map;
  for (auto v : other.vertices()) map.push_back(m.add_vertex(other.point(v) + Vec3(5, 0, 0)));
  for (auto f : other.faces()) {
    std::vector<OpenMesh::VertexHandle> vs;
    for (auto v : other.fv_range(f)) vs.push_back(map[v.idx()]);
    m.add_face(vs);
  }
  auto loops = boundary_loops(m);
  ASSERT_EQ(loops.size(), 2u);
  auto r = harmonic_function(m, {loops[0][0]}, {loops[0][3]});
  EXPECT_FALSE(r);
}
