// The surface machinery composed the way the paper's Step 1 [A]-[D] uses it on a pant:
// harmonic f_i, a temporary cutting curve (iso-curve), cutting off a branch, filling the
// hole, and opening the resulting temporary cylinder P_Tk into a unit square.
#include <gtest/gtest.h>

#include "fixtures.h"
#include "support/shapes.h"
#include "surface/cut.h"
#include "surface/harmonic.h"
#include "surface/hole_fill.h"
#include "surface/iso_curves.h"
#include "surface/point_location.h"
#include "surface/square_map.h"

using namespace isoquad;

TEST(PantPipeline, HarmonicIsoCurvesCutFillAndAnnulusMapOnAPant) {
  TriMesh pant = test::makePants(8);
  auto loops = boundary_loops(pant);
  ASSERT_EQ(loops.size(), 3u);
  std::vector<int> others = loops[1];
  others.insert(others.end(), loops[2].begin(), loops[2].end());
  auto f = harmonic_function(pant, loops[0], others);
  ASSERT_TRUE(f) << f.error;
  EXPECT_EQ(test::interior_extremum(pant, f.value), -1);
  // One minimum component (B1) and two maximum components: one loop near 0, two near 1.
  auto low = iso_curves(pant, f.value, 0.1);
  auto high = iso_curves(pant, f.value, 0.99);  // B2 and B3 are close: the saddle is near 1
  ASSERT_TRUE(low && high);
  ASSERT_EQ(low.value.size(), 1u);
  EXPECT_TRUE(low.value[0].closed);
  EXPECT_EQ(high.value.size(), 2u);

  // Cut off the branch around B1 along the temporary cutting curve.
  auto cut = cut_along(pant, low.value);
  ASSERT_TRUE(cut) << cut.error;
  ASSERT_EQ(cut.value.patches.size(), 2u);
  int rest = boundary_loops(cut.value.patches[0].mesh).size() == 3 ? 0 : 1;
  Patch& P = cut.value.patches[rest];
  ASSERT_EQ(boundary_loops(P.mesh).size(), 3u);
  EXPECT_EQ(test::euler_characteristic(P.mesh), -1);
  EXPECT_EQ(test::euler_characteristic(cut.value.patches[1 - rest].mesh), 0);

  // Fill the cut hole: the temporary patch P_T1 is a cylinder between B2 and B3.
  OpenMesh::HalfedgeHandle on_cut;
  for (auto h : P.mesh.halfedges())
    if (P.mesh.is_boundary(h) && P.cut_side[P.mesh.from_vertex_handle(h).idx()] != 0) on_cut = h;
  ASSERT_TRUE(on_cut.is_valid());
  TriMesh cylinder = P.mesh;
  auto fill = fill_hole(cylinder, on_cut);
  ASSERT_TRUE(fill) << fill.error;
  EXPECT_EQ(test::euler_characteristic(cylinder), 0);
  auto rims = boundary_loops(cylinder);
  ASSERT_EQ(rims.size(), 2u);
  auto annulus = map_annulus(cylinder, rims[0][0]);
  ASSERT_TRUE(annulus) << annulus.error;
  EXPECT_TRUE(annulus.value.map.flipped.empty()) << annulus.value.map.flipped.size() << " flipped triangles";
  EXPECT_TRUE(annulus.value.harmonic_map.flipped.empty()) << annulus.value.harmonic_map.flipped.size() << " flipped";
  // The seam's ends are the temporary seed points s_T on B2 and B3.
  const SurfacePoint& end = annulus.value.seam.points.back();
  EXPECT_TRUE(end.is_vertex() ? cylinder.is_boundary(OpenMesh::VertexHandle(end.index))
                              : cylinder.is_boundary(OpenMesh::EdgeHandle(end.index)));
}

TEST(PantPipeline, LinesInTheTemporarySquareMapBackAndCutThePatchIntoDisks) {
  TriMesh pant = test::makePants(8);
  auto loops = boundary_loops(pant);
  std::vector<int> others = loops[1];
  others.insert(others.end(), loops[2].begin(), loops[2].end());
  auto f = harmonic_function(pant, loops[0], others).value;
  auto cut = cut_along(pant, iso_curves(pant, f, 0.1).value).value;
  int rest = boundary_loops(cut.patches[0].mesh).size() == 3 ? 0 : 1;
  const Patch& P = cut.patches[rest];
  OpenMesh::HalfedgeHandle on_cut;
  for (auto h : P.mesh.halfedges())
    if (P.mesh.is_boundary(h) && P.cut_side[P.mesh.from_vertex_handle(h).idx()] != 0) on_cut = h;
  TriMesh cylinder = P.mesh;
  ASSERT_TRUE(fill_hole(cylinder, on_cut));
  auto am = map_annulus(cylinder, boundary_loops(cylinder)[0][0]);
  ASSERT_TRUE(am) << am.error;
  // Partial line inverse mapping of three rim-to-rim lines of U_T, back onto the cylinder.
  UvLocator loc(am.value.cut.patches[0].mesh, am.value.map.uv);
  std::vector<SurfaceCurve> lines;
  for (double y : {0.2, 0.5, 0.8}) {
    auto line = loc.inverse_segment(Eigen::Vector2d(0.0, y), Eigen::Vector2d(1.0, y));
    ASSERT_TRUE(line) << line.error;
    lines.push_back(to_original(cylinder, am.value.cut, 0, line.value));
    EXPECT_EQ(first_broken_segment(cylinder, lines.back()), -1);
  }
  auto pieces = cut_along(cylinder, lines);
  ASSERT_TRUE(pieces) << pieces.error;
  ASSERT_EQ(pieces.value.patches.size(), 3u);
  for (const Patch& q : pieces.value.patches) {
    EXPECT_EQ(test::euler_characteristic(q.mesh), 1);
    EXPECT_EQ(boundary_loops(q.mesh).size(), 1u);
  }
  EXPECT_NEAR(test::total_area(pieces.value.refined.mesh), test::total_area(cylinder), 1e-9);
}

