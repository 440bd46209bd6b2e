#pragma once
// Test fixtures: quad layouts of analytic surfaces with their exact patch maps, built from the
// maps alone (corners become nodes, sides become arcs shared by position), so every fixture
// goes through the same construction. Counts are left at 0.
#include "layout/quad_layout.h"

#include <functional>
#include <vector>

namespace isoquad::test {

using AnalyticMap = std::function<Vec3(double u, double v)>;

struct AnalyticLayout {
  QuadLayout layout;
  std::vector<AnalyticMap> maps;  // one per patch, corner k at (0,0), (1,0), (1,1), (0,1)
};

// Layout whose patches are the given maps: nodes merged by position, arcs by end nodes and
// midpoint, each arc's polyline sampled from the first map that has it (`samples` points).
AnalyticLayout layoutFromMaps(std::vector<AnalyticMap> maps, int samples = 33);

// Unit cube [0,1]^3, one patch per face, outward: 8 valence-3 nodes, 12 arcs, chi = 2.
AnalyticLayout cubeLayout();
// Unit sphere as the cube's 6 faces projected from its centre, equiangular (curved maps,
// sides by arc length, corners of 120 degrees at the 8 nodes): chi = 2.
AnalyticLayout sphereLayout();
// Open cylinder radius 1, z in [0, 2] (like makeCylinder), 4 patches around: chi = 0.
AnalyticLayout cylinderLayout();
// Torus R = 1, r = 0.35 (like makeTorus), 2 x 2 patches: 4 regular nodes, 8 arcs, chi = 0.
AnalyticLayout torusLayout();
// Unit disk in z = 0 (like makeDisk) as an O-grid: a centre square and 4 patches around it,
// 4 interior valence-3 nodes, 4 boundary valence-3 nodes: chi = 1.
AnalyticLayout diskLayout();
// The unit square in z = 0 as one patch: 4 boundary corners of valence 2, chi = 1.
AnalyticLayout squareLayout();

}  // namespace isoquad::test
