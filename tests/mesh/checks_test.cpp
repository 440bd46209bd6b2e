// Each defect on a tiny soup: found with a count and an example; --repair fixes the safe ones.
#include <gtest/gtest.h>

#include <limits>

#include "mesh/checks.h"
#include "mesh/soup_repair.h"
#include "support/shapes.h"

using namespace isoquad;

namespace {

const CheckIssue& expectIssue(const CheckReport& r, const std::string& code, size_t count) {
  const CheckIssue* i = r.find(code);
  EXPECT_NE(i, nullptr) << code;
  static CheckIssue none;
  if (!i) return none;
  EXPECT_EQ(i->count, count) << code;
  EXPECT_FALSE(i->example.empty()) << code;
  return *i;
}

}  // namespace

TEST(Checks, CleanCubePasses) {
  CheckReport r = checkSoup(test::soupOf(test::makeCube(3)), true);
  EXPECT_TRUE(r.ok());
  EXPECT_TRUE(r.issues.empty());
  EXPECT_TRUE(r.orientable);
}

TEST(Checks, NonFiniteCoordinates) {
  PolygonSoup s = test::soupOf(test::makeCube(2));
  s.points[3][1] = std::numeric_limits<double>::quiet_NaN();
  s.points[5][0] = std::numeric_limits<double>::infinity();
  CheckReport r = checkSoup(s, true);
  auto& i = expectIssue(r, "non_finite", 2);
  EXPECT_NE(i.example.find("vertex 3"), std::string::npos) << i.example;
}

TEST(Checks, ZeroAreaAndDegenerateFaces) {
  PolygonSoup s{{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 1, 3}, {0, 0, 3}}};
  CheckReport r = checkSoup(s, true);
  auto& z = expectIssue(r, "zero_area", 1);
  EXPECT_NE(z.example.find("face 0"), std::string::npos) << z.example;
  expectIssue(r, "degenerate_faces", 1);
  EXPECT_FALSE(r.buildable());
}

TEST(Checks, DuplicateFacesAndVertices) {
  PolygonSoup s = test::soupOf(test::makeCube(2));
  s.faces.push_back(s.faces[4]);
  std::reverse(s.faces.back().begin(), s.faces.back().end());
  // One face uses a copy of vertex 0 instead of vertex 0 itself.
  s.points.push_back(s.points[0]);
  for (auto& f : s.faces)
    if (auto it = std::find(f.begin(), f.end(), 0); it != f.end()) {
      *it = int(s.points.size() - 1);
      break;
    }
  CheckReport r = checkSoup(s, true);
  auto& d = expectIssue(r, "duplicate_faces", 1);
  EXPECT_NE(d.example.find("repeats face 4"), std::string::npos) << d.example;
  expectIssue(r, "duplicate_vertices", 1);
  size_t merged = mergeVertices(s, 0.0), dropped = removeDuplicateFaces(s);
  EXPECT_EQ(merged, 1u);
  EXPECT_EQ(dropped, 1u);
  EXPECT_TRUE(checkSoup(s, true).ok());
}

TEST(Checks, NonManifoldEdge) {
  // Three triangles on one edge (a "book" with three pages).
  PolygonSoup s{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}}, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}}};
  CheckReport r = checkSoup(s, true);
  auto& i = expectIssue(r, "non_manifold_edges", 1);
  EXPECT_NE(i.example.find("edge (v0, v1) shared by 3 faces"), std::string::npos) << i.example;
}

TEST(Checks, NonManifoldVertex) {
  // Two cubes touching at one corner.
  PolygonSoup a = test::soupOf(test::makeCube(1)), b = a;
  const int offset = int(a.points.size());
  int shared = -1;
  for (size_t i = 0; i < a.points.size(); ++i)
    if (a.points[i] == Vec3(1, 1, 1)) shared = int(i);
  for (auto& p : b.points) a.points.push_back(p + Vec3(1, 1, 1));
  for (auto f : b.faces) {
    for (int& v : f) v = b.points[v] == Vec3(0, 0, 0) ? shared : v + offset;
    a.faces.push_back(f);
  }
  removeUnreferencedVertices(a);
  CheckReport r = checkSoup(a, true);
  auto& i = expectIssue(r, "non_manifold_vertices", 1);
  EXPECT_NE(i.example.find("2 separate fans"), std::string::npos) << i.example;
  EXPECT_FALSE(r.buildable());
}

TEST(Checks, FlippedFaceIsFoundAndRepaired) {
  PolygonSoup s = test::soupOf(test::makeCube(2));
  std::reverse(s.faces[7].begin(), s.faces[7].end());
  CheckReport r = checkSoup(s, true);
  expectIssue(r, "inconsistent_orientation", 3);
  bool orientable = false;
  EXPECT_EQ(orientConsistently(s, orientable), 1u);
  EXPECT_TRUE(orientable);
  EXPECT_TRUE(checkSoup(s, true).ok());
}

TEST(Checks, InsideOutClosedMeshIsTurnedOutward) {
  PolygonSoup s = test::soupOf(test::makeCube(2));
  for (auto& f : s.faces) std::reverse(f.begin(), f.end());
  bool orientable = false;
  EXPECT_EQ(orientConsistently(s, orientable), s.faces.size());
}

TEST(Checks, MoebiusStripIsNotOrientable) {
  PolygonSoup s;
  const int n = 12;
  for (int i = 0; i < n; ++i) {
    double a = 2 * M_PI * i / n, t = a / 2;
    Vec3 c(std::cos(a), std::sin(a), 0), w(std::cos(a) * std::cos(t), std::sin(a) * std::cos(t), std::sin(t));
    s.points.push_back(c - 0.2 * w);
    s.points.push_back(c + 0.2 * w);
  }
  for (int i = 0; i < n; ++i) {
    int a = 2 * i, b = 2 * i + 1, c = 2 * ((i + 1) % n), d = c + 1;
    if (i == n - 1) std::swap(c, d);  // the half twist
    s.faces.push_back({a, c, d});
    s.faces.push_back({a, d, b});
  }
  CheckReport r = checkSoup(s, true);
  EXPECT_FALSE(r.orientable);
  EXPECT_NE(r.find("non_orientable"), nullptr);
}

TEST(Checks, ComponentsAndSelfIntersections) {
  TriMesh m = test::makeCube(2);
  CheckReport r;
  checkMesh(m, r);
  EXPECT_TRUE(r.issues.empty());
  // Push the centre of the top face down through the bottom face.
  for (auto v : m.vertices())
    if (m.point(v) == Vec3(0.5, 0.5, 1.0)) m.point(v) = Vec3(0.5, 0.5, -0.5);
  checkMesh(m, r);
  auto& i = expectIssue(r, "self_intersections", selfIntersections(m, 1000).size());
  EXPECT_GT(i.count, 0u);
}
