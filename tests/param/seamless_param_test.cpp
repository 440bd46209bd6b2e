// The seamless parameterization (builder/param/global): the cut through the cones, the
// constrained solve, the integer translations read off a known map. Shapes: a flat square
// (the map is the scaled identity), a box with its 8 corner cones (a developable surface with a
// parallel field: the map is the box's unfolding exactly), a torus (seamless without cones),
// and refusals of inputs no quad layout gives.
#include <gtest/gtest.h>

#include <cmath>

#include "field/cross_field.h"
#include "mesh/sharp_features.h"
#include "param/global/chart_translations.h"
#include "param/global/cut_graph.h"
#include "param/global/seamless_param.h"
#include "support/reference_charts.h"
#include "support/shapes.h"

namespace isoquad {
namespace {

// Unit square in z = 0, n x n cells split along one diagonal.
TriMesh makeSquare(int n) {
  TriMesh m;
  std::vector<TriMesh::VertexHandle> v;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) v.push_back(m.add_vertex(Vec3(double(i) / n, double(j) / n, 0)));
  auto at = [&](int i, int j) { return v[size_t(j * (n + 1) + i)]; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return m;
}

double maxDistance(const std::vector<UV>& a, const std::vector<UV>& b) {
  double d = 0;
  for (size_t i = 0; i < a.size(); ++i) d = std::max(d, std::hypot(a[i][0] - b[i][0], a[i][1] - b[i][1]));
  return d;
}

bool isInteger(double x) { return std::abs(x - std::round(x)) < 1e-9; }

// Fixes both coordinates of `vertex`'s first wedge at the reference's point.
void fixAt(const TriMesh& m, const CutGraph& cut, const std::vector<UV>& ref, int vertex, SeamlessInput& in) {
  for (auto h : m.voh_range(TriMesh::VertexHandle(vertex))) {
    if (m.is_boundary(h)) continue;
    const UV x = ref[size_t(cut.corner_wedge[size_t(h.idx())])];
    in.fixed.push_back({vertex, m.face_handle(h).idx(), 0, x[0]});
    in.fixed.push_back({vertex, m.face_handle(h).idx(), 1, x[1]});
    return;
  }
}

struct Solved {
  CutGraph cut;
  ChartTranslations ref;
  SeamlessInput input;
  Result<SeamlessParam> param;
};

// Field, cut, the reference's translations, and the solve.
Solved solveAgainst(const TriMesh& m, const CrossFieldInput& fin, const std::vector<UV>& charts, double scale,
                    bool features_as_iso) {
  Solved s;
  auto field = computeCrossField(m, fin);
  EXPECT_TRUE(field) << field.error;
  auto cut = cutThroughCones(m, field.value);
  EXPECT_TRUE(cut) << cut.error;
  s.cut = std::move(cut.value);
  auto ref = translationsFromCharts(m, s.cut, charts);
  EXPECT_TRUE(ref) << ref.error;
  s.ref = std::move(ref.value);
  auto t = integerTranslations(s.ref);
  EXPECT_TRUE(t) << t.error;
  s.input.scale = scale;
  s.input.translation = t.value;
  if (features_as_iso) s.input.iso_edge = fin.feature_edge;
  s.param = solveSeamless(m, s.cut, s.input);
  return s;
}

TEST(CutGraph, BoxCutJoinsItsEightCornerCones) {
  TriMesh m = test::makeCube(4);
  std::vector<PrescribedSingularity> cones;
  for (int v : test::cubeCorners(m)) cones.push_back({v, 1});
  auto field = computeCrossField(m, {{}, cones, {}});
  ASSERT_TRUE(field) << field.error;
  auto cut = cutThroughCones(m, field.value);
  ASSERT_TRUE(cut) << cut.error;
  EXPECT_EQ(cut.value.cones.size(), 8u);
  EXPECT_EQ(cut.value.genus, 0);
  // A tree through the cones: every leaf is a cone, and the cut has no cycle (E = V - 1).
  size_t edges = 0;
  std::vector<int> degree(m.n_vertices(), 0);
  for (auto e : m.edges())
    if (cut.value.cut[size_t(e.idx())]) {
      ++edges;
      for (int k = 0; k < 2; ++k) ++degree[size_t((k ? m.to_vertex_handle(m.halfedge_handle(e, 0)) : m.from_vertex_handle(m.halfedge_handle(e, 0))).idx())];
    }
  size_t on_cut = 0;
  for (auto v : m.vertices()) {
    on_cut += degree[size_t(v.idx())] > 0;
    if (degree[size_t(v.idx())] == 1) {
      EXPECT_TRUE(std::binary_search(cut.value.cones.begin(), cut.value.cones.end(), v.idx())) << v.idx();
    }
  }
  EXPECT_EQ(edges + 1, on_cut);
  for (int c : cut.value.cones) EXPECT_GT(degree[size_t(c)], 0) << c;
  // The cut mesh has one wedge per cut-edge side round each cut vertex: 2E wedges on the cut.
  EXPECT_EQ(cut.value.wedge_vertex.size(), m.n_vertices() - on_cut + 2 * edges);
}

TEST(CutGraph, TorusCutIsTwoLoops) {
  TriMesh m = test::makeTorus(24, 12);
  auto field = computeCrossField(m, {});
  ASSERT_TRUE(field) << field.error;
  auto cut = cutThroughCones(m, field.value);
  ASSERT_TRUE(cut) << cut.error;
  EXPECT_TRUE(cut.value.cones.empty());
  EXPECT_EQ(cut.value.genus, 1);
  // Cut to a disk: chi(cut mesh) = W - (E + E_cut) + F = 1.
  size_t cut_edges = 0;
  for (char c : cut.value.cut) cut_edges += c;
  EXPECT_EQ(long(cut.value.wedge_vertex.size()) - long(m.n_edges() + cut_edges) + long(m.n_faces()), 1);
  EXPECT_GE(cut.value.arcs.size(), 2u);
  EXPECT_LE(cut.value.arcs.size(), 3u);
  for (const CutArc& a : cut.value.arcs) EXPECT_EQ(a.k, 0);  // no cone: the field closes up round the handles
}

TEST(Seamless, FlatSquareIsTheScaledIdentity) {
  TriMesh m = makeSquare(6);
  const double s = 3;  // three quads along a side of six mesh cells
  auto field = computeCrossField(m, {});
  ASSERT_TRUE(field) << field.error;
  auto cut = cutThroughCones(m, field.value);
  ASSERT_TRUE(cut) << cut.error;
  EXPECT_TRUE(cut.value.arcs.empty());
  EXPECT_EQ(cut.value.cones.size(), 4u);  // the boundary corners
  auto ref = translationsFromCharts(m, cut.value, test::cornerCharts(m, [&](auto, const std::vector<Vec3>& p, int i) {
                                      return UV{s * p[size_t(i)][0], s * p[size_t(i)][1]};
                                    }));
  ASSERT_TRUE(ref) << ref.error;
  SeamlessInput in;
  in.scale = s;
  fixAt(m, cut.value, ref.value.wedge_uv, 0, in);                            // corner (0, 0)
  fixAt(m, cut.value, ref.value.wedge_uv, int(m.n_vertices()) - 1, in);      // corner (1, 1)
  auto p = solveSeamless(m, cut.value, in);
  ASSERT_TRUE(p) << p.error;
  EXPECT_LT(maxDistance(p.value.uv, ref.value.wedge_uv), 1e-9);
  EXPECT_LT(p.value.report.energy, 1e-18);
  EXPECT_EQ(p.value.report.flipped.front(), 0u);
  EXPECT_EQ(p.value.report.iso_edges, 24u);
  EXPECT_EQ(p.value.report.pinned, 0);
  for (const UV& c : p.value.cone_uv) EXPECT_TRUE(isInteger(c[0]) && isInteger(c[1])) << c[0] << ", " << c[1];
}

TEST(Seamless, SquareWithAFreeSideRefusesItsCorner) {
  TriMesh m = makeSquare(4);
  auto field = computeCrossField(m, {});
  ASSERT_TRUE(field) << field.error;
  auto cut = cutThroughCones(m, field.value);
  ASSERT_TRUE(cut) << cut.error;
  SeamlessInput in;
  in.scale = 2;
  in.fixed = {{0, 0, 0, 0.0}, {0, 0, 1, 0.0}};  // one corner only: the opposite sides' iso-values are free
  auto p = solveSeamless(m, cut.value, in);
  ASSERT_FALSE(p);
  EXPECT_NE(p.error.find("is not fixed"), std::string::npos) << p.error;
  // A reference map of the wrong size is refused before anything else.
  in.reference.assign(1, UV{0, 0});
  const std::string error = solveSeamless(m, cut.value, in).error;
  EXPECT_NE(error.find("reference map has 1 points"), std::string::npos) << error;
}

// The angle between each face's d1 and the gradient of u in map `uv` (radians, -45..45 deg).
std::vector<double> fieldToMapAngles(const TriMesh& m, const CutGraph& cut, const std::vector<UV>& uv) {
  std::vector<double> out;
  for (auto f : m.faces()) {
    auto h = m.halfedge_handle(f);
    const Vec3 p0 = m.point(m.from_vertex_handle(h)), p1 = m.point(m.to_vertex_handle(h));
    const Vec3 p2 = m.point(m.to_vertex_handle(m.next_halfedge_handle(h)));
    const UV a = uv[size_t(cut.corner_wedge[size_t(h.idx())])];
    const UV b = uv[size_t(cut.corner_wedge[size_t(m.next_halfedge_handle(h).idx())])];
    const UV c = uv[size_t(cut.corner_wedge[size_t(m.prev_halfedge_handle(h).idx())])];
    const Vec3 d1 = cut.d1[size_t(f.idx())], d2 = cut.d2[size_t(f.idx())];
    const double x1 = (p1 - p0) | d1, y1 = (p1 - p0) | d2, x2 = (p2 - p0) | d1, y2 = (p2 - p0) | d2;
    const double det = x1 * y2 - x2 * y1, du1 = b[0] - a[0], du2 = c[0] - a[0];
    out.push_back(std::atan2((-x2 * du1 + x1 * du2) / det, (y2 * du1 - y1 * du2) / det));
  }
  return out;
}

void expectBoxMap(const TriMesh& m, const Solved& s) {
  ASSERT_TRUE(s.param) << s.param.error;
  const SeamlessParam& p = s.param.value;
  EXPECT_EQ(s.ref.misaligned_faces, 0u);
  EXPECT_LT(p.report.max_transition_residual, 1e-9);
  EXPECT_EQ(maxTransitionResidual(m, s.cut, s.input.translation, s.ref.wedge_uv) < 1e-9, true);
  EXPECT_LT(maxDistance(p.uv, s.ref.wedge_uv), 1e-8);  // the unfolding is the unique minimiser
  // The field is parallel (flat sides), at one angle b to the unfolding's grid on every face:
  // the energy is that of the constant misfit, area 6 times s^2 |I - Rot(b)|^2 = 4 s^2 (1 - cos b).
  const std::vector<double> b = fieldToMapAngles(m, s.cut, p.uv);
  for (double x : b) EXPECT_NEAR(x, b[0], 1e-9);
  EXPECT_NEAR(p.report.energy, 6 * 4 * s.input.scale * s.input.scale * (1 - std::cos(b[0])), 1e-9);
  EXPECT_EQ(p.report.flipped.front(), 0u);
  ASSERT_EQ(p.cone_uv.size(), 8u);
  for (const UV& c : p.cone_uv) EXPECT_TRUE(isInteger(c[0]) && isInteger(c[1])) << c[0] << ", " << c[1];
  // Iso-lines along the box's edges: each edge's vertices share an integer coordinate.
  for (auto h : m.halfedges()) {
    if (m.is_boundary(h)) continue;
    const Vec3 a = m.point(m.from_vertex_handle(h)), b = m.point(m.to_vertex_handle(h));
    int on = 0;  // coordinates at 0 or 1 shared by both ends: two on a box edge
    for (int c = 0; c < 3; ++c) on += (a[c] == 0 || a[c] == 1) && a[c] == b[c];
    if (on < 2) continue;
    const UV x = p.uv[size_t(s.cut.corner_wedge[size_t(h.idx())])];
    const UV y = p.uv[size_t(s.cut.corner_wedge[size_t(m.next_halfedge_handle(h).idx())])];
    const bool along_u = std::abs(x[1] - y[1]) < 1e-9 && isInteger(x[1]);
    const bool along_v = std::abs(x[0] - y[0]) < 1e-9 && isInteger(x[0]);
    EXPECT_TRUE(along_u || along_v) << "edge " << m.edge_handle(h).idx();
  }
}

TEST(Seamless, BoxWithCornerConesIsItsUnfolding) {
  TriMesh m = test::makeCube(4);
  std::vector<PrescribedSingularity> cones;
  for (int v : test::cubeCorners(m)) cones.push_back({v, 1});
  const Solved s = solveAgainst(m, {{}, cones, {}}, test::boxCharts(m, 2), 2, false);
  expectBoxMap(m, s);
  EXPECT_GT(s.cut.arcs.size(), 0u);
  EXPECT_EQ(s.param.value.report.pinned, 0);  // the arcs' turns fix the translation
}

TEST(Seamless, BoxWithFeatureEdgesKeepsThemIsoLines) {
  TriMesh m = test::makeCube(4);
  detectSharpFeatures(m);
  const std::vector<char> features = sharpFeatureEdges(m);
  const Solved s = solveAgainst(m, {features, {}, {}}, test::boxCharts(m, 3), 3, true);
  expectBoxMap(m, s);
  EXPECT_LT(s.param.value.report.energy, 1e-14);  // the features align the field with the grid
  EXPECT_EQ(s.param.value.report.iso_edges, 12u * 4u);
  EXPECT_EQ(s.param.value.report.iso_edges_skipped, 0u);
  EXPECT_LT(s.param.value.report.max_iso_residual, 1e-12);
}

TEST(Seamless, TorusIsSeamlessWithoutCones) {
  TriMesh m = test::makeTorus(32, 16);
  const Solved s = solveAgainst(m, {}, test::torusCharts(m, 12, 4), 2, false);
  ASSERT_TRUE(s.param) << s.param.error;
  const SeamlessParam& p = s.param.value;
  EXPECT_TRUE(p.cone_uv.empty());
  EXPECT_EQ(s.ref.misaligned_faces, 0u);
  EXPECT_LT(p.report.max_transition_residual, 1e-9);
  EXPECT_EQ(p.report.folds, 0u);
  EXPECT_EQ(p.report.pinned, 2);  // no arc turns: the map's translation is pinned
  // The translations are the reference's periods: each arc shifts by a whole turn of one angle.
  for (const auto& t : s.input.translation)
    EXPECT_TRUE((std::abs(t[0]) % 12 == 0 || std::abs(t[0]) % 4 == 0) && (std::abs(t[1]) % 12 == 0 || std::abs(t[1]) % 4 == 0));
}

TEST(Seamless, RefusesTranslationsThatPutAConeOffTheGrid) {
  TriMesh m = test::makeCube(3);
  std::vector<PrescribedSingularity> cones;
  for (int v : test::cubeCorners(m)) cones.push_back({v, 1});
  Solved s = solveAgainst(m, {{}, cones, {}}, test::boxCharts(m, 2), 2, false);
  ASSERT_TRUE(s.param) << s.param.error;
  // A cone at a cut leaf is the fixed point of its arc's turn: shifting that arc by one unit
  // moves it by half a unit in u and v.
  size_t leaf = s.cut.arcs.size();
  for (size_t a = 0; a < s.cut.arcs.size() && leaf == s.cut.arcs.size(); ++a)
    for (int c : s.cut.cones) {
      int arcs_at_c = 0;
      for (const CutArc& b : s.cut.arcs) arcs_at_c += (b.start == c) + (b.end == c);
      if (arcs_at_c == 1 && (s.cut.arcs[a].start == c || s.cut.arcs[a].end == c)) leaf = a;
    }
  ASSERT_LT(leaf, s.cut.arcs.size());
  SeamlessInput in = s.input;
  in.translation[leaf][0] += 1;
  auto p = solveSeamless(m, s.cut, in);
  ASSERT_FALSE(p);
  EXPECT_NE(p.error.find("not an integer"), std::string::npos) << p.error;
}

TEST(Seamless, RefusesInconsistentInput) {
  TriMesh m = test::makeCube(3);
  std::vector<PrescribedSingularity> cones;
  for (int v : test::cubeCorners(m)) cones.push_back({v, 1});
  Solved s = solveAgainst(m, {{}, cones, {}}, test::boxCharts(m, 2), 2, false);
  ASSERT_TRUE(s.param) << s.param.error;
  SeamlessInput in = s.input;
  in.translation.pop_back();
  auto p = solveSeamless(m, s.cut, in);
  ASSERT_FALSE(p);
  EXPECT_NE(p.error.find("translations for"), std::string::npos) << p.error;
  in = s.input;
  in.scale = 0;
  EXPECT_FALSE(solveSeamless(m, s.cut, in));
  // A cone's point is fixed by the translations; fixing it elsewhere contradicts them.
  in = s.input;
  const int cone = s.cut.cones[0];
  fixAt(m, s.cut, s.ref.wedge_uv, cone, in);
  in.fixed.back().value += 1;
  p = solveSeamless(m, s.cut, in);
  ASSERT_FALSE(p);
  EXPECT_NE(p.error.find("contradicts"), std::string::npos) << p.error;
  EXPECT_NE(p.error.find("vertex " + std::to_string(cone)), std::string::npos) << p.error;
  in = s.input;
  in.fixed = {{cone, 0, 0, 0.0}};
  for (auto f : m.faces()) {
    bool corner_of_face = false;
    for (auto v : m.fv_range(f)) corner_of_face |= v.idx() == cone;
    if (!corner_of_face) {
      in.fixed[0].face = f.idx();
      break;
    }
  }
  p = solveSeamless(m, s.cut, in);
  ASSERT_FALSE(p);
  EXPECT_NE(p.error.find("not a corner"), std::string::npos) << p.error;
  // A cut graph of another mesh; a field of another mesh.
  EXPECT_FALSE(solveSeamless(test::makeCube(2), s.cut, s.input));
  auto other = computeCrossField(test::makeTorus(8, 6), {});
  ASSERT_TRUE(other) << other.error;
  auto cut = cutThroughCones(m, other.value);
  ASSERT_FALSE(cut);
  EXPECT_NE(cut.error.find("directions"), std::string::npos) << cut.error;
}

TEST(Seamless, PentagonConeSitsAtTheOriginOfFiveSquares) {
  // Five quad patches round the valence-5 centre: in the cut's chart, N x N squares turned by
  // quarter turns about the cone, each side the iso-line at distance N. The cut's one arc
  // turns by the cone's quarter, so translation 0 puts the cone at (0, 0).
  const int n_quads = 3;
  TriMesh m = test::makePentagon(6);
  auto field = computeCrossField(m, {{}, {{0, -1}}, {}});
  ASSERT_TRUE(field) << field.error;
  auto cut = cutThroughCones(m, field.value);
  ASSERT_TRUE(cut) << cut.error;
  EXPECT_EQ(cut.value.cones.size(), 6u);  // the centre and the five corners
  ASSERT_EQ(cut.value.arcs.size(), 1u);
  EXPECT_NE(cut.value.arcs[0].k, 0);
  SeamlessInput in;
  in.scale = n_quads / std::cos(M_PI / 5);  // the inradius is cos 36deg
  in.translation = {{0, 0}};
  for (auto e : m.edges()) {
    if (!m.is_boundary(e)) continue;
    auto h = m.halfedge_handle(e, 0);
    if (m.is_boundary(h)) h = m.opposite_halfedge_handle(h);
    const size_t f = size_t(m.face_handle(h).idx());
    const Vec3 mid = (m.point(m.from_vertex_handle(h)) + m.point(m.to_vertex_handle(h))) / 2;
    const Vec3 along = m.point(m.to_vertex_handle(h)) - m.point(m.from_vertex_handle(h));
    const int c = std::abs(along | cut.value.d1[f]) > std::abs(along | cut.value.d2[f]) ? 1 : 0;
    const double side = (mid | (c ? cut.value.d2[f] : cut.value.d1[f])) > 0 ? 1 : -1;
    for (auto v : {m.from_vertex_handle(h), m.to_vertex_handle(h)}) in.fixed.push_back({v.idx(), int(f), c, side * n_quads});
  }
  auto p = solveSeamless(m, cut.value, in);
  ASSERT_TRUE(p) << p.error;
  const SeamlessParam& r = p.value;
  EXPECT_LT(r.report.max_transition_residual, 1e-9);
  EXPECT_LT(r.report.max_iso_residual, 1e-12);
  EXPECT_EQ(r.report.folds, 0u);
  ASSERT_EQ(r.cone_uv.size(), 6u);
  EXPECT_EQ(cut.value.cones[0], 0);
  EXPECT_NEAR(r.cone_uv[0][0], 0, 1e-9);
  EXPECT_NEAR(r.cone_uv[0][1], 0, 1e-9);
  for (size_t i = 1; i < 6; ++i) {  // corners at (+-N, +-N)
    EXPECT_NEAR(std::abs(r.cone_uv[i][0]), n_quads, 1e-9);
    EXPECT_NEAR(std::abs(r.cone_uv[i][1]), n_quads, 1e-9);
  }
}

TEST(Seamless, CylinderCutJoinsItsTwoBoundaryLoops) {
  // Two boundary loops: the cut is one arc between them; across it the map shifts by the
  // circumference, an integer number of quads.
  TriMesh m = test::makeCylinder(24, 8);
  auto field = computeCrossField(m, {});
  ASSERT_TRUE(field) << field.error;
  auto cut = cutThroughCones(m, field.value);
  ASSERT_TRUE(cut) << cut.error;
  EXPECT_EQ(cut.value.boundary_loops, 2);
  ASSERT_EQ(cut.value.arcs.size(), 1u);
  EXPECT_EQ(cut.value.arcs[0].k, 0);
  size_t cut_edges = 0;
  for (char c : cut.value.cut) cut_edges += c;
  EXPECT_EQ(long(cut.value.wedge_vertex.size()) - long(m.n_edges() + cut_edges) + long(m.n_faces()), 1);
  const int around = 12, high = 4;  // quads round and along (height 2)
  auto ref = translationsFromCharts(m, cut.value, test::cornerCharts(m, [&](auto, const std::vector<Vec3>& p, int i) {
                                      double a = std::atan2(p[size_t(i)][1], p[size_t(i)][0]);
                                      const double a0 = std::atan2(p[0][1], p[0][0]);
                                      a -= 2 * M_PI * std::round((a - a0) / (2 * M_PI));
                                      return UV{around * a / (2 * M_PI), high * p[size_t(i)][2] / 2};
                                    }));
  ASSERT_TRUE(ref) << ref.error;
  auto t = integerTranslations(ref.value);
  ASSERT_TRUE(t) << t.error;
  EXPECT_EQ(std::abs(t.value[0][0]) + std::abs(t.value[0][1]), around);
  SeamlessInput in;
  in.scale = around / (2 * M_PI);  // square quads round the unit radius
  in.translation = t.value;
  // The rims are iso-lines (boundary): pin one point of the bottom rim (the gauge) and the
  // constant coordinate of one point of the top rim (its iso-value).
  fixAt(m, cut.value, ref.value.wedge_uv, 0, in);
  for (auto h : m.halfedges()) {
    if (!m.is_boundary(m.opposite_halfedge_handle(h)) || m.point(m.from_vertex_handle(h))[2] < 1) continue;
    const size_t f = size_t(m.face_handle(h).idx());
    const Vec3 along = m.point(m.to_vertex_handle(h)) - m.point(m.from_vertex_handle(h));
    const int c = std::abs(along | cut.value.d1[f]) > std::abs(along | cut.value.d2[f]) ? 1 : 0;
    const UV x = ref.value.wedge_uv[size_t(cut.value.corner_wedge[size_t(h.idx())])];
    in.fixed.push_back({m.from_vertex_handle(h).idx(), int(f), c, x[size_t(c)]});
    break;
  }
  auto p = solveSeamless(m, cut.value, in);
  ASSERT_TRUE(p) << p.error;
  EXPECT_LT(p.value.report.max_transition_residual, 1e-9);
  EXPECT_EQ(p.value.report.folds, 0u);
  // Every column of the mesh is alike: the minimiser is the reference (0.5 units a segment
  // round, 2 units per unit of height).
  EXPECT_LT(maxDistance(p.value.uv, ref.value.wedge_uv), 1e-9);
}

TEST(ChartTranslations, RefusesReferencesThatAreNotSeamlessOrNotIntegral) {
  TriMesh m = test::makeCube(3);
  std::vector<PrescribedSingularity> cones;
  for (int v : test::cubeCorners(m)) cones.push_back({v, 1});
  auto field = computeCrossField(m, {{}, cones, {}});
  ASSERT_TRUE(field) << field.error;
  auto cut = cutThroughCones(m, field.value);
  ASSERT_TRUE(cut) << cut.error;
  // Sides 2.5 quads long: the cones' translations are half-integers.
  auto half = translationsFromCharts(m, cut.value, test::boxCharts(m, 2.5));
  ASSERT_TRUE(half) << half.error;
  auto t = integerTranslations(half.value);
  ASSERT_FALSE(t);
  EXPECT_NE(t.error.find("not an integer"), std::string::npos) << t.error;
  // One face's chart shifted by a third of a unit: where it meets its neighbours, the charts
  // differ by more than a quarter turn and a translation.
  auto charts = test::boxCharts(m, 2);
  for (auto h : m.fh_range(OpenMesh::FaceHandle(5))) charts[size_t(h.idx())][0] += (h == m.halfedge_handle(OpenMesh::FaceHandle(5))) ? 1.0 / 3 : 0;
  auto bad = translationsFromCharts(m, cut.value, charts);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error.find("chart translations:"), std::string::npos) << bad.error;
  EXPECT_FALSE(translationsFromCharts(m, cut.value, {}));
}

// The square of FlatSquareIsTheScaledIdentity (8 x 8 cells, 8 quads a side) with its centre
// vertex pinned `pull` units off where the field puts it: the pinned point drags its fan over.
// A fold-free map of the n x n square whose centre is moved by `pull` along u:
// u' = u + pull * tent(x) * tent(y) on the reference map `dev` (x, y the vertex's position, the
// tents 0 on the sides and 1 at the centre). Every triangle of makeSquare has an x leg and a y
// leg, one of them along u, on which du' >= 1 - pull / (n / 2) > 0.
std::vector<UV> pulledReference(const TriMesh& m, const CutGraph& cut, const std::vector<UV>& dev, double pull) {
  std::vector<UV> out = dev;
  auto tent = [](double x) { return 1 - std::abs(2 * x - 1); };
  for (size_t w = 0; w < out.size(); ++w) {
    const Vec3 p = m.point(TriMesh::VertexHandle(cut.wedge_vertex[w]));
    out[w][0] += pull * tent(p[0]) * tent(p[1]);
  }
  return out;
}

Result<SeamlessParam> pulledSquare(double pull, const SeamlessOptions& o, bool with_reference = false) {
  const int n = 8;
  TriMesh m = makeSquare(n);
  auto field = computeCrossField(m, {});
  EXPECT_TRUE(field) << field.error;
  auto cut = cutThroughCones(m, field.value);
  EXPECT_TRUE(cut) << cut.error;
  auto ref = translationsFromCharts(m, cut.value, test::cornerCharts(m, [&](auto, const std::vector<Vec3>& p, int i) {
                                      return UV{n * p[size_t(i)][0], n * p[size_t(i)][1]};
                                    }));
  EXPECT_TRUE(ref) << ref.error;
  SeamlessInput in;
  in.scale = n;
  const int centre = (n / 2) * (n + 1) + n / 2;
  for (int v : {0, int(m.n_vertices()) - 1, centre}) fixAt(m, cut.value, ref.value.wedge_uv, v, in);
  in.fixed[4].value += pull;
  if (with_reference) in.reference = pulledReference(m, cut.value, ref.value.wedge_uv, pull);
  return solveSeamless(m, cut.value, in, o);
}

TEST(Seamless, FoldsAreRemovedByReweighting) {
  auto p = pulledSquare(3, {});
  ASSERT_TRUE(p) << p.error;
  const SeamlessReport& r = p.value.report;
  EXPECT_GT(r.flipped.front(), 0u);  // the plain least-squares map folds
  EXPECT_GT(r.rounds, 0);
  EXPECT_EQ(r.folds, 0u);
  EXPECT_EQ(r.flipped.back(), 0u);
  SeamlessOptions none;
  none.max_reweight_rounds = 0;
  auto q = pulledSquare(3, none);
  ASSERT_TRUE(q) << q.error;
  EXPECT_EQ(q.value.report.folds, r.flipped.front());
}

TEST(Seamless, FoldsLeftAreReported) {
  // Pulled by 3.5 of its 4 units to the side, the fan folds whatever the weights.
  auto p = pulledSquare(3.5, {});
  ASSERT_TRUE(p) << p.error;
  const SeamlessReport& r = p.value.report;
  EXPECT_GT(r.folds, 0u);
  EXPECT_EQ(r.rounds, SeamlessOptions().max_reweight_rounds);
  EXPECT_EQ(r.folds, r.flipped[size_t(r.kept_round)]);
  for (size_t k : r.flipped) EXPECT_GE(k, r.folds);  // the best solve is kept
}

TEST(Seamless, FoldsReweightingLeavesArePinnedToTheReference) {
  // The same pull with a fold-free reference that keeps the constraints: what reweighting
  // cannot remove, pinning the coordinates round the folds to the reference does, locally.
  auto p = pulledSquare(3.5, {}, true);
  ASSERT_TRUE(p) << p.error;
  const SeamlessReport& r = p.value.report;
  EXPECT_GT(r.flipped.front(), 0u);
  EXPECT_GE(r.pin_rounds, 1);
  EXPECT_EQ(r.folds, 0u);
  EXPECT_EQ(r.flipped.back(), 0u);
  EXPECT_GT(r.pinned_coordinates, 0u);
  EXPECT_LT(r.pinned_coordinates, p.value.uv.size());  // fewer than half of the 2 per wedge
}

}  // namespace
}  // namespace isoquad
