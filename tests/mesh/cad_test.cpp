// CAD input on STEP/BREP files written by the test (cad_fixtures, OpenCASCADE; no binary
// fixtures): bad input, B-Rep face ids on triangles, the continuity rule for features, units.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>

#include "cad_fixtures.h"
#include "mesh/brep_tags.h"
#include "mesh/cad/read_cad.h"
#include "mesh/load_mesh.h"
#include "mesh/mesh_error.h"
#include "mesh/sharp_features.h"

using namespace isoquad;
using namespace cad_fixtures;

namespace {

cad::CadOptions coarse() {
  cad::CadOptions o;
  o.max_edge = 0.1;
  return o;
}

// Small meshes keep the tests fast: triangle edges up to 10 % of the diagonal.
LoadedMesh loadCad(const std::string& path) {
  LoadOptions o;
  o.read.cad.max_edge = 0.1;
  return loadMesh(path, o);
}

cad::CadSummary summaryOf(const std::string& path, const cad::CadOptions& o = coarse()) { return cad::readCad(path, o).summary; }

std::string errorOf(const std::string& path) {
  try {
    cad::readCad(path, coarse());
  } catch (const MeshError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Cad, BoxHasTwelveCreaseEdgesAndTheyAreTheFeatures) {
  const std::string path = boxStep("box.step");
  LoadedMesh m = loadCad(path);
  ASSERT_TRUE(m.mesh) << path;
  ASSERT_TRUE(m.read.cad);
  EXPECT_EQ(m.read.format, "step");
  EXPECT_EQ(m.read.cad->faces, 6u);
  EXPECT_EQ(m.read.cad->edges, 12u);
  EXPECT_EQ(m.read.cad->vertices, 8u);
  EXPECT_EQ(m.read.cad->edges_by_kind[size_t(cad::EdgeKind::kCrease)], 12u);
  FeatureGraph g = detectSharpFeatures(*m.mesh);
  EXPECT_EQ(g.curves.size(), 12u);
  EXPECT_EQ(g.corners.size(), 8u);
  EXPECT_EQ(g.corner_degrees.at(3), 8u);
  // The feature curves are the B-Rep edges themselves: every feature mesh edge lies on one.
  OpenMesh::EPropHandleT<bool> feature;
  OpenMesh::EPropHandleT<int> brep_edge;
  ASSERT_TRUE(m.mesh->get_property_handle(feature, kPropFeatureEdge));
  ASSERT_TRUE(m.mesh->get_property_handle(brep_edge, kPropBrepEdge));
  for (auto e : m.mesh->edges()) EXPECT_EQ(m.mesh->property(feature, e), m.mesh->property(brep_edge, e) >= 0);
}

TEST(Cad, FilletEdgesAreTangentNotFeatures) {
  const std::string path = filletedBoxStep("fillet.step");
  LoadedMesh m = loadCad(path);
  ASSERT_TRUE(m.mesh);
  const auto& c = *m.read.cad;
  EXPECT_EQ(c.faces, 10u);  // 6 sides + 4 fillets
  // Each fillet meets its two sides along tangent edges; its ends are creases on top/bottom.
  EXPECT_EQ(c.edges_by_kind[size_t(cad::EdgeKind::kTangent)], 8u);
  EXPECT_EQ(c.edges_by_kind[size_t(cad::EdgeKind::kCrease)], 16u);
  FeatureGraph g = detectSharpFeatures(*m.mesh);
  // Two closed rounded rectangles (top and bottom), no corners: the tangent edges are no curves.
  EXPECT_EQ(g.corners.size(), 0u);
  ASSERT_EQ(g.curves.size(), 2u);
  EXPECT_TRUE(g.curves[0].closed && g.curves[1].closed);
}

TEST(Cad, TrianglesCarryTheirFaceIds) {
  const std::string path = boxStep("faces.step");
  LoadedMesh m = loadCad(path);
  ASSERT_TRUE(m.mesh);
  OpenMesh::FPropHandleT<int> face;
  ASSERT_TRUE(m.mesh->get_property_handle(face, kPropBrepFace));
  std::set<int> ids;
  for (auto f : m.mesh->faces()) {
    const int id = m.mesh->property(face, f);
    ids.insert(id);
    // A box face is planar: every triangle of one id has the same normal.
    const Vec3 n = m.mesh->calc_face_normal(f);
    for (auto g : m.mesh->faces())
      if (m.mesh->property(face, g) == id) {
        EXPECT_GT(OpenMesh::dot(n, m.mesh->calc_face_normal(g)), 0.999);
        break;
      }
  }
  EXPECT_EQ(ids, (std::set<int>{0, 1, 2, 3, 4, 5}));
  // Neighbouring triangles across a crease lie on different faces, and never elsewhere.
  OpenMesh::EPropHandleT<int> brep_edge;
  ASSERT_TRUE(m.mesh->get_property_handle(brep_edge, kPropBrepEdge));
  for (auto e : m.mesh->edges()) {
    auto a = m.mesh->face_handle(m.mesh->halfedge_handle(e, 0)), b = m.mesh->face_handle(m.mesh->halfedge_handle(e, 1));
    EXPECT_EQ(m.mesh->property(face, a) != m.mesh->property(face, b), m.mesh->property(brep_edge, e) >= 0);
  }
}

TEST(Cad, SeamsAndPolesWeldIntoAClosedSurface) {
  LoadedMesh m = loadCad(cylinderStep("cylinder.step"));
  ASSERT_TRUE(m.mesh);
  EXPECT_TRUE(m.checks.ok());
  EXPECT_EQ(m.read.cad->edges_by_kind[size_t(cad::EdgeKind::kSeam)], 1u);
  EXPECT_EQ(m.read.cad->edges_by_kind[size_t(cad::EdgeKind::kCrease)], 2u);
  for (auto e : m.mesh->edges()) ASSERT_FALSE(m.mesh->is_boundary(e));
  FeatureGraph g = detectSharpFeatures(*m.mesh);
  EXPECT_EQ(g.curves.size(), 2u);  // the two rims, closed; the seam is no curve
  EXPECT_EQ(g.corners.size(), 0u);
}

TEST(Cad, TriangulationDoesNotChangeTheFeatures) {
  const std::string path = filletedBoxStep("deflections.step");
  std::vector<size_t> curves, triangles;
  for (double d : {3e-3, 1e-3, 3e-4}) {
    LoadOptions o;
    o.self_intersections = false;
    o.read.cad.deflection = d;
    o.read.cad.max_edge = 0.1;  // BRepMesh's own sampling decides, here 0.1 bounds only slivers
    LoadedMesh m = loadMesh(path, o);
    ASSERT_TRUE(m.mesh);
    triangles.push_back(m.mesh->n_faces());
    FeatureGraph g = detectSharpFeatures(*m.mesh);
    curves.push_back(g.curves.size() * 100 + g.corners.size());
  }
  EXPECT_LT(triangles[0], triangles[2]);
  EXPECT_EQ(curves[0], curves[1]);
  EXPECT_EQ(curves[1], curves[2]);
}

TEST(Cad, UnitsAreTheFilesOwnOrConverted) {
  const std::string mm = boxStep("unit_mm.step", "MM");
  const std::string in = boxStep("unit_in.step", "INCH");
  auto extent = [](const cad::CadMesh& m) {
    double hi = 0;
    for (const auto& p : m.points) hi = std::max(hi, p[2]);
    return hi;
  };
  cad::CadMesh a = cad::readCad(mm, coarse());
  EXPECT_EQ(a.summary.unit, "mm");
  EXPECT_NEAR(extent(a), 30.0, 1e-6);
  // OpenCASCADE's writer writes the shape's numbers with the unit it is told: this box is 30 in
  // tall, and read in its own unit it stays 30 (OpenCASCADE itself reads it as 762 mm).
  cad::CadMesh b = cad::readCad(in, coarse());
  EXPECT_EQ(b.summary.file_unit, "inch");
  EXPECT_EQ(b.summary.unit, "in");
  EXPECT_NEAR(extent(b), 30.0, 1e-6);
  cad::CadOptions to_m = coarse(), to_mm = coarse();
  to_m.unit = "m";
  to_mm.unit = "mm";
  cad::CadMesh c = cad::readCad(in, to_m);
  EXPECT_EQ(c.summary.unit, "m");
  EXPECT_NEAR(extent(c), 30 * 0.0254, 1e-9);
  EXPECT_NEAR(extent(cad::readCad(in, to_mm)), 30 * 25.4, 1e-6);
  // A BREP file states no unit: coordinates as they are, and no conversion to ask for.
  const std::string brep = boxBrep("nounit.brep");
  EXPECT_EQ(summaryOf(brep).unit, "");
  EXPECT_THROW(cad::readCad(brep, to_m), MeshError);
}

TEST(Cad, BadInputIsANamedError) {
  // Not STEP at all.
  const std::string garbage = std::string(ISOQUAD_TEST_OUT) + "/cad_garbage.step";
  std::ofstream(garbage) << "this is not ISO-10303-21\n";
  EXPECT_NE(errorOf(garbage).find("cannot read"), std::string::npos) << errorOf(garbage);
  // An assembly of two solids.
  const std::string assembly = assemblyStep("assembly.step");
  EXPECT_NE(errorOf(assembly).find("assembly of 2 solids"), std::string::npos) << errorOf(assembly);
  // A solid whose shell lacks a face.
  const std::string solid = openSolidBrep("open_solid.brep");
  EXPECT_NE(errorOf(solid).find("open shell where a solid was expected"), std::string::npos) << errorOf(solid);
  // No faces: a lone vertex.
  const std::string vertex = vertexBrep("vertex.brep");
  EXPECT_NE(errorOf(vertex).find("no faces"), std::string::npos) << errorOf(vertex);
  // The same open shell alone is a valid surface with one boundary loop.
  cad::CadSummary s = summaryOf(openShellBrep("open_shell.brep"));
  EXPECT_EQ(s.faces, 5u);
  EXPECT_EQ(s.edges_by_kind[size_t(cad::EdgeKind::kFree)], 4u);
  // Every message names the file.
  EXPECT_EQ(errorOf(assembly).rfind(assembly, 0), 0u);
}

TEST(Cad, TagsOfAComponentFollowItsVertexNumbering) {
  LoadedMesh m = loadCad(boxStep("box_component.step"));
  ASSERT_TRUE(m.mesh);
  const BrepTags* tags = brepTags(*m.mesh);
  ASSERT_TRUE(tags);
  // The whole box as component 0, its vertices renumbered in reverse: the twelve edges follow.
  const std::vector<int> comp(m.mesh->n_faces(), 0);
  std::vector<int> reversed(m.mesh->n_vertices());
  for (size_t i = 0; i < reversed.size(); ++i) reversed[i] = int(reversed.size() - 1 - i);
  auto kept = brepTagsOfComponent(*tags, comp, 0, reversed);
  ASSERT_EQ(kept->edges.size(), tags->edges.size());
  for (size_t i = 0; i < kept->edges.size(); ++i)
    for (size_t k = 0; k < kept->edges[i].points.size(); ++k)
      EXPECT_EQ(kept->edges[i].points[k], reversed[size_t(tags->edges[i].points[k])]);
  EXPECT_EQ(kept->vertex_of_point[reversed[0]], tags->vertex_of_point[0]);
  EXPECT_EQ(kept->face_of_triangle, tags->face_of_triangle);
  // Another component: none of the box's faces, edges or vertices is kept.
  auto none = brepTagsOfComponent(*tags, comp, 1, std::vector<int>(m.mesh->n_vertices(), -1));
  EXPECT_TRUE(none->edges.empty());
  EXPECT_TRUE(none->face_of_triangle.empty());
  EXPECT_EQ(none->summary.edges, 12u);  // the file's summary
}

TEST(Cad, AReaderCrashIsANamedError) {
  // A fuzzed STEP file on which OpenCASCADE 7.6's own translator dereferences a null entity
  // (StepShape_OrientedEdge::EdgeElement inside TransferRoots): a named error, not a crash.
  const std::string path = std::string(ISOQUAD_TEST_DATA) + "/occt_reader_crash.step";
  const std::string e = errorOf(path);
  EXPECT_NE(e.find("reader crashed on this file"), std::string::npos) << e;
  EXPECT_EQ(e.rfind(path, 0), 0u) << e;
}

TEST(Cad, IgesReadsLikeItsStepTwin) {
  // The same filleted box written by OpenCASCADE as STEP and as IGES: the same B-Rep (faces,
  // edges by kind, vertices), so the same features, through either reader.
  const cad::CadSummary step = summaryOf(filletedBoxStep("twin.step", 10, 20, 30));
  const std::string iges_path = filletedBoxIges("twin.igs", 10, 20, 30);
  const cad::CadSummary iges = summaryOf(iges_path);
  EXPECT_EQ(iges.format, "iges");
  EXPECT_EQ(iges.unit, "mm");
  EXPECT_EQ(iges.faces, step.faces);
  EXPECT_EQ(iges.edges, step.edges);
  EXPECT_EQ(iges.vertices, step.vertices);
  EXPECT_EQ(iges.edges_by_kind, step.edges_by_kind);
  LoadedMesh a = loadCad(filletedBoxStep("twin_features.step", 10, 20, 30)), b = loadCad(iges_path);
  ASSERT_TRUE(a.mesh && b.mesh);
  FeatureGraph fa = detectSharpFeatures(*a.mesh), fb = detectSharpFeatures(*b.mesh);
  EXPECT_EQ(fb.curves.size(), fa.curves.size());
  EXPECT_EQ(fb.corners.size(), fa.corners.size());
  EXPECT_EQ(fb.curves.size(), 2u);
}

TEST(Cad, RemeshedTrianglesAreNearIsotropicAndOnTheBrep) {
  // The filleted box remeshed at 5 % of its diagonal: faces keep their ids (every triangle of
  // a flat side lies in its plane), no triangle is a sliver, and the fillets (radius 3, at most
  // 15 deg of turn per edge) get shorter edges than the flat sides.
  cad::CadOptions o;
  o.max_edge = 0.05;
  const cad::CadMesh m = cad::readCad(filletedBoxStep("remeshed.step", 10, 20, 30), o);
  const double diag = std::sqrt(10.0 * 10 + 20 * 20 + 30 * 30);
  double worst_aspect = 0, flat_sum = 0, round_sum = 0;
  size_t flat_n = 0, round_n = 0, elongated = 0;
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    std::array<std::array<double, 3>, 3> p;
    for (int k = 0; k < 3; ++k) p[size_t(k)] = m.points[size_t(m.triangles[t][size_t(k)])];
    auto sub = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
      return std::array<double, 3>{a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    };
    auto len = [](const std::array<double, 3>& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); };
    const auto u = sub(p[1], p[0]), v = sub(p[2], p[0]);
    const std::array<double, 3> n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double lmax = std::max({len(u), len(v), len(sub(p[2], p[1]))});
    const double aspect = lmax * lmax / len(n) * std::sqrt(3.0) / 2;  // 1: equilateral
    worst_aspect = std::max(worst_aspect, aspect);
    elongated += aspect > 3;
    // Triangles of the box's top and bottom (z = 0 or 30) and of a fillet (the rest of the
    // curved band: not on x = 0/10 or y = 0/20 planes).
    const bool top = std::abs(p[0][2] - p[1][2]) < 1e-9 && std::abs(p[0][2] - p[2][2]) < 1e-9;
    bool side = false;
    for (int axis = 0; axis < 2; ++axis)
      side = side || (std::abs(p[0][size_t(axis)] - p[1][size_t(axis)]) < 1e-9 &&
                      std::abs(p[0][size_t(axis)] - p[2][size_t(axis)]) < 1e-9);
    if (top || side) flat_sum += len(u), ++flat_n;
    else round_sum += len(u), ++round_n;
  }
  // BRepMesh alone leaves face-long slivers here (aspect above 30).
  EXPECT_LT(worst_aspect, 10.0);
  EXPECT_LT(double(elongated), 0.02 * double(m.triangles.size()));
  ASSERT_GT(flat_n, 0u);
  ASSERT_GT(round_n, 0u);
  EXPECT_LT(round_sum / double(round_n), 0.9 * flat_sum / double(flat_n));
  EXPECT_LT(flat_sum / double(flat_n), 1.34 * 0.05 * diag);
  // Every point of a fillet triangle lies on its cylinder of radius 3 round a vertical axis at
  // (3 or 7, 3 or 17): the remesher's points were put back on the exact surface.
  for (size_t i = 0; i < m.points.size(); ++i) {
    const auto& q = m.points[i];
    const double cx = q[0] < 3 ? 3 : q[0] > 7 ? 7 : -1, cy = q[1] < 3 ? 3 : q[1] > 17 ? 17 : -1;
    if (cx < 0 || cy < 0 || q[2] < 1e-9 || q[2] > 30 - 1e-9) continue;  // a flat side, the top or bottom
    EXPECT_NEAR(std::hypot(q[0] - cx, q[1] - cy), 3.0, 1e-6) << i;
  }
}

TEST(Cad, RemeshedEdgesStayOnTheirExactCurves) {
  // A tee of two cylinders: their junction is a curved crease between a coarse face (radius 10)
  // and a finer one (radius 5). Remeshing shrank such a chain inside its curve (the points were
  // collapsed by the coarse face, split again at chord midpoints by the fine one and relaxed
  // along the polyline; CGAL's relaxation moved the B-Rep vertices too). Every point of a crease
  // edge, B-Rep vertices included, must lie on its exact curve: the junction on both cylinders,
  // the rims on one cylinder and an end plane.
  cad::CadOptions o;
  o.max_edge = 0.05;
  const cad::CadMesh m = cad::readCad(teeStep("tee.step"), o);
  size_t junction = 0;
  for (const cad::CadEdge& e : m.edges) {
    if (e.kind != cad::EdgeKind::kCrease) continue;
    for (int id : e.points) {
      const auto& q = m.points[size_t(id)];
      const double r_main = std::hypot(q[1], q[2]), r_branch = std::hypot(q[0], q[1]);
      const bool on_main = std::abs(r_main - 10) < 1e-6, on_branch = std::abs(r_branch - 5) < 1e-6;
      const bool main_rim = on_main && std::abs(std::abs(q[0]) - 30) < 1e-6;
      const bool branch_rim = on_branch && std::abs(q[2] - 25) < 1e-6;
      junction += on_main && on_branch;
      EXPECT_TRUE(main_rim || branch_rim || (on_main && on_branch))
          << "point " << id << " (" << q[0] << ", " << q[1] << ", " << q[2] << "): r_main " << r_main << ", r_branch " << r_branch;
    }
  }
  EXPECT_GT(junction, 20u);
}
