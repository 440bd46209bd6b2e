#pragma once
// Known maps of the test shapes, given per face corner in charts (the input of
// param/global/chart_translations.h): the seamless parameterization's tests and benchmarks
// read their integer translations off these instead of guessing them.
#include <array>
#include <functional>
#include <vector>

#include "mesh/tri_mesh.h"

namespace isoquad::test {

using ChartPoint = std::array<double, 2>;
// Per face, the chart point of corner i (0..2 in the face's halfedge order) at position p[i].
using FaceChart = std::function<ChartPoint(OpenMesh::FaceHandle f, const std::vector<Vec3>& p, int i)>;

// Per halfedge with a face, the point of its from-vertex in `chart` (boundary halfedges: 0).
std::vector<ChartPoint> cornerCharts(const TriMesh& m, const FaceChart& chart);
// A box's own chart per side (faces axis-aligned): the two coordinates of the side's plane,
// ordered so the chart keeps the outward orientation, times `scale`.
std::vector<ChartPoint> boxCharts(const TriMesh& m, double scale);
// makeTorus' angle coordinates (round z, major radius 1) times nu / 2pi and nv / 2pi, each
// face's corners on one branch.
std::vector<ChartPoint> torusCharts(const TriMesh& m, int nu, int nv);

}  // namespace isoquad::test
