// The per-instance quality report: the fields agree with the individual measures.
#include "analytic_layouts.h"
#include "layout/arc_counts.h"
#include "quads/extract_quads.h"
#include "quads/quality_report.h"
#include "support/shapes.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace isoquad {
namespace {

TEST(QualityReport, CubeMeshMatchesItsLayoutAndInput) {
  test::AnalyticLayout a = test::cubeLayout();
  setCounts(a.layout, countsForEdgeLength(a.layout, 0.2));
  QuadMesh q = extractQuads(a.layout, {a.maps.begin(), a.maps.end()});
  TriMesh cube = test::makeCube(2);
  QualityReport r = makeQualityReport(q, a.layout, &cube);
  EXPECT_TRUE(r.conforming);
  EXPECT_EQ(r.euler, 2);
  EXPECT_EQ(r.irregular_interior, 8u);
  EXPECT_EQ(r.irregular_off_layout_nodes, 0u);
  ASSERT_TRUE(r.distance);
  EXPECT_LT(r.distance->max, 1e-12);
  nlohmann::json j = qualityReportJson(r);
  EXPECT_EQ(j["quads"], 150);
  EXPECT_DOUBLE_EQ(j["scaled_jacobian"]["min"].get<double>(), 1.0);
  EXPECT_TRUE(j.contains("distance_rel_bbox_diagonal"));
  EXPECT_FALSE(qualityReportJson(makeQualityReport(q, a.layout, nullptr)).contains("distance_rel_bbox_diagonal"));

  // Against a layout that claims regular nodes, the 8 valence-3 vertices are off-layout.
  QuadLayout wrong = a.layout;
  for (LayoutNode& n : wrong.nodes) n.irregular = false;
  EXPECT_EQ(makeQualityReport(q, wrong, nullptr).irregular_off_layout_nodes, 8u);
}

}  // namespace
}  // namespace isoquad
