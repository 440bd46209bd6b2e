// The family's feature decision (mesh/feature_decision.h) on parts of revolution whose circle
// creases have exactly known dihedrals (a revolved profile's turning angle at each vertex),
// and on a grid with a crease that ends inside the face.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "mesh/feature_decision.h"

using namespace isoquad;

namespace {

struct RZ {
  double r, z;
};

// The closed surface of revolution round z of a profile from the axis (r = 0) to the axis,
// nu segments around. The facets of two neighbouring strips meet at the profile's turning
// angle there: the circle through that profile vertex has exactly that dihedral.
TriMesh revolve(const std::vector<RZ>& profile, int nu) {
  TriMesh m;
  const size_t n = profile.size();
  std::vector<std::vector<TriMesh::VertexHandle>> ring(n);
  for (size_t i = 0; i < n; ++i) {
    const int k = (i == 0 || i + 1 == n) ? 1 : nu;
    for (int j = 0; j < k; ++j) {
      const double a = 2 * M_PI * j / nu;
      ring[i].push_back(m.add_vertex(Vec3(profile[i].r * std::cos(a), profile[i].r * std::sin(a), profile[i].z)));
    }
  }
  auto face = [&](TriMesh::VertexHandle a, TriMesh::VertexHandle b, TriMesh::VertexHandle c) {
    if (!m.add_face(a, b, c).is_valid()) throw std::logic_error("revolve: face rejected");
  };
  for (int j = 0; j < nu; ++j) {
    const int k = (j + 1) % nu;
    face(ring[0][0], ring[1][size_t(k)], ring[1][size_t(j)]);  // bottom fan, normal down
    for (size_t i = 1; i + 2 < n; ++i) {
      face(ring[i][size_t(j)], ring[i][size_t(k)], ring[i + 1][size_t(k)]);
      face(ring[i][size_t(j)], ring[i + 1][size_t(k)], ring[i + 1][size_t(j)]);
    }
    face(ring[n - 2][size_t(j)], ring[n - 2][size_t(k)], ring[n - 1][0]);  // top fan
  }
  return m;
}

// Bottom disk, a 90 deg crease at r = 1, a cylinder, then a fillet turning `fillet_deg` in k
// chords, a kink of `kink_deg` at its end, and a cone to the apex.
TriMesh part(int nu, int k, double fillet_deg = 80, double kink_deg = 0) {
  std::vector<RZ> p = {{0, 0}, {1, 0}, {1, 1}};
  const double f = 0.3, turn = fillet_deg * M_PI / 180;
  const RZ c{1 - f, 1};  // the fillet's centre
  for (int i = 1; i <= k; ++i) {
    const double a = turn * i / k;
    p.push_back({c.r + f * std::cos(a), c.z + f * std::sin(a)});
  }
  // After the fillet the profile heads at angle `turn` from vertical for a short straight
  // piece (so that the kink's circle turns by exactly kink_deg); the kink turns it further.
  p.push_back({p.back().r - 0.1 * std::sin(turn), p.back().z + 0.1 * std::cos(turn)});
  const double heading = turn + kink_deg * M_PI / 180;
  const RZ last = p.back();
  const double len = last.r / std::sin(heading);
  p.push_back({0, last.z + len * std::cos(heading)});
  return revolve(p, nu);
}

size_t closedCurves(const FeatureGraph& g) {
  size_t n = 0;
  for (const auto& c : g.curves) n += c.closed;
  return n;
}

FeatureOptions against(const TriMesh& reference, FeatureOptions o = {}) {
  o.reference = featureReference(reference, o);
  return o;
}

}  // namespace

// Two triangulations of one part: the 80 deg fillet in 3 chords (rows at 26.7 deg) or in 2
// (one row at 40 deg). Decided per edge at 35 deg (the band 0) the coarse one has an extra
// sharp circle; decided for the family they agree.
TEST(FeatureDecision, TwoTriangulationsOfOnePartAgree) {
  TriMesh fine = part(32, 3), coarse = part(24, 2);
  FeatureOptions per_edge;
  per_edge.sharp_band_deg = 0;
  ASSERT_EQ(closedCurves(detectSharpFeatures(fine, per_edge)), 1u);
  ASSERT_EQ(closedCurves(detectSharpFeatures(coarse, per_edge)), 2u) << "the fixture must show the problem";

  const FeatureOptions family = against(fine);
  const FeatureGraph ref = detectSharpFeatures(fine, family), inst = detectSharpFeatures(coarse, family);
  EXPECT_EQ(closedCurves(ref), 1u);
  EXPECT_EQ(closedCurves(inst), 1u);
  EXPECT_EQ(inst.curves.size(), ref.curves.size());
  EXPECT_TRUE(inst.differences.empty());
  ASSERT_EQ(inst.notes.size(), 1u) << "the coarse fillet row is dropped, with a note";
  EXPECT_NE(inst.notes[0].find("dropped the closed curve"), std::string::npos) << inst.notes[0];
  EXPECT_NE(inst.notes[0].find("not sharp"), std::string::npos) << inst.notes[0];
}

// The reference through layout.json's JSON decides the same.
TEST(FeatureDecision, ReferenceRoundTripsThroughJson) {
  TriMesh fine = part(32, 3), coarse = part(24, 2);
  FeatureOptions o = against(fine);
  auto back = std::make_shared<FeatureReference>();
  std::string error;
  ASSERT_TRUE(featureReferenceFromJson(nlohmann::json::parse(featureReferenceToJson(*o.reference).dump()), *back, error)) << error;
  EXPECT_EQ(back->curves.size(), o.reference->curves.size());
  FeatureOptions o2 = o;
  o2.reference = back;
  EXPECT_EQ(decideFeatures(coarse, o).feature_edge, decideFeatures(coarse, o2).feature_edge);
  nlohmann::json broken = featureReferenceToJson(*o.reference);
  broken["curves"][0].erase("samples");
  EXPECT_FALSE(featureReferenceFromJson(broken, *back, error));
}

// The hysteresis band [25, 45] deg: a kink inside it follows the reference's decision either
// way; a kink above it on an instance whose reference has none is a real difference, named.
TEST(FeatureDecision, HysteresisBandFollowsTheReference) {
  auto kinkSharp = [](const FeatureGraph& g) { return closedCurves(g) == 2; };  // the rim + the kink
  // Reference kink 30 deg (not sharp): an instance's 42 deg kink (sharp alone) follows it.
  TriMesh ref30 = part(24, 4, 60, 30), inst42 = part(28, 4, 60, 42), inst60 = part(28, 4, 60, 60);
  ASSERT_TRUE(kinkSharp(detectSharpFeatures(inst42))) << "alone, 42 deg is above the threshold";
  FeatureOptions o = against(ref30);
  EXPECT_FALSE(kinkSharp(detectSharpFeatures(ref30, o)));
  const FeatureGraph g42 = detectSharpFeatures(inst42, o);
  EXPECT_FALSE(kinkSharp(g42));
  EXPECT_TRUE(g42.differences.empty());
  // 60 deg is above the band: sharp whatever the reference says, and named as a difference.
  const FeatureGraph g60 = detectSharpFeatures(inst60, o);
  EXPECT_TRUE(kinkSharp(g60));
  ASSERT_FALSE(g60.differences.empty());
  EXPECT_NE(g60.differences[0].find("this instance's sharp closed curve"), std::string::npos) << g60.differences[0];
  EXPECT_NE(g60.differences[0].find("mean dihedral 60"), std::string::npos) << g60.differences[0];
  EXPECT_NE(featureRefusal(g60).find("sharp features differ from the reference's"), std::string::npos);

  // Reference kink 40 deg (sharp): an instance's 28 deg kink (not sharp alone) stays sharp.
  TriMesh ref40 = part(24, 4, 60, 40), inst28 = part(28, 4, 60, 28);
  ASSERT_FALSE(kinkSharp(detectSharpFeatures(inst28)));
  EXPECT_TRUE(kinkSharp(detectSharpFeatures(inst28, against(ref40))));
}

// A crease the reference has and the instance lacks (a missing groove) is named.
TEST(FeatureDecision, MissingCreaseIsNamed) {
  TriMesh with = part(24, 4, 30, 60), without = part(24, 4, 30, 0);  // 60 deg kink vs none
  const FeatureGraph g = detectSharpFeatures(without, against(with));
  ASSERT_FALSE(g.differences.empty());
  EXPECT_NE(g.differences[0].find("the reference's sharp closed curve"), std::string::npos) << g.differences[0];
  EXPECT_NE(g.differences[0].find("has no sharp curve of this instance"), std::string::npos) << g.differences[0];
}

namespace {

// The unit square (n x n cells, z up) with a narrow V-groove along x = 0.5 (flat shoulders at
// x = 0.5 +- 0.1) from the edge y = 0, fading smoothly from y = 0.2 to y = 0.8: an open sharp
// curve from the boundary ending inside the face, its dihedral 2 atan(slope) where full.
TriMesh groove(int n, double half_angle_deg) {
  TriMesh m;
  const double c = std::tan(half_angle_deg * M_PI / 180);
  std::vector<TriMesh::VertexHandle> v;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = double(i) / n, y = double(j) / n;
      const double t = std::clamp((0.8 - y) / 0.6, 0.0, 1.0), ramp = t * t * (3 - 2 * t);
      v.push_back(m.add_vertex(Vec3(x, y, -c * ramp * std::min(std::abs(x - 0.5), 0.1))));
    }
  auto at = [&](int i, int j) { return v[size_t(j * (n + 1) + i)]; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      // Diagonals away from the groove line so that it is a chain of edges.
      if ((i < n / 2) == (j % 2 == 0)) {
        m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
        m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
      } else {
        m.add_face(at(i, j), at(i + 1, j), at(i, j + 1));
        m.add_face(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
      }
    }
  return m;
}

size_t sharpCurves(const FeatureGraph& g) {
  size_t n = 0;
  for (const auto& c : g.curves) n += !c.boundary;
  return n;
}

}  // namespace

// One rule for open curves ending inside a face: dropped with a note when weak (dihedral within
// the band or below, or short), kept and refused by name when strong.
TEST(FeatureDecision, OpenCurveEndingInsideAFace) {
  TriMesh strong = groove(20, 40);  // 80 deg where full: above the band; its shoulders 40 deg
  const FeatureGraph s = detectSharpFeatures(strong);
  ASSERT_EQ(s.dangling.size(), 1u);
  EXPECT_EQ(sharpCurves(s), 1u);
  EXPECT_NE(s.dangling[0].find("ends inside a face"), std::string::npos) << s.dangling[0];
  EXPECT_NE(featureRefusal(s).find("no layout construction ends arcs inside a region"), std::string::npos);

  TriMesh weak = groove(20, 21);  // 42 deg where full: inside the band
  ASSERT_GT(detectSharpFeatures(weak, [] {
              FeatureOptions o;
              o.sharp_band_deg = 0;  // per edge at 35 deg it is a sharp curve
              o.dangling_min_length = 0;
              return o;
            }()).sharp_edges, 0u);
  const FeatureGraph w = detectSharpFeatures(weak);
  EXPECT_EQ(w.sharp_edges, 0u);
  EXPECT_TRUE(w.dangling.empty());
  ASSERT_EQ(w.notes.size(), 1u);
  EXPECT_NE(w.notes[0].find("ends inside a face and is weak"), std::string::npos) << w.notes[0];
  EXPECT_EQ(featureRefusal(w), "");

  // The length rule: the same strong groove (about 0.6 long) is short next to half the diagonal (0.7).
  FeatureOptions o;
  o.dangling_min_length = 0.5;
  const FeatureGraph l = detectSharpFeatures(strong, o);
  EXPECT_TRUE(l.dangling.empty());
  EXPECT_EQ(l.sharp_edges, 0u);
}
