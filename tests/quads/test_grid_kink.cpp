// Grid-line kinks on analytic grids: a flat regular grid, a grid whose lines turn by a known
// angle within the plane, a grid folded out of its plane (no kink: the turn is not tangential),
// a sharp fold (crease vertices left out) and an irregular vertex (its neighbourhood left out).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "quads/grid_kink.h"

namespace isoquad {
namespace {

constexpr double kPi = 3.14159265358979323846;
using Map = std::function<std::array<double, 3>(double, double)>;

// (n+1) x (n+1) vertices on [-1,1]^2 mapped through f, quads counter-clockwise.
QuadMesh grid(int n, const Map& f) {
  QuadMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.positions.push_back(f(-1 + 2.0 * i / n, -1 + 2.0 * j / n));
  auto id = [n](int i, int j) { return uint32_t(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) m.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return m;
}

TEST(GridKink, FlatRegularGridHasNone) {
  GridKinks k = gridKinks(grid(8, [](double x, double y) { return std::array<double, 3>{x, 0.7 * y, 0}; }));
  EXPECT_EQ(k.vertices.size(), 7u * 7u);
  EXPECT_EQ(k.angles_deg.size(), 2 * k.vertices.size());
  EXPECT_LT(k.max, 1e-9);
  EXPECT_EQ(k.skipped_crease + k.skipped_irregular + k.skipped_open_fan, 0u);
}

TEST(GridKink, InPlaneBendReadsItsAngle) {
  // The lines y = const turn by 10 degrees where they cross x = 0; the lines x = const stay straight.
  const double t = std::tan(10.0 * kPi / 180.0);
  GridKinks k = gridKinks(grid(8, [t](double x, double y) {
    return std::array<double, 3>{x, y + (x > 0 ? x * t : 0.0), 0};
  }));
  EXPECT_NEAR(k.max, 10.0, 1e-9);
  size_t bent = 0;
  for (double a : k.angles_deg) bent += a > 1e-6;
  EXPECT_EQ(bent, 7u);  // the interior vertices on x = 0
  EXPECT_LT(k.p50, 1e-9);
  EXPECT_NEAR(k.p99, 10.0, 1e-9);  // 7 of 98 angles are above the 99th rank
}

TEST(GridKink, FoldOutOfThePlaneIsNoKink) {
  // Folded along x = 0 by 20 degrees: the lines bend with the surface, not within it.
  const double a = 20.0 * kPi / 180.0;
  GridKinks k = gridKinks(grid(8, [a](double x, double y) {
    return x > 0 ? std::array<double, 3>{x * std::cos(a), y, x * std::sin(a)} : std::array<double, 3>{x, y, 0};
  }));
  EXPECT_EQ(k.skipped_crease, 0u);
  EXPECT_LT(k.max, 1e-6);
}

TEST(GridKink, CreaseVerticesAreLeftOut) {
  const double a = 60.0 * kPi / 180.0;  // quads on either side 60 degrees apart
  GridKinks k = gridKinks(grid(8, [a](double x, double y) {
    return x > 0 ? std::array<double, 3>{x * std::cos(a), y, x * std::sin(a)} : std::array<double, 3>{x, y, 0};
  }));
  EXPECT_EQ(k.skipped_crease, 7u);
  EXPECT_EQ(k.vertices.size(), 7u * 6u);
}

TEST(GridKink, NeighbourhoodOfAnIrregularVertexIsLeftOut) {
  // One quad of an 8 x 8 grid removed: the hole's four corners are boundary vertices of
  // valence 4 (irregular); the 12 four-quad vertices closer than 1.5 edges to one of them are
  // left out, the other 33 measured.
  QuadMesh m = grid(8, [](double x, double y) { return std::array<double, 3>{x, y, 0}; });
  m.quads.erase(m.quads.begin() + 4 * 8 + 4);  // the quad with corner (4,4)
  GridKinks k = gridKinks(m);
  EXPECT_EQ(k.skipped_irregular, 12u);
  EXPECT_EQ(k.vertices.size(), 33u);
  for (uint32_t v : k.vertices)
    for (int ci : {4, 5})
      for (int cj : {4, 5}) EXPECT_GE(std::hypot(int(v % 9) - ci, int(v / 9) - cj), 1.5);
}

}  // namespace
}  // namespace isoquad
