// The transport's region charts (transport/region_chart.h) on a generated tube: a layout curve
// that lies on the chart's own cut through faces has one image, not one per side of the cut.
#include <gtest/gtest.h>

#include <cmath>

#include "support/shapes.h"
#include "transport/region_chart.h"

namespace isoquad {
namespace {

TEST(RegionChart, ASegmentOnTheCutHasOneImage) {
  TriMesh mesh = test::makeCylinder(24, 8);
  auto rs = transport::regionSet(mesh, FeatureOptions{}, nullptr);
  ASSERT_TRUE(rs) << rs.error;
  ASSERT_EQ(rs.value.regions.size(), 1u);
  auto ends = transport::referenceCutEnds(rs.value, 0);
  ASSERT_TRUE(ends) << ends.error;
  ASSERT_EQ(ends.value.size(), 1u);
  // The cut's far end three rim vertices round from the nearest one: the geodesic between them
  // runs across faces, splitting them.
  transport::CutPath& cut_ends = ends.value[0];
  const auto& far_rim = rs.value.params[size_t(cut_ends.to)];
  cut_ends.end = far_rim.vertices[(size_t(far_rim.at.at(cut_ends.end)) + 3) % far_rim.vertices.size()];
  auto chart = transport::chartBetween(mesh, rs.value, 0, ends.value);
  ASSERT_TRUE(chart) << chart.error;
  transport::RegionChart& C = chart.value;
  transport::tauByLength(C);
  ASSERT_TRUE(transport::mapToCircle(C));
  // The cut as points of the tube, read off one side of the disk.
  std::vector<SurfacePoint> cut;
  for (const SurfacePoint& q : transport::alongCut(C, 0, 1, 0.0, 1.0)) cut.push_back(transport::toOriginal(mesh, C, q));
  ASSERT_GE(cut.size(), 3u);
  size_t through_faces = 0;
  for (size_t i = 0; i + 1 < cut.size(); ++i) {
    const auto f = common_face(mesh, cut[i], cut[i + 1]);
    ASSERT_TRUE(f.is_valid()) << "cut points " << i << " and " << i + 1;
    if (C.disk_faces[size_t(f.idx())].size() < 2) continue;  // the cut runs along an edge here
    ++through_faces;
    const auto pieces = transport::chartSegments(mesh, C, cut[i], cut[i + 1], f.idx());
    ASSERT_EQ(pieces.size(), 1u) << "cut piece " << i << " (face " << f.idx() << ")";
    // Its image runs along the disk's boundary: both ends have a place on the cut.
    EXPECT_GE(transport::placeAt(C, pieces[0][0]).path, 0);
    EXPECT_GE(transport::placeAt(C, pieces[0][1]).path, 0);
  }
  EXPECT_GT(through_faces, 0u) << "the test needs a cut through faces";
}

}  // namespace
}  // namespace isoquad
