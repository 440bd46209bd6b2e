#pragma once
// Lengths and arc-length sampling of layout arcs (polylines of 3D points).
#include "layout/quad_layout.h"

#include <vector>

namespace isoquad {

// Length of a polyline (0 for fewer than two points).
double polylineLength(const std::vector<Vec3>& polyline);

// n + 1 points at arc-length fractions k/n along the polyline, ends exact (n >= 1, >= 2 points).
std::vector<Vec3> sampleByArcLength(const std::vector<Vec3>& polyline, int n);

}  // namespace isoquad
