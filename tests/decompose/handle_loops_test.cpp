// Handle loops on generated shapes of genus 1-3, with and without boundary: g disjoint,
// non-contractible (checked by CGAL's homotopy test), cutting to genus 0 with 2g+b
// boundaries; handle/tunnel classes; replay on a perturbed copy.
#include <gtest/gtest.h>

#include <CGAL/Curves_on_surface_topology.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Path_on_surface.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "decompose/handles/handle_loops.h"
#include "decompose/handles/homology.h"
#include "mesh/topology.h"
#include "support/shapes.h"
#include "support/shapes_genus.h"

namespace isoquad {
namespace {

using SM = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

SM toCgal(const TriMesh& m) {
  SM sm;
  for (auto v : m.vertices()) sm.add_vertex({m.point(v)[0], m.point(v)[1], m.point(v)[2]});
  for (auto f : m.faces()) {
    std::vector<SM::Vertex_index> c;
    for (auto v : m.fv_range(f)) c.push_back(SM::Vertex_index(v.idx()));
    sm.add_face(c);
  }
  return sm;
}

// CGAL's homotopy test, independent of the tree–cotree code under test.
bool contractible(const SM& sm, const std::vector<int>& loop) {
  CGAL::Surface_mesh_topology::Path_on_surface<SM> path(sm);
  for (size_t i = 0; i < loop.size(); ++i) {
    auto [h, found] = CGAL::halfedge(SM::Vertex_index(loop[i]), SM::Vertex_index(loop[(i + 1) % loop.size()]), sm);
    EXPECT_TRUE(found);
    path.push_back(h);
  }
  EXPECT_TRUE(path.is_closed());
  CGAL::Surface_mesh_topology::Curves_on_surface_topology<SM> topo(sm);
  return topo.is_contractible(path);
}

// The properties every result must have, whatever loops the greedy chose.
void expectValidHandleLoops(const TriMesh& m, const HandleLoops& r, long g, size_t b) {
  ASSERT_EQ(r.loops.size(), size_t(g));
  SM sm = toCgal(m);
  std::set<int> used;
  for (size_t i = 0; i < r.loops.size(); ++i) {
    const auto& l = r.loops[i].vertices;
    for (int v : l) EXPECT_TRUE(used.insert(v).second) << "loop " << i << " meets an earlier loop at vertex " << v;
    for (int v : l) EXPECT_FALSE(m.is_boundary(OpenMesh::VertexHandle(v))) << "loop " << i << " touches the boundary";
    EXPECT_TRUE(separates(m, l).ok() && !separates(m, l).value) << "loop " << i;
    EXPECT_FALSE(contractible(sm, l)) << "loop " << i;
    EXPECT_EQ(r.loops[i].curve.points.size(), l.size());
    EXPECT_GT(r.loops[i].length, 0);
  }
  Topology t = computeTopology(r.cut);
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.genus, 0);
  EXPECT_EQ(t.boundaries.size(), 2 * size_t(g) + b);
  ASSERT_EQ(r.cut_to_input.size(), r.cut.n_vertices());
  for (auto v : r.cut.vertices())
    EXPECT_EQ(r.cut.point(v), m.point(OpenMesh::VertexHandle(r.cut_to_input[v.idx()])));
}

TEST(HandleLoops, TorusMeridianIsAHandle) {
  TriMesh m = test::makeTorus(24, 12);
  auto r = handleLoops(m);
  ASSERT_TRUE(r.ok()) << r.error;
  expectValidHandleLoops(m, r.value, 1, 0);
  // The meridian (tube circle, 2 pi 0.35 = 2.20) is the shortest; longitudes are >= 4.08.
  EXPECT_EQ(r.value.loops[0].kind, LoopKind::Handle);
  EXPECT_LT(r.value.loops[0].length, 2.3);
  // Its centroid lies on the tube's centre circle (radius 1, z = 0).
  Vec3 c = r.value.loops[0].centroid;
  EXPECT_NEAR(std::hypot(c[0], c[1]), 1.0, 0.05);
  EXPECT_NEAR(c[2], 0.0, 0.05);
}

// The torus grid's vertex rings, ordered by angle: u = 0 (a meridian) or a fixed tube angle.
std::vector<int> torusRing(const TriMesh& m, bool meridian, double tube_angle) {
  std::vector<std::pair<double, int>> ring;
  for (auto v : m.vertices()) {
    Vec3 p = m.point(v);
    double u = std::atan2(p[1], p[0]), t = std::atan2(p[2], std::hypot(p[0], p[1]) - 1.0);
    if (meridian ? std::abs(u) < 1e-9 : std::abs(std::remainder(t - tube_angle, 2 * M_PI)) < 1e-9)
      ring.emplace_back(meridian ? t : u, v.idx());
  }
  std::sort(ring.begin(), ring.end());
  std::vector<int> out;
  for (auto& [a, v] : ring) out.push_back(v);
  return out;
}

TEST(HandleLoops, SideTestTellsMeridianFromLongitude) {
  TriMesh m = test::makeTorus(24, 12);
  auto side = LoopSideTest::build(m);
  ASSERT_TRUE(side.ok()) << side.error;
  auto meridian = torusRing(m, true, 0), outer = torusRing(m, false, 0), inner = torusRing(m, false, M_PI),
       top = torusRing(m, false, M_PI / 2);
  ASSERT_EQ(meridian.size(), 12u);
  ASSERT_EQ(outer.size(), 24u);
  ASSERT_EQ(inner.size(), 24u);
  ASSERT_EQ(top.size(), 24u);
  EXPECT_EQ(side.value.classify(meridian), LoopKind::Handle);
  EXPECT_EQ(side.value.classify(outer), LoopKind::Tunnel);
  EXPECT_EQ(side.value.classify(inner), LoopKind::Tunnel);
  EXPECT_EQ(side.value.classify(top), LoopKind::Tunnel);
  // Reversed orientation changes nothing; a loop of mixed class (meridian + longitude) is neither.
  std::vector<int> back(meridian.rbegin(), meridian.rend());
  EXPECT_EQ(side.value.classify(back), LoopKind::Handle);
  std::vector<int> diagonal;  // grid vertex (i, i mod 12): once round the hole, twice round the tube
  for (int i = 0; i < 24; ++i) {
    double u = 2 * M_PI * i / 24, t = 2 * M_PI * (i % 12) / 12;
    Vec3 q((1 + 0.35 * std::cos(t)) * std::cos(u), (1 + 0.35 * std::cos(t)) * std::sin(u), 0.35 * std::sin(t));
    int best = 0;
    for (auto v : m.vertices())
      if ((m.point(v) - q).norm() < (m.point(OpenMesh::VertexHandle(best)) - q).norm()) best = v.idx();
    diagonal.push_back(best);
  }
  EXPECT_FALSE(contractible(toCgal(m), diagonal));
  EXPECT_EQ(side.value.classify(diagonal), LoopKind::Unknown);
  // The same torus with its faces turned inwards: the test orients itself by enclosed volume.
  TriMesh flipped;
  for (auto v : m.vertices()) flipped.add_vertex(m.point(v));
  for (auto f : m.faces()) {
    std::vector<OpenMesh::VertexHandle> c;
    for (auto v : m.fv_range(f)) c.insert(c.begin(), OpenMesh::VertexHandle(v.idx()));
    flipped.add_face(c);
  }
  auto side2 = LoopSideTest::build(flipped);
  ASSERT_TRUE(side2.ok()) << side2.error;
  EXPECT_EQ(side2.value.classify(meridian), LoopKind::Handle);
  EXPECT_EQ(side2.value.classify(inner), LoopKind::Tunnel);
}

TEST(HandleLoops, ShortestRegardlessOfKindOnTorusIsStillTheMeridian) {
  TriMesh m = test::makeTorus(24, 12);
  HandleLoopOptions o;
  o.prefer_handles = false;
  auto r = handleLoops(m, o);
  ASSERT_TRUE(r.ok()) << r.error;
  expectValidHandleLoops(m, r.value, 1, 0);
  EXPECT_LT(r.value.loops[0].length, 2.3);
}

// A torus with a fat tube (minor radius 0.8): the tunnel round the hole (2 pi 0.2 = 1.26) is
// far shorter than the meridian handle (2 pi 0.8 = 5.03).
TriMesh fatTorus() {
  TriMesh m = test::makeTorus(32, 24);
  for (auto v : m.vertices()) {
    Vec3 p = m.point(v);
    double u = std::atan2(p[1], p[0]), t = std::atan2(p[2], std::hypot(p[0], p[1]) - 1.0);
    m.set_point(v, Vec3((1 + 0.8 * std::cos(t)) * std::cos(u), (1 + 0.8 * std::cos(t)) * std::sin(u), 0.8 * std::sin(t)));
  }
  return m;
}

TEST(HandleLoops, HandlesArePreferredOverShorterTunnels) {
  TriMesh m = fatTorus();
  auto handle = handleLoops(m);
  ASSERT_TRUE(handle.ok()) << handle.error;
  expectValidHandleLoops(m, handle.value, 1, 0);
  EXPECT_EQ(handle.value.loops[0].kind, LoopKind::Handle);
  EXPECT_GT(handle.value.loops[0].length, 4.5);
  HandleLoopOptions any;
  any.prefer_handles = false;
  auto shortest = handleLoops(m, any);
  ASSERT_TRUE(shortest.ok()) << shortest.error;
  expectValidHandleLoops(m, shortest.value, 1, 0);
  EXPECT_EQ(shortest.value.loops[0].kind, LoopKind::Tunnel);
  EXPECT_LT(shortest.value.loops[0].length, 1.5);
}

TEST(HandleLoops, Genus2PlateGivesTwoHandles) {
  TriMesh m = test::makeGenus2Plate(2);
  auto r = handleLoops(m);
  ASSERT_TRUE(r.ok()) << r.error;
  expectValidHandleLoops(m, r.value, 2, 0);
  for (const auto& l : r.value.loops) EXPECT_EQ(l.kind, LoopKind::Handle);
}

TEST(HandleLoops, Genus3SlabGivesThreeHandles) {
  TriMesh m = test::makeHoledSlab(3, 2);
  ASSERT_EQ(computeTopology(m).genus, 3);
  auto r = handleLoops(m);
  ASSERT_TRUE(r.ok()) << r.error;
  expectValidHandleLoops(m, r.value, 3, 0);
  for (const auto& l : r.value.loops) EXPECT_EQ(l.kind, LoopKind::Handle);
}

TEST(HandleLoops, PunchedTorusKeepsItsBoundary) {
  TriMesh m = test::makePunchedTorus(24, 12);
  Topology t = computeTopology(m);
  ASSERT_EQ(t.genus, 1);
  ASSERT_EQ(t.boundaries.size(), 1u);
  auto r = handleLoops(m);
  ASSERT_TRUE(r.ok()) << r.error;
  expectValidHandleLoops(m, r.value, 1, 1);
  EXPECT_EQ(r.value.loops[0].kind, LoopKind::Handle);
}

TEST(HandleLoops, GenusZeroGivesNoLoops) {
  TriMesh m = test::makePants(6);
  auto r = handleLoops(m);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_TRUE(r.value.loops.empty());
  EXPECT_EQ(computeTopology(r.value.cut).boundaries.size(), 3u);
}

// A perturbed instance: same connectivity, scaled about the centre, with deterministic noise.
TriMesh perturbed(TriMesh m, double scale, double noise) {
  Vec3 c(0, 0, 0);
  for (auto v : m.vertices()) c += m.point(v) / double(m.n_vertices());
  unsigned s = 12345;
  auto rnd = [&] { s = s * 1103515245u + 12345u; return double((s >> 8) & 0xffff) / 65535.0 - 0.5; };
  for (auto v : m.vertices()) m.set_point(v, c + scale * (m.point(v) - c) + noise * Vec3(rnd(), rnd(), rnd()));
  return m;
}

void expectSameLoops(const HandleLoops& ref, const HandleLoops& inst, double tol) {
  ASSERT_EQ(ref.loops.size(), inst.loops.size());
  for (size_t i = 0; i < ref.loops.size(); ++i) {
    EXPECT_LT((ref.loops[i].centroid - inst.loops[i].centroid).norm(), tol)
        << "loop " << i << ": reference centroid " << ref.loops[i].centroid << " length " << ref.loops[i].length
        << ", instance " << inst.loops[i].centroid << " length " << inst.loops[i].length;
    EXPECT_EQ(ref.loops[i].kind, inst.loops[i].kind) << "loop " << i;
    // Same connectivity: most of the loop's vertices are the reference's.
    std::set<int> a(ref.loops[i].vertices.begin(), ref.loops[i].vertices.end());
    size_t common = 0;
    for (int v : inst.loops[i].vertices) common += a.count(v);
    EXPECT_GE(2 * common, inst.loops[i].vertices.size()) << "loop " << i;
  }
}

TEST(HandleLoops, ReplayOnPerturbedTorusPicksTheSameLoop) {
  TriMesh m = test::makeTorus(24, 12);
  auto ref = handleLoops(m);
  ASSERT_TRUE(ref.ok()) << ref.error;
  TriMesh inst = perturbed(m, 1.03, 0.01);
  auto r = replayHandleLoops(inst, ref.value.loops, "torus_001");
  ASSERT_TRUE(r.ok()) << r.error;
  expectValidHandleLoops(inst, r.value, 1, 0);
  expectSameLoops(ref.value, r.value, 0.1);
}

TEST(HandleLoops, ReplayOnPerturbedGenus3SlabPicksTheSameLoops) {
  TriMesh m = test::makeHoledSlab(3, 2);
  auto ref = handleLoops(m);
  ASSERT_TRUE(ref.ok()) << ref.error;
  TriMesh inst = perturbed(m, 0.98, 0.01);
  auto r = replayHandleLoops(inst, ref.value.loops, "slab_002");
  ASSERT_TRUE(r.ok()) << r.error;
  expectValidHandleLoops(inst, r.value, 3, 0);
  expectSameLoops(ref.value, r.value, 0.2);
}

TEST(HandleLoops, ReplayRefusesOtherTopologyNamingTheInstance) {
  auto ref = handleLoops(test::makeTorus(24, 12));
  ASSERT_TRUE(ref.ok()) << ref.error;
  auto r = replayHandleLoops(test::makeGenus2Plate(2), ref.value.loops, "plate_007");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error.find("plate_007: genus 2, the reference has 1 handle loops"), std::string::npos) << r.error;
  // A reference loop far from every loop of the instance: moved by the whole diagonal.
  auto moved = ref.value.loops;
  for (auto& p : moved[0].points) p += Vec3(10, 0, 0);
  moved[0].centroid += Vec3(10, 0, 0);
  auto far = replayHandleLoops(test::makeTorus(24, 12), moved, "torus_009");
  auto tunnel = ref.value.loops;
  tunnel[0].kind = LoopKind::Tunnel;
  auto other = replayHandleLoops(test::makeTorus(24, 12), tunnel, "torus_010");
  ASSERT_FALSE(other.ok());
  EXPECT_NE(other.error.find("torus_010: reference handle loop 0: the nearest loop is a handle, the reference's is a tunnel"),
            std::string::npos) << other.error;
  ASSERT_FALSE(far.ok());
  EXPECT_NE(far.error.find("torus_009: reference handle loop 0: no loop near it"), std::string::npos) << far.error;
}

TEST(HandleLoops, BadInputIsAnError) {
  TriMesh two = test::makeTorus(12, 6);
  TriMesh other = test::makeTorus(12, 6);
  std::vector<OpenMesh::VertexHandle> vs;
  for (auto v : other.vertices()) vs.push_back(two.add_vertex(other.point(v) + Vec3(5, 0, 0)));
  for (auto f : other.faces()) {
    std::vector<OpenMesh::VertexHandle> c;
    for (auto v : other.fv_range(f)) c.push_back(vs[v.idx()]);
    two.add_face(c);
  }
  EXPECT_NE(handleLoops(two).error.find("found 2 components"), std::string::npos);
  EXPECT_NE(handleLoops(TriMesh()).error.find("no faces"), std::string::npos);
  // Cutting along a loop through a boundary vertex is refused.
  TriMesh cyl = test::makeCylinder(8, 2);
  std::vector<int> rim;
  for (auto v : cyl.vertices())
    if (std::abs(cyl.point(v)[2]) < 1e-9) rim.push_back(v.idx());
  std::vector<int> to_parent;
  auto cut = cutAlongLoop(cyl, rim, to_parent);
  EXPECT_NE(cut.error.find("is on the boundary"), std::string::npos) << cut.error;
}

}  // namespace
}  // namespace isoquad
