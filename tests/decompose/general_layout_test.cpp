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
#include <random>

#include "decompose/general/cell_triangulation.h"
#include "decompose/general/general_layout.h"
#include "family/build_instance.h"
#include "param/layout_embedding.h"
#include "transport/transport.h"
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

// The flat mesh `m` (z = 0, normal +z) extruded to a closed solid of height h: its top, its
// bottom turned over, walls of `rows` rows along its boundary loops. Its rims and the walls'
// edges at boundary corners are sharp: every corner lies on corner loops (B-Rep faces).
TriMesh extruded(const TriMesh& m, double h, int rows = 2) {
  TriMesh out;
  std::vector<std::vector<VH>> level(size_t(rows) + 1, std::vector<VH>(m.n_vertices()));
  for (auto v : m.vertices()) {
    const Vec3 p = m.point(v);
    level[0][size_t(v.idx())] = out.add_vertex(Vec3(p[0], p[1], h));
    level[size_t(rows)][size_t(v.idx())] = out.add_vertex(Vec3(p[0], p[1], 0));
  }
  for (auto v : m.vertices())
    if (m.is_boundary(v))
      for (int r = 1; r < rows; ++r) {
        const Vec3 p = m.point(v);
        level[size_t(r)][size_t(v.idx())] = out.add_vertex(Vec3(p[0], p[1], h * (1 - double(r) / rows)));
      }
  for (auto f : m.faces()) {
    std::vector<VH> top, bottom;
    for (auto v : m.fv_range(f)) top.push_back(level[0][size_t(v.idx())]), bottom.push_back(level[size_t(rows)][size_t(v.idx())]);
    out.add_face(top);
    std::reverse(bottom.begin(), bottom.end());
    out.add_face(bottom);
  }
  for (auto hh : m.halfedges()) {
    if (!m.is_boundary(hh)) continue;
    const int a = m.from_vertex_handle(hh).idx(), b = m.to_vertex_handle(hh).idx();
    for (int r = 0; r < rows; ++r) {
      const VH at = level[size_t(r)][size_t(a)], bt = level[size_t(r)][size_t(b)];
      const VH ab = level[size_t(r) + 1][size_t(a)], bb = level[size_t(r) + 1][size_t(b)];
      out.add_face(at, bt, bb);
      out.add_face(at, bb, ab);
    }
  }
  return out;
}

// Another instance of the same part: stretched, sheared and (`bend`) bent out of its plane;
// or (`similar`) scaled only.
TriMesh deformed(TriMesh m, double bend, bool similar = false) {
  for (auto v : m.vertices()) {
    const Vec3 p = m.point(v);
    if (similar)
      m.set_point(v, p * 1.1);
    else
      m.set_point(v, Vec3(1.08 * p[0] + 0.04 * p[1], 0.95 * p[1], p[2] + bend * p[0] * p[0]));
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
FamilyLayout expectMeshes(TriMesh ref, const std::string& name, double edge = 0.1, double bend = 0.15, bool similar = false) {
  FamilyLayout f = layoutReference(ref, general(edge), name);
  EXPECT_EQ(f.construction, "general") << name;
  EXPECT_EQ(f.transfer, "transport") << name << ": " << f.transfer_note;
  TriMesh other = deformed(ref, bend, similar);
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

// Every corner of `corners` is a node of the layout.
void expectCornerNodes(const FamilyLayout& f, const std::vector<Vec3>& corners) {
  for (const Vec3& c : corners) {
    double best = INFINITY;
    for (auto& n : f.layout.nodes) best = std::min(best, (n.position - c).norm());
    EXPECT_LT(best, 1e-9) << "no node at corner (" << c[0] << ", " << c[1] << ", " << c[2] << ")";
  }
}

std::vector<Vec3> diskCorners(int k, double z) {
  if (k == 1) return {Vec3(2, 0, z)};
  if (k == 2) return {Vec3(1, 0, z), Vec3(-1, 0, z)};
  std::vector<Vec3> c;
  for (int i = 0; i < k; ++i) c.push_back(Vec3(std::cos(2 * M_PI * i / k), std::sin(2 * M_PI * i / k), z));
  return c;
}

TEST(GeneralLayout, DisksWithTwoToSixCornersAsPrismFaces) {
  // The top and bottom of a prism: disks with k corners on a corner loop each.
  for (int k = 2; k <= 6; ++k) {
    SCOPED_TRACE("corners " + std::to_string(k));
    FamilyLayout f = expectMeshes(extruded(cornerDisk(k), 0.5), "prism" + std::to_string(k));
    expectCornerNodes(f, diskCorners(k, 0.5));
    expectCornerNodes(f, diskCorners(k, 0.0));
  }
}

TEST(GeneralLayout, FlatDisksWithOneToSixBoundaryCorners) {
  // Open flat disks: their corners lie on the boundary loop, which the transport maps by arc
  // length (it anchors corners of corner loops only), so the other instance is a similar copy.
  for (int k = 1; k <= 6; ++k) {
    SCOPED_TRACE("corners " + std::to_string(k));
    FamilyLayout f = expectMeshes(cornerDisk(k), "disk" + std::to_string(k), 0.1, 0.0, true);
    expectCornerNodes(f, diskCorners(k, 0.0));
  }
}

TEST(GeneralLayout, SquareWithRoundHoleIsAnAnnulusWithCorners) {
  // A square plate with a round through-hole: its top and bottom are annuli with four corners
  // on the outer loop and none on the hole's rim, which takes the corners' directions.
  FamilyLayout f = expectMeshes(extruded(squareWithRoundHole(0.4), 0.3), "square_hole", 0.1, 0.0, true);
  for (double z : {0.0, 0.3}) expectCornerNodes(f, {Vec3(1, 1, z), Vec3(-1, 1, z), Vec3(-1, -1, z), Vec3(1, -1, z)});
}

// The hole's rim turns by 90 degrees between the four nodes every loop gets: with
// GeneralLayoutOptions::max_piece_turn = 45 each piece is split where it turns by more, so the
// cells beside the rim keep their corner angles.
TEST(GeneralLayout, AHoleRimIsSplitWhereItTurns) {
  TriMesh m = extruded(squareWithRoundHole(0.4), 0.3);
  GeneralLayoutOptions split;
  split.max_piece_turn = 45;
  auto curves = generalLayout(m, DecomposeOptions{}, split);
  ASSERT_TRUE(curves) << curves.error;
  std::vector<double> at;  // the nodes on the top rim of the hole, by angle round it
  for (const SurfacePoint& p : curves.value.nodes) {
    const Vec3 x = position(m, p);
    if (std::abs(x[2] - 0.3) < 1e-9 && std::abs(std::hypot(x[0], x[1]) - 0.4) < 1e-6) at.push_back(std::atan2(x[1], x[0]));
  }
  ASSERT_GE(at.size(), 8u);
  std::sort(at.begin(), at.end());
  double gap = at.front() + 2 * M_PI - at.back();
  for (size_t i = 1; i < at.size(); ++i) gap = std::max(gap, at[i] - at[i - 1]);
  EXPECT_LT(gap, (45 + 1e-6) * M_PI / 180);
  // Carried onto a copy of itself by the transport, the layout still embeds: an arc within one
  // face beside its node (a spoke to a centre on the hole's wall) is joined to the node straight,
  // not by a piece a hair long along the node's edge, which the cut cannot insert.
  auto src = prepareTransport(m, curves.value, DecomposeOptions{});
  ASSERT_TRUE(src) << src.error;
  TriMesh copy = m;
  auto carried = transportLayout(*src.value, copy);
  ASSERT_TRUE(carried) << carried.error;
  auto embedded = embedLayout(copy, carried.value);
  EXPECT_TRUE(embedded) << embedded.error;
}

// A flat face opened into a disk along shortest edge paths: on a jittered triangulation the
// paths zig-zag, but the layout arcs drawn along them are straight between their nodes (as
// every chord and spoke of a flat face is), so no patch side has a kink.
TEST(GeneralLayout, ArcsOfAFlatFaceAreStraight) {
  TriMesh flat = squareWithRoundHole(0.4, 32, 6);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-0.25, 0.25);
  for (auto v : flat.vertices()) {  // interior vertices moved by up to a quarter of the spacing
    if (flat.is_boundary(v)) continue;
    double spacing = INFINITY;
    for (auto h : flat.voh_range(v)) spacing = std::min(spacing, flat.calc_edge_length(h));
    flat.set_point(v, flat.point(v) + Vec3(U(rng), U(rng), 0) * spacing);
  }
  TriMesh m = extruded(flat, 0.3);
  auto curves = generalLayout(m, DecomposeOptions{});
  ASSERT_TRUE(curves) << curves.error;
  size_t inner = 0;
  for (const CurveArc& a : curves.value.arcs) {
    const std::vector<Vec3> x = positions(m, a.curve);
    bool top = true, on_loops = true;
    for (const Vec3& p : x) {
      top = top && std::abs(p[2] - 0.3) < 1e-9;
      const bool on_hole = std::abs(std::hypot(p[0], p[1]) - 0.4) < 1e-6;
      const bool on_square = std::abs(std::max(std::abs(p[0]), std::abs(p[1])) - 1) < 1e-9;
      on_loops = on_loops && (on_hole || on_square);
    }
    if (!top || on_loops) continue;
    ++inner;
    const Vec3 d = (x.back() - x.front()).normalized();
    for (const Vec3& p : x) {
      const Vec3 r = p - x.front();
      EXPECT_LT((r - d * (r | d)).norm(), 1e-9) << "arc " << a.from << "-" << a.to << " bends";
    }
  }
  EXPECT_GT(inner, 8u);
}

// The partition's cells are scored by their patches' corners too; a cell whose patches cannot
// be made (score -1) loses to any number of poor ones (a regular square: the quad cell against
// its two triangles).
TEST(GeneralLayout, ACellWithoutPatchesLosesToPoorCells) {
  const int n = 4;
  auto corner = [](int i) { return Eigen::Vector2d(std::cos(M_PI / 2 * i), std::sin(M_PI / 2 * i)); };
  general::CornerAngle angle = [&](int at, int next, int prev) {
    const Eigen::Vector2d a = corner(next) - corner(at), b = corner(prev) - corner(at);
    const double t = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
    return t < 0 ? t + 2 * M_PI : t;
  };
  EXPECT_EQ(general::chooseTriangulation(n, angle).cells.size(), 1u);  // the square itself
  general::PatchScore no_quads = [](const std::vector<int>& cell) { return cell.size() == 4 ? -1.0 : 0.1; };
  const general::Triangulation t = general::chooseTriangulation(n, angle, no_quads);
  ASSERT_FALSE(t.hub);
  ASSERT_EQ(t.cells.size(), 2u);
  for (const auto& c : t.cells) EXPECT_EQ(c.size(), 3u);
}

TEST(GeneralLayout, PlateWithThreeHoles) {
  expectMeshes(extruded(plateWithSquareHoles(16, {{{3, 3, 3}}, {{10, 3, 3}}, {{6, 10, 4}}}), 0.25), "plate3", 0.08, 0.0, true);
}

TEST(GeneralLayout, SixLoopFlatPlate) { expectMeshes(extruded(test::makeFlatPlateSixLoops(20), 0.2), "plate6", 0.08, 0.0, true); }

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
  r.candidates = false;  // the rule: templates where they apply
  FamilyLayout f = layoutReference(m, r, "disk");
  EXPECT_EQ(f.construction, "templates");
  EXPECT_TRUE(f.record.general_regions.empty());
  // Scored (family/candidate_layouts.h): both meshed, the better trial mesh kept and recorded.
  r.candidates = true;
  FamilyLayout s = layoutReference(m, r, "disk");
  ASSERT_EQ(s.candidates.size(), 1u);
  const RegionCandidates& c = s.candidates[0];
  EXPECT_EQ(c.region, "mesh");
  ASSERT_EQ(c.candidates.size(), 2u);
  ASSERT_TRUE(c.candidates[0].ok() && c.candidates[1].ok()) << c.candidates[0].failure << c.candidates[1].failure;
  EXPECT_EQ(c.chosen, betterTrial(c.candidates[1], c.candidates[0]) ? "general" : "templates");
  EXPECT_EQ(s.construction, c.chosen);
  EXPECT_EQ(s.record.general_regions.empty(), c.chosen == "templates");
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
