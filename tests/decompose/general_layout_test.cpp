// The general layout construction (decompose/general) on small analytic meshes: flat disks with
// 1-6 boundary corners, a square plate with a round hole (an annulus with corners), a plate
// with three square holes, a holed face between two sharp rims; each laid out on the
// reference, carried by the transport to a deformed copy and meshed there. Refusals by name.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>

#include "decompose/general/general_layout.h"
#include "family/build_instance.h"
#include "layout_test_support.h"
#include "support/shapes.h"
#include "support/shapes_holes.h"

namespace isoquad {
namespace {

using VH = TriMesh::VertexHandle;

// A flat star-shaped disk round `centre`: rings of the closed boundary polygon `rim`
// (counter-clockwise) scaled towards the centre, split into triangles.
TriMesh starDisk(const std::vector<Vec3>& rim, int rings, Vec3 centre = Vec3(0, 0, 0)) {
  TriMesh m;
  const size_t n = rim.size();
  const VH c = m.add_vertex(centre);
  std::vector<std::vector<VH>> ring(size_t(rings) + 1);
  for (int r = 1; r <= rings; ++r)
    for (size_t j = 0; j < n; ++j) ring[size_t(r)].push_back(m.add_vertex(centre + (rim[j] - centre) * (double(r) / rings)));
  for (size_t j = 0; j < n; ++j) m.add_face(c, ring[1][j], ring[1][(j + 1) % n]);
  for (int r = 1; r < rings; ++r)
    for (size_t j = 0; j < n; ++j) {
      const size_t k = (j + 1) % n;
      m.add_face(ring[size_t(r)][j], ring[size_t(r) + 1][j], ring[size_t(r) + 1][k]);
      m.add_face(ring[size_t(r)][j], ring[size_t(r) + 1][k], ring[size_t(r)][k]);
    }
  return m;
}

// A closed polygon through `corners` (counter-clockwise) with `per_side` points per side,
// each side bulging by `bulge` times its length to its right (outwards; 0: straight).
std::vector<Vec3> polygonRim(const std::vector<Vec3>& corners, int per_side, double bulge = 0) {
  std::vector<Vec3> rim;
  for (size_t k = 0; k < corners.size(); ++k) {
    const Vec3 a = corners[k], b = corners[(k + 1) % corners.size()];
    const Vec3 d = b - a, out(d[1], -d[0], 0);
    for (int i = 0; i < per_side; ++i) {
      const double t = double(i) / per_side;
      rim.push_back(a + d * t + out * (bulge * 4 * t * (1 - t)));
    }
  }
  return rim;
}

// A flat disk whose boundary has k corners: the regular k-gon for k >= 3, a lens (two arcs)
// for k = 2, a teardrop (a circle and its two tangents from one point) for k = 1.
TriMesh cornerDisk(int k) {
  std::vector<Vec3> rim;
  if (k >= 3) {
    std::vector<Vec3> c;
    for (int i = 0; i < k; ++i) c.push_back(Vec3(std::cos(2 * M_PI * i / k), std::sin(2 * M_PI * i / k), 0));
    rim = polygonRim(c, 24 / k + 2);
  } else if (k == 2) {
    rim = polygonRim({Vec3(1, 0, 0), Vec3(-1, 0, 0)}, 14, 0.3);
  } else {
    const double d = 2, a = std::acos(1 / d);  // tip at (d, 0), tangent points at +-a
    for (int i = 0; i < 5; ++i) rim.push_back(Vec3(d, 0, 0) + (Vec3(std::cos(a), std::sin(a), 0) - Vec3(d, 0, 0)) * (i / 5.0));
    for (int i = 0; i < 24; ++i) {
      const double t = a + (2 * M_PI - 2 * a) * i / 24.0;
      rim.push_back(Vec3(std::cos(t), std::sin(t), 0));
    }
    for (int i = 0; i < 5; ++i) rim.push_back(Vec3(std::cos(a), -std::sin(a), 0) + (Vec3(d, 0, 0) - Vec3(std::cos(a), -std::sin(a), 0)) * (i / 5.0));
  }
  return starDisk(rim, 6);
}

// The flat band between a circle of radius r (inner) and the square [-1, 1]^2 (outer), nu
// points round each (a multiple of 4: the square's corners are rim points), `rows` rows.
TriMesh squareWithRoundHole(double r, int nu = 32, int rows = 5) {
  TriMesh m;
  std::vector<std::vector<VH>> row(size_t(rows) + 1);
  for (int i = 0; i <= rows; ++i)
    for (int j = 0; j < nu; ++j) {
      const double t = 2 * M_PI * j / nu + M_PI / 4;
      const Vec3 in(r * std::cos(t), r * std::sin(t), 0);
      const double s = 1 / std::max(std::abs(std::cos(t)), std::abs(std::sin(t)));
      const Vec3 out(s * std::cos(t), s * std::sin(t), 0);
      row[size_t(i)].push_back(m.add_vertex(in + (out - in) * (double(i) / rows)));
    }
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < nu; ++j) {
      const int k = (j + 1) % nu;
      m.add_face(row[size_t(i)][size_t(j)], row[size_t(i) + 1][size_t(j)], row[size_t(i) + 1][size_t(k)]);
      m.add_face(row[size_t(i)][size_t(j)], row[size_t(i) + 1][size_t(k)], row[size_t(i)][size_t(k)]);
    }
  return m;
}

// The square [-1, 1]^2 on an n x n grid without the cells of the given blocks (i0, j0, size).
TriMesh plateWithSquareHoles(int n, const std::vector<std::array<int, 3>>& holes) {
  TriMesh m;
  std::map<std::pair<int, int>, VH> vs;
  auto vertex = [&](int i, int j) {
    auto it = vs.find({i, j});
    if (it != vs.end()) return it->second;
    return vs[{i, j}] = m.add_vertex(Vec3(-1 + 2.0 * i / n, -1 + 2.0 * j / n, 0));
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      bool hole = false;
      for (auto& h : holes) hole = hole || (i >= h[0] && i < h[0] + h[2] && j >= h[1] && j < h[1] + h[2]);
      if (hole) continue;
      m.add_face(vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1));
      m.add_face(vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1));
    }
  return m;
}

// Another instance of the same part: stretched, sheared and (`bend`) bent out of its plane.
TriMesh deformed(TriMesh m, double bend) {
  for (auto v : m.vertices()) {
    const Vec3 p = m.point(v);
    m.set_point(v, Vec3(1.15 * p[0] + 0.1 * p[1], 0.9 * p[1], p[2] + bend * p[0] * p[0]));
  }
  return m;
}

LayoutRequest general(double edge) {
  LayoutRequest r = test::coarse(edge);
  r.layout = "general";
  r.transfer = "transport";
  return r;
}

// Lays `ref` out with the general construction and meshes it and its deformed copy through
// the transport: all quads, none inverted, no flipped map triangle. Returns the layout.
FamilyLayout expectMeshes(TriMesh ref, const std::string& name, double edge = 0.1, double bend = 0.15) {
  FamilyLayout f = layoutReference(ref, general(edge), name);
  EXPECT_EQ(f.construction, "general") << name;
  EXPECT_EQ(f.transfer, "transport") << name << ": " << f.transfer_note;
  TriMesh other = deformed(ref, bend);
  if (const char* dump = std::getenv("ISOQUAD_TEST_DUMP")) {  // for looking at a failure
    test::writeMesh(ref, std::string(dump) + "/" + name + ".obj");
    test::writeMesh(other, std::string(dump) + "/" + name + "_deformed.obj");
  }
  for (auto [mesh, which] : {std::pair<TriMesh*, std::string>{&ref, name}, {&other, name + " deformed"}}) {
    InstanceQuads q = meshInstance(*mesh, f, which, false);
    EXPECT_EQ(q.quality.pure_quad_ratio, 1.0) << which;
    EXPECT_EQ(q.quality.inverted, 0u) << which;
    EXPECT_EQ(q.flipped, 0u) << which;
    EXPECT_GT(q.quality.sj_min, 0.1) << which;
    std::printf("%s: %zu patches, %zu quads, SJ min %.3f mean %.3f\n", which.c_str(), q.layout.patches.size(), q.quality.quads, q.quality.sj_min, q.quality.sj_mean);
    EXPECT_EQ(q.layout.patches.size(), f.layout.patches.size()) << which;
  }
  return f;
}

TEST(GeneralLayout, DisksWithOneToSixCorners) {
  for (int k = 1; k <= 6; ++k) {
    SCOPED_TRACE("corners " + std::to_string(k));
    FamilyLayout f = expectMeshes(cornerDisk(k), "disk" + std::to_string(k));
    size_t corner_nodes = 0;  // every boundary corner is a node of the layout (valence 2)
    for (auto& n : f.layout.nodes) corner_nodes += n.on_boundary && n.valence == 2;
    EXPECT_EQ(corner_nodes, size_t(k));
  }
}

TEST(GeneralLayout, SquareWithRoundHoleIsAnAnnulusWithCorners) {
  FamilyLayout f = expectMeshes(squareWithRoundHole(0.4), "square_hole");
  size_t irregular = 0;
  for (auto& n : f.layout.nodes) irregular += n.irregular;
  // The hole takes the square's four corner directions: four quad cells, no irregular node.
  EXPECT_EQ(irregular, 0u);
  EXPECT_EQ(f.layout.patches.size(), 16u);
}

TEST(GeneralLayout, PlateWithThreeHoles) {
  expectMeshes(plateWithSquareHoles(16, {{{3, 3, 3}}, {{10, 3, 3}}, {{6, 10, 4}}}), "plate3", 0.08);
}

TEST(GeneralLayout, SixLoopFlatPlate) { expectMeshes(test::makeFlatPlateSixLoops(20), "plate6", 0.08); }

TEST(GeneralLayout, BoxFacesWithCornerLoops) {
  // Six 4-corner disks sharing their sides: every corner and side is shared by three / two regions.
  expectMeshes(test::makeCube(4), "cube", 0.2, 0.0);
}

TEST(GeneralLayout, ReplayIsRefusedNamingTheRegion) {
  TriMesh m = cornerDisk(5);
  LayoutRequest r = general(0.1);
  r.transfer = "replay";
  try {
    layoutReference(m, r, "disk5");
    FAIL() << "a general layout with --transfer replay was accepted";
  } catch (const LayoutError& e) {
    EXPECT_NE(std::string(e.what()).find("region 0: disk"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("laid out by the general construction: use --transfer transport"), std::string::npos) << e.what();
  }
  auto curves = generalLayout(m, DecomposeOptions{});
  ASSERT_TRUE(curves) << curves.error;
  auto replay = decomposeReplay(m, DecomposeOptions{}, curves.value.record);
  ASSERT_FALSE(replay);
  EXPECT_NE(replay.error.find("laid out by the general construction: use --transfer transport"), std::string::npos) << replay.error;
}

TEST(GeneralLayout, ClosedSmoothSurfaceIsRefusedByName) {
  TriMesh t = test::makeTorus(48, 24);  // fine enough that no edge is sharp
  auto r = generalLayout(t, DecomposeOptions{});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error.find("region 0"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("without loops"), std::string::npos) << r.error;
}

TEST(GeneralLayout, AutoTakesTheTemplatesWhereTheyApply) {
  TriMesh m = test::makeDisk(24, 6);  // a smooth disk: the O-grid template
  LayoutRequest r = general(0.1);
  r.layout = "auto";
  FamilyLayout f = layoutReference(m, r, "disk");
  EXPECT_EQ(f.construction, "templates");
  EXPECT_TRUE(f.record.general_regions.empty());
  TriMesh k = cornerDisk(3);  // no template for a 3-corner disk inside... the whole mesh: general
  FamilyLayout g = layoutReference(k, r, "disk3");
  EXPECT_EQ(g.construction, "general");
  EXPECT_NE(g.construction_note.find("the templates refuse"), std::string::npos) << g.construction_note;
}

TEST(GeneralLayout, UnknownConstructionIsRefused) {
  TriMesh m = cornerDisk(4);
  LayoutRequest r = general(0.1);
  r.layout = "motorcycle";
  EXPECT_THROW(layoutReference(m, r, "disk4"), LayoutError);
}

}  // namespace
}  // namespace isoquad
