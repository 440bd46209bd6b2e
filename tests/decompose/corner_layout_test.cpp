// Corner loops (open sharp curves through corners: B-Rep face rims) and their templates: a
// 4-corner face is one patch, corners are nodes, sides are sharp arcs; the cube end to end and
// replayed on a deformed copy; faces and loops with corner counts no template takes refused by
// name.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include <nlohmann/json.hpp>
#include <string>

#include "decompose/decompose.h"
#include "decompose/loops.h"
#include "decompose/cuboid/pant_corner_hub.h"
#include "decompose/templates.h"
#include "family/build_instance.h"
#include "family/replay_layout.h"
#include "layout/layout_checks.h"
#include "mesh/sharp_features.h"
#include "quads/family_checks.h"
#include "support/shapes.h"
#include "layout_test_support.h"
#include "support/shapes_genus.h"
#include "surface/harmonic.h"

namespace isoquad {
namespace {

using test::coarse;

// The error text decomposing `m` as a reference gives ("" when it succeeds).
std::string referenceError(TriMesh m) {
  auto r = decomposeReference(m, DecomposeOptions{});
  return r ? "" : r.error;
}

// Regular tetrahedron, each face an n-subdivided triangle (vertices shared along the edges):
// four 3-corner faces.
TriMesh tetrahedron(int n) {
  const Vec3 c[4] = {Vec3(1, 1, 1), Vec3(1, -1, -1), Vec3(-1, 1, -1), Vec3(-1, -1, 1)};
  const int faces[4][3] = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  TriMesh m;
  std::map<std::array<long, 3>, OpenMesh::VertexHandle> at;
  auto vertex = [&](const Vec3& p) {
    const std::array<long, 3> key{std::lround(p[0] * 1e6), std::lround(p[1] * 1e6), std::lround(p[2] * 1e6)};
    auto it = at.find(key);
    return it != at.end() ? it->second : (at[key] = m.add_vertex(p));
  };
  for (auto& f : faces) {
    auto p = [&](int i, int j) { return vertex(c[f[0]] + (c[f[1]] - c[f[0]]) * (double(i) / n) + (c[f[2]] - c[f[0]]) * (double(j) / n)); };
    for (int i = 0; i < n; ++i)
      for (int j = 0; i + j < n; ++j) {
        m.add_face(p(i, j), p(i + 1, j), p(i, j + 1));
        if (i + j + 1 < n) m.add_face(p(i + 1, j), p(i + 1, j + 1), p(i, j + 1));
      }
  }
  return m;
}

TEST(CornerLayout, CubeHasSixCornerLoopsOfFourCorners) {
  TriMesh m = test::makeCube(4);
  FeatureGraph fg = detectSharpFeatures(m);
  auto loops = meshLoops(m, fg);
  ASSERT_TRUE(loops) << loops.error;
  ASSERT_EQ(loops.value.size(), 6u);
  for (const MeshLoop& l : loops.value) {
    EXPECT_TRUE(isCornerLoop(l));
    ASSERT_EQ(l.corners.size(), 4u);
    EXPECT_EQ(l.vertices.front(), l.corners.front());
    EXPECT_NEAR(l.length, 4.0, 1e-9);  // a unit square's rim
  }
}

TEST(CornerLayout, CubeIsSixPatchesWithEightValenceThreeNodes) {
  TriMesh m = test::makeCube(4);
  std::vector<std::string> regions;
  FamilyLayout f = layoutReference(m, coarse(0.125), "cube", &regions);
  ASSERT_EQ(regions.size(), 6u);
  for (auto& r : regions) EXPECT_NE(r.find("disk"), std::string::npos) << r;
  EXPECT_EQ(f.layout.nodes.size(), 8u);
  EXPECT_EQ(f.layout.arcs.size(), 12u);
  EXPECT_EQ(f.layout.patches.size(), 6u);
  LayoutCheckOptions o;
  o.expected_euler = 2;
  const auto problems = checkLayout(f.layout, o);
  EXPECT_TRUE(problems.empty()) << problems.front();
  for (auto& n : f.layout.nodes) {
    EXPECT_EQ(n.valence, 3);
    EXPECT_TRUE(n.on_sharp);
  }
  InstanceQuads q = meshInstance(m, f, "cube");
  EXPECT_EQ(q.quality.pure_quad_ratio, 1.0);
  EXPECT_EQ(q.quality.inverted, 0u);
  EXPECT_EQ(q.flipped, 0u);
  EXPECT_GT(q.quality.sj_min, 0.9);  // flat square faces: (near) square quads
  EXPECT_LT(q.distance.max, 1e-6);
}

TEST(CornerLayout, CubeReplaysOnAStretchedFinerCopyWithIdenticalConnectivity) {
  TriMesh ref = test::makeCube(4);
  FamilyLayout f = layoutReference(ref, coarse(0.125), "cube");
  TriMesh other = test::stretched(test::makeCube(5));  // other triangulation and geometry
  InstanceQuads a = meshInstance(ref, f, "cube", false);
  InstanceQuads b = meshInstance(other, f, "cube_stretched", false);
  for (const InstanceQuads* q : {&a, &b}) {
    EXPECT_EQ(q->quality.pure_quad_ratio, 1.0) << q->name;
    EXPECT_EQ(q->quality.inverted, 0u) << q->name;
    EXPECT_EQ(q->flipped, 0u) << q->name;
  }
  EXPECT_FALSE(firstConnectivityDifference({&a.quads, &b.quads}, {"cube", "cube_stretched"}));
  // Node k is the same cube corner on both: stretched() maps (x, y, z) to (1.1 x, 0.95 y, z + 0.05 x).
  for (size_t k = 0; k < 8; ++k) {
    const Vec3 p = a.layout.nodes[k].position;
    EXPECT_LT((Vec3(1.1 * p[0], 0.95 * p[1], p[2] + 0.05 * p[0]) - b.layout.nodes[k].position).norm(), 1e-9) << k;
  }
}

TEST(CornerLayout, CornersRoundTripThroughTheLayoutFile) {
  TriMesh m = test::makeCube(3);
  FamilyLayout f = layoutReference(m, coarse(0.2), "cube");
  const std::string path = std::string(ISOQUAD_TEST_OUT) + "/decompose_cube_layout.json";
  saveFamilyLayout(f, path);
  FamilyLayout g = loadFamilyLayout(path);
  ASSERT_EQ(g.record.loops.size(), 6u);
  for (size_t k = 0; k < 6; ++k) EXPECT_EQ(g.record.loops[k].corner_points, f.record.loops[k].corner_points);
  InstanceQuads a = meshInstance(m, f, "a", false), b = meshInstance(m, g, "b", false);
  EXPECT_EQ(a.quads.positions, b.quads.positions);
}

TEST(CornerLayout, ReplayRefusesAnInstanceWithOtherCornersByName) {
  TriMesh m = test::makeCube(3);
  FamilyLayout f = layoutReference(m, coarse(0.2), "cube");
  for (auto& l : f.record.loops) l.corner_points.pop_back();  // a reference with 3-corner faces
  TriMesh other = test::makeCube(3);
  std::string error;
  try {
    meshInstance(other, f, "inst_7.stl", false);
  } catch (const LayoutError& e) {
    error = e.what();
  }
  EXPECT_NE(error.find("inst_7.stl"), std::string::npos) << error;
  EXPECT_NE(error.find("has 4 corners, the reference's has 3"), std::string::npos) << error;
}

TEST(CornerLayout, ThreeCornerFaceIsRefusedNamingRegionAndCount) {
  const std::string error = referenceError(tetrahedron(4));
  EXPECT_NE(error.find("region "), std::string::npos) << error;
  EXPECT_NE(error.find("a disk with 3 corners on loop"), std::string::npos) << error;
  EXPECT_NE(error.find("needs 4"), std::string::npos) << error;
}

// The slab with square through-holes: its top and bottom faces are pants whose three loops
// all have 4 corners (outer rim and both square hole rims); a corner loop is never the hub and
// no template makes the hub square from corners yet, so this is refused by name.
TEST(CornerLayout, PantWithCornersOnAllThreeLoopsIsRefusedByName) {
  const std::string error = referenceError(test::makeGenus2Plate(2));
  EXPECT_NE(error.find("pant"), std::string::npos) << error;
  EXPECT_NE(error.find("3 of its loops have corners: only one can be the hub"), std::string::npos) << error;
}

// A square hole through a cube-like slab: its top face is an annulus between two corner loops.
TEST(CornerLayout, CornersOnAnAnnulusAreRefusedByName) {
  const std::string error = referenceError(test::makeHoledSlab(1, 1));
  EXPECT_NE(error.find("annulus"), std::string::npos) << error;
  EXPECT_NE(error.find("4 corners on loop"), std::string::npos) << error;
  EXPECT_NE(error.find("no template puts corners on the loops of a region of kind annulus"), std::string::npos) << error;
}

// An open box (the cube without its top face): the side faces' rims run along three box
// edges and the open top's boundary; no template for such a face, refused by name.
TEST(CornerLayout, RimMixingSharpAndBoundaryEdgesIsRefusedByName) {
  TriMesh m = test::makeCube(3);
  m.request_face_status(), m.request_edge_status(), m.request_vertex_status();
  for (auto f : m.faces()) {
    bool top = true;
    for (auto v : m.fv_range(f)) top = top && m.point(v)[2] > 1 - 1e-9;
    if (top) m.delete_face(f, true);
  }
  m.garbage_collection();
  FeatureGraph fg = detectSharpFeatures(m);
  auto loops = meshLoops(m, fg);
  ASSERT_FALSE(loops);
  EXPECT_NE(loops.error.find("also runs along the mesh boundary"), std::string::npos) << loops.error;
}

// The corner templates are data (templates/default.json): read back, and values no scheme of
// this build lays out refused by field.
TEST(CornerLayout, CornerTemplatesParseAndRefuseOtherCounts) {
  Templates t = builtinTemplates();
  EXPECT_EQ(t.disk.scheme, "corner-patch");
  EXPECT_EQ(t.disk.corners, 4);
  EXPECT_EQ(t.corner_loop.scheme, "corner-nodes");
  auto doc = nlohmann::json::parse(builtinTemplatesJson());
  for (auto& e : doc["templates"])
    if (e["region"] == "disk") e["corners"] = 3;
  auto r = parseTemplates(doc, "mine.json");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error.find("mine.json: templates[2].corners: 3"), std::string::npos) << r.error;
  doc = nlohmann::json::parse(builtinTemplatesJson());
  for (auto& e : doc["templates"])
    if (e["region"] == "corner-loop") e["scheme"] = "corner-arcs";
  r = parseTemplates(doc, "mine.json");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error.find("corner-loop scheme 'corner-arcs' is unknown"), std::string::npos) << r.error;
}

// Flat plate [0,2] x [0,1] on a 20 x 10 grid with two square holes (cells [4,6) x [4,6) and
// [14,16) x [4,6)): the plate's top face as a pant, its outer rim's 4 corners the hub's.
struct FlatPant {
  TriMesh mesh;
  std::vector<int> outer, left, right;  // boundary loops
  std::array<int, 4> corners;           // on `outer`, in its order
};

FlatPant flatPant() {
  FlatPant p;
  std::map<std::pair<int, int>, OpenMesh::VertexHandle> at;
  auto v = [&](int i, int j) {
    auto it = at.find({i, j});
    return it != at.end() ? it->second : (at[{i, j}] = p.mesh.add_vertex(Vec3(0.1 * i, 0.1 * j, 0)));
  };
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 10; ++j) {
      if (j >= 4 && j < 6 && ((i >= 4 && i < 6) || (i >= 14 && i < 16))) continue;
      p.mesh.add_face(v(i, j), v(i + 1, j), v(i + 1, j + 1));
      p.mesh.add_face(v(i, j), v(i + 1, j + 1), v(i, j + 1));
    }
  for (auto& l : boundary_loops(p.mesh)) {
    const double x = p.mesh.point(OpenMesh::VertexHandle(l[0]))[0];
    (l.size() > 8 ? p.outer : x < 1 ? p.left : p.right) = l;
  }
  size_t k = 0;
  for (int w : p.outer) {
    const Vec3 q = p.mesh.point(OpenMesh::VertexHandle(w));
    if ((q[0] < 1e-9 || q[0] > 2 - 1e-9) && (q[1] < 1e-9 || q[1] > 1 - 1e-9) && k < 4) p.corners[k++] = w;
  }
  return p;
}

TEST(CornerLayout, CornerHubCuboidPutsTheSquaresRoundTheHolesAndTheBottomEdgesBetween) {
  FlatPant p = flatPant();
  ASSERT_EQ(p.outer.size(), 60u);
  for (bool swap : {false, true}) {  // B1 = the left hole, then the right one: the X- side follows B1
    auto fc = cornerHubCuboid(p.mesh, p.corners, swap ? p.right : p.left, swap ? p.left : p.right);
    ASSERT_TRUE(fc) << fc.error;
    const FourCuboid& c = fc.value;
    auto pos = [&](int k) { return position(p.mesh, c.nodes[size_t(k)]); };
    const double xm = swap ? 2 : 0;  // the X- side's hub corners 0 and 3
    for (int k : {0, 3}) EXPECT_NEAR(pos(k)[0], xm, 1e-12) << k;
    for (int k : {1, 2}) EXPECT_NEAR(pos(k)[0], 2 - xm, 1e-12) << k;
    for (int k = 0; k < 4; ++k) EXPECT_TRUE(c.nodes[size_t(k)].is_vertex());
    EXPECT_GT(pos(0)[1], 0.5);  // Y+ (node 0) above Y- (node 3)
    EXPECT_LT(pos(3)[1], 0.5);
    // Lower corners between the holes (x in (0.6, 1.4)), above / below them (y 0.4..0.6).
    for (int k = 4; k < 8; ++k) {
      EXPECT_GT(pos(k)[0], 0.6) << k;
      EXPECT_LT(pos(k)[0], 1.4) << k;
    }
    for (int k : {4, 6}) EXPECT_GT(pos(k)[1], 0.6) << k;
    for (int k : {5, 7}) EXPECT_LT(pos(k)[1], 0.4) << k;
    ASSERT_EQ(c.arcs.size(), 8u);  // 3 + 3 square sides, 2 bottom edges
    for (const FourCuboidArc& a : c.arcs) {
      EXPECT_LT((position(p.mesh, a.curve.points.front()) - pos(a.from)).norm(), 1e-12);
      EXPECT_LT((position(p.mesh, a.curve.points.back()) - pos(a.to)).norm(), 1e-12);
      for (const SurfacePoint& q : a.curve.points) {  // never on a hole's rim
        const Vec3 x = position(p.mesh, q);
        const bool in_hole_box = x[1] > 0.4 - 1e-9 && x[1] < 0.6 + 1e-9 && ((x[0] > 0.4 - 1e-9 && x[0] < 0.6 + 1e-9) || (x[0] > 1.4 - 1e-9 && x[0] < 1.6 + 1e-9));
        EXPECT_FALSE(in_hole_box) << a.from << "-" << a.to;
      }
    }
  }
}

// On a flat face the square map is affine (MVC's linear precision), so the grid's lines are
// the straight lines x = const, y = const at the fractions of the room round the holes
// (pant_corner_hub.h): columns 0.4 of the way from a hole's box to the rim and a third of the
// way across the gap, rows from the boxes' mean extent; B1's columns come first either way.
TEST(CornerLayout, CornerHubGridCutsTheFaceIntoBlocksRoundTheHolesAndRectangles) {
  FlatPant p = flatPant();
  for (bool swap : {false, true}) {
    auto g = cornerHubGrid(p.mesh, p.corners, swap ? p.right : p.left, swap ? p.left : p.right);
    ASSERT_TRUE(g) << g.error;
    const CornerGrid& c = g.value;
    ASSERT_EQ(c.nodes.size(), 24u);  // 6 columns x 4 rows of crossings
    ASSERT_EQ(c.arcs.size(), 22u);   // 2 rows of 5 pieces, 4 columns of 3
    // The hole boxes in x: [0.4, 0.6], [1.4, 1.6]; rim at 0 and 2, gap 0.8: columns at
    // 0.4 - 0.4 * 0.4, 0.6 + 0.8 / 3, 1.4 - 0.8 / 3, 1.6 + 0.4 * 0.4 (mirrored when B1 is the right hole).
    std::vector<double> xs{0, 0.24, 0.6 + 0.8 / 3, 1.4 - 0.8 / 3, 1.76, 2};
    if (swap) std::reverse(xs.begin(), xs.end());
    const double ys[4] = {0, 0.24, 0.76, 1};  // rows: 0.4 of the room from the boxes [0.4, 0.6]
    std::vector<double> got_y;
    for (size_t j = 0; j < 4; ++j)
      for (size_t i = 0; i < 6; ++i) {
        const size_t k = j * 6 + i;
        const Vec3 x = position(p.mesh, c.nodes[k]);
        EXPECT_NEAR(x[0], xs[i], 1e-6) << "node " << k << (swap ? " (swapped)" : "");
        got_y.push_back(x[1]);
        EXPECT_EQ(c.on_rim[k] != 0, i == 0 || i == 5 || j == 0 || j == 3) << k;
        EXPECT_EQ(c.corner[k] >= 0, (i == 0 || i == 5) && (j == 0 || j == 3)) << k;
      }
    // Rows at 0.24 and 0.76, or mirrored in y (the map's orientation follows the corners).
    const bool flipped_y = got_y[6] > 0.5;
    for (size_t j = 0; j < 4; ++j)
      for (size_t i = 0; i < 6; ++i) EXPECT_NEAR(got_y[j * 6 + i], flipped_y ? 1 - ys[j] : ys[j], 1e-6) << j << "," << i;
    for (const FourCuboidArc& a : c.arcs) {
      const Vec3 from = position(p.mesh, c.nodes[size_t(a.from)]), to = position(p.mesh, c.nodes[size_t(a.to)]);
      EXPECT_LT((position(p.mesh, a.curve.points.front()) - from).norm(), 1e-12);
      EXPECT_LT((position(p.mesh, a.curve.points.back()) - to).norm(), 1e-12);
      for (const SurfacePoint& q : a.curve.points) {  // straight, and never into a hole
        const Vec3 x = position(p.mesh, q);
        const Vec3 d = to - from;
        EXPECT_LT(std::abs((x - from)[0] * d[1] - (x - from)[1] * d[0]) / d.norm(), 1e-6) << a.from << "-" << a.to;
        const bool in_hole = x[1] > 0.4 + 1e-9 && x[1] < 0.6 - 1e-9 && ((x[0] > 0.4 + 1e-9 && x[0] < 0.6 - 1e-9) || (x[0] > 1.4 + 1e-9 && x[0] < 1.6 - 1e-9));
        EXPECT_FALSE(in_hole) << a.from << "-" << a.to;
      }
    }
  }
}

// The sample plate's shape, small: the slab [-2,2] x [-1.2,1.2] x [0,0.3] with round holes of
// radii r1, r2 at (-sep/2, 0) and (sep/2, 0). Each half [-2,0], [0,2] of a face is a ring grid:
// `around` points on the half's rectangle (uniform per side, shared along x = 0), the circle's
// point on the same ray from the hole's centre, `rings` rows between; walls of 2 rows.
TriMesh roundHolePlate(double r1, double r2, double sep, int around = 48, int rings = 5) {
  const double H = 1.2, T = 0.3;
  TriMesh m;
  std::map<std::array<long, 3>, OpenMesh::VertexHandle> at;
  auto vertex = [&](const Vec3& p) {
    const std::array<long, 3> key{std::lround(p[0] * 1e7), std::lround(p[1] * 1e7), std::lround(p[2] * 1e7)};
    auto it = at.find(key);
    return it != at.end() ? it->second : (at[key] = m.add_vertex(p));
  };
  // Quad a-b-c-d (counter-clockwise seen from outside) as two triangles over the shorter diagonal.
  auto quad = [&](const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    auto A = vertex(a), B = vertex(b), C = vertex(c), D = vertex(d);
    if ((a - c).norm() <= (b - d).norm()) {
      m.add_face(A, B, C), m.add_face(A, C, D);
    } else {
      m.add_face(A, B, D), m.add_face(B, C, D);
    }
  };
  const int side = around / 4;
  for (int half = 0; half < 2; ++half) {
    const double x0 = half ? 0.0 : -2.0, x1 = x0 + 2, cx = half ? sep / 2 : -sep / 2, r = half ? r2 : r1;
    // The rectangle's point k (counter-clockwise from (x1, -H)) and the circle's on its ray.
    auto rect = [&](int k) {
      k %= around;
      const double t = double(k % side) / side;
      switch (k / side) {
        case 0: return Vec3(x1, -H + 2 * H * t, 0);
        case 1: return Vec3(x1 - 2 * t, H, 0);
        case 2: return Vec3(x0, H - 2 * H * t, 0);
        default: return Vec3(x0 + 2 * t, -H, 0);
      }
    };
    auto grid = [&](int k, int i, double z) {
      const Vec3 q = rect(k), c(cx, 0, 0), d = (q - c).normalized();
      const Vec3 p = c + d * r + (q - c - d * r) * (double(i) / rings);
      return Vec3(p[0], p[1], z);
    };
    for (int k = 0; k < around; ++k) {
      for (int i = 0; i < rings; ++i) {
        quad(grid(k, i, T), grid(k, i + 1, T), grid(k + 1, i + 1, T), grid(k + 1, i, T));  // top, normal +z
        quad(grid(k, i, 0), grid(k + 1, i, 0), grid(k + 1, i + 1, 0), grid(k, i + 1, 0));  // bottom, normal -z
      }
      for (int w = 0; w < 2; ++w) {  // the hole's wall, normal towards its axis
        const double z0 = T * w / 2, z1 = T * (w + 1) / 2;
        quad(grid(k, 0, z0), grid(k, 0, z1), grid(k + 1, 0, z1), grid(k + 1, 0, z0));
      }
    }
  }
  // The outer wall, counter-clockwise round the slab (outward normal), spacing as the faces'.
  std::vector<Vec3> rim;
  const int side2 = around / 4;
  for (int k = 0; k < 2 * side2; ++k) rim.push_back(Vec3(-2 + 4.0 * k / (2 * side2), -H, 0));
  for (int k = 0; k < side2; ++k) rim.push_back(Vec3(2, -H + 2 * H * k / side2, 0));
  for (int k = 0; k < 2 * side2; ++k) rim.push_back(Vec3(2 - 4.0 * k / (2 * side2), H, 0));
  for (int k = 0; k < side2; ++k) rim.push_back(Vec3(-2, H - 2 * H * k / side2, 0));
  for (size_t k = 0; k < rim.size(); ++k)
    for (int w = 0; w < 2; ++w) {
      const Vec3 a = rim[k], b = rim[(k + 1) % rim.size()], up0(0, 0, T * w / 2), up1(0, 0, T * (w + 1) / 2);
      quad(a + up0, b + up0, b + up1, a + up1);
    }
  return m;
}

TEST(CornerLayout, RoundHolePlateIsAClosedGenus2Slab) {
  TriMesh m = roundHolePlate(0.45, 0.45, 2.0);
  int boundary = 0;
  for (auto h : m.halfedges()) boundary += m.is_boundary(h);
  EXPECT_EQ(boundary, 0);
  EXPECT_EQ(int(m.n_vertices()) - int(m.n_edges()) + int(m.n_faces()), -2);  // genus 2
}

// The hole rims' nodes (where the branch annuli's arcs land) sit at the reference's directions
// from the hole's centre on every instance, whatever the hole's radius and place: the drift
// of the plate's hole landmarks came from gradient arcs landing elsewhere on each instance.
TEST(CornerLayout, RoundHolePlateRimNodesKeepTheirDirectionsOnAnInstance) {
  const double sep = 2.0;
  TriMesh ref = roundHolePlate(0.45, 0.45, sep);
  LayoutRequest r = coarse(0.1);
  r.options.templates.pant.corner_hub = PantScheme::FourCuboid;  // the box corners' arcs run to the holes there
  r.candidates = false;  // the template's scheme, not the better-scoring candidate (family/candidate_layouts.h)
  FamilyLayout f = layoutReference(ref, r, "plate");
  TriMesh other = roundHolePlate(0.3, 0.6, 2.3, 40, 6);  // other radii, separation and triangulation
  InstanceQuads a = meshInstance(ref, f, "plate", false);
  InstanceQuads b = meshInstance(other, f, "plate_b", false);
  EXPECT_FALSE(firstConnectivityDifference({&a.quads, &b.quads}, {"plate", "plate_b"}));
  // Node k on a rim of the reference: its angle round its hole, and the same node's on the instance.
  int on_rims = 0;
  for (size_t k = 0; k < a.layout.nodes.size(); ++k) {
    const Vec3 p = a.layout.nodes[k].position, q = b.layout.nodes[k].position;
    const double c = p[0] < 0 ? -sep / 2 : sep / 2;
    if (std::abs(std::hypot(p[0] - c, p[1]) - 0.45) > 0.01 || p[2] < -1e-9) continue;  // on a rim's polygon (chords sag < 0.01)
    ++on_rims;
    const double cq = q[0] < 0 ? -1.15 : 1.15, rq = q[0] < 0 ? 0.3 : 0.6;
    ASSERT_NEAR(std::hypot(q[0] - cq, q[1]), rq, 0.01) << "node " << k << " is not on its hole's rim on the instance";
    const double da = std::remainder(std::atan2(q[1], q[0] - cq) - std::atan2(p[1], p[0] - c), 2 * M_PI);
    EXPECT_LT(std::abs(da), 0.01) << "node " << k << " turned by " << da << " rad";  // the ray hits a chord: < 1/100 rad
  }
  EXPECT_EQ(on_rims, 16);  // 4 per rim, 2 rims per hole
  // The arcs from the box corners into the branch annuli start straight (a third of their
  // length): the pulled-back map segment zigzags at the triangulation's vertices there.
  for (const InstanceQuads* q : {&a, &b}) {
    int straight_starts = 0;
    for (const LayoutArc& arc : q->layout.arcs) {
      const Vec3 c = arc.polyline.front();
      const bool box_corner = std::abs(std::abs(c[0]) - 2) < 1e-9 && std::abs(std::abs(c[1]) - 1.2) < 1e-9;
      const Vec3 e = arc.polyline.back();
      if (!box_corner || std::abs(std::hypot(std::abs(e[0]) - 1.15, e[1]) - 0.45) > 0.2 || arc.polyline.size() < 3) continue;
      double len = 0;
      for (size_t k = 1; k < arc.polyline.size(); ++k) len += (arc.polyline[k] - arc.polyline[k - 1]).norm();
      double run = 0;
      size_t k = 1;
      while (k + 1 < arc.polyline.size() && run + (arc.polyline[k] - arc.polyline[k - 1]).norm() < 0.3 * len)
        run += (arc.polyline[k] - arc.polyline[k - 1]).norm(), ++k;
      const Vec3 d = (arc.polyline[k - 1] - c).normalized();
      for (size_t j = 1; j < k; ++j) EXPECT_LT(((arc.polyline[j] - c) - d * (arc.polyline[j] - c).dot(d)).norm(), 1e-6) << q->name;
      ++straight_starts;
    }
    EXPECT_EQ(straight_starts, 8) << q->name;  // 4 box corners, top and bottom
  }
  for (const InstanceQuads* q : {&a, &b}) {
    EXPECT_EQ(q->quality.pure_quad_ratio, 1.0) << q->name;
    EXPECT_EQ(q->quality.inverted, 0u) << q->name;
  }
}

// The default corner hub, corner-grid: 13 rectangles and an O-grid block round each hole per
// face, the side faces split where the grid lines meet the rim; 66 patches, the 8 box corners
// (valence 3) and the 16 block corners (valence 5) irregular. Replayed on a plate with other
// radii, separation and triangulation: the same quads, and the quality the template is for.
TEST(CornerLayout, RoundHolePlateCornerGridReplaysWithSquareQuads) {
  TriMesh ref = roundHolePlate(0.45, 0.45, 2.0);
  FamilyLayout f = layoutReference(ref, coarse(0.1), "plate");
  EXPECT_EQ(f.layout.patches.size(), 66u);
  ASSERT_EQ(f.record.pant_schemes.size(), 2u);
  for (PantScheme s : f.record.pant_schemes) EXPECT_EQ(s, PantScheme::CornerGrid);
  TriMesh other = roundHolePlate(0.3, 0.6, 2.3, 40, 6);
  InstanceQuads a = meshInstance(ref, f, "plate", false);
  InstanceQuads b = meshInstance(other, f, "plate_b", false);
  EXPECT_FALSE(firstConnectivityDifference({&a.quads, &b.quads}, {"plate", "plate_b"}));
  for (const InstanceQuads* q : {&a, &b}) {
    EXPECT_EQ(q->quality.pure_quad_ratio, 1.0) << q->name;
    EXPECT_EQ(q->quality.inverted, 0u) << q->name;
    EXPECT_EQ(q->irregular_nodes, 24u) << q->name;
    EXPECT_GT(q->quality.sj_min, 0.4) << q->name;
    EXPECT_GT(q->quality.sj_mean, 0.9) << q->name;
  }
  // The four-cuboid corner hub on the same meshes: its long trapezoids bend many more quads.
  LayoutRequest r4 = coarse(0.1);
  r4.options.templates.pant.corner_hub = PantScheme::FourCuboid;
  r4.candidates = false;  // the template's scheme, not the better-scoring candidate (family/candidate_layouts.h)
  FamilyLayout f4 = layoutReference(ref, r4, "plate");
  // Its layout.json loads again: every pant records corner fractions (a corner hub's 1/4, 1/4).
  const std::string path4 = ::testing::TempDir() + "/corner_hub_cuboid_layout.json";
  saveFamilyLayout(f4, path4);
  FamilyLayout back4 = loadFamilyLayout(path4);
  EXPECT_EQ(back4.record.pant_corner_fractions.size(), back4.record.pant_hubs.size());
  EXPECT_EQ(back4.record.pant_schemes, f4.record.pant_schemes);
  for (auto [mesh, grid] : {std::pair{&ref, &a}, std::pair{&other, &b}}) {
    InstanceQuads q4 = meshInstance(*mesh, f4, grid->name + "_four_cuboid", false);
    EXPECT_GT(grid->quality.sj_mean, q4.quality.sj_mean + 0.05) << grid->name << " " << q4.quality.sj_mean;
  }
  // The layout survives layout.json with its scheme.
  const std::string path = ::testing::TempDir() + "/corner_grid_layout.json";
  saveFamilyLayout(f, path);
  FamilyLayout back = loadFamilyLayout(path);
  EXPECT_EQ(back.record.pant_schemes, f.record.pant_schemes);
  EXPECT_EQ(back.options.templates.pant.corner_hub, PantScheme::CornerGrid);
  TriMesh again = roundHolePlate(0.3, 0.6, 2.3, 40, 6);
  InstanceQuads c = meshInstance(again, back, "plate_c", false);
  EXPECT_FALSE(firstConnectivityDifference({&a.quads, &c.quads}, {"plate", "plate_c"}));
}

// A side face whose rim nodes do not pair across it (here the bottom face replayed as a
// four-cuboid, so the grid's nodes lie on the side faces' top edges only) is refused by name.
TEST(CornerLayout, SideFaceWithNodesOnOneSideOnlyIsRefusedByName) {
  TriMesh ref = roundHolePlate(0.45, 0.45, 2.0);
  FamilyLayout f = layoutReference(ref, coarse(0.1), "plate");
  ASSERT_EQ(f.record.pant_schemes.size(), 2u);
  f.record.pant_schemes[1] = PantScheme::FourCuboid;
  TriMesh other = roundHolePlate(0.45, 0.45, 2.0);
  std::string error;
  try {
    meshInstance(other, f, "plate_9.stl", false);
  } catch (const LayoutError& e) {
    error = e.what();
  }
  EXPECT_NE(error.find("plate_9.stl"), std::string::npos) << error;
  EXPECT_NE(error.find("a face is split only between two opposite sides with the same number of nodes"), std::string::npos) << error;
}

}  // namespace
}  // namespace isoquad
