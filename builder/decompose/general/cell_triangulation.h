#pragma once
// Internal to the general construction: which cells (triangles and quadrilaterals) cut a
// region's polygon (its loop nodes counter-clockwise round its disk). Candidates: every
// partition of the polygon by chords into triangles and quadrilaterals (dynamic programming),
// and the fan of triangles from one hub inside it. Each cell corner becomes the corner of one
// quad patch, and so do the cell's side midpoints and centre; a cell is scored by the worst
// corner of its patches, sin(angle) (-1 within 2 degrees of 0 or of
// 180 degrees or beyond: a corner no patch can make), a partition by the sum of the logs of its cells' scores (every
// cell counts, and a corner near 0 or 180 degrees without bound; the fan against a partition:
// by the mean log, the fan has more cells), ties by the worst corner.
#include <functional>
#include <vector>

namespace isoquad::general {

struct Triangulation {
  std::vector<std::vector<int>> cells;  // 3 or 4 corners, counter-clockwise; polygon indices, n = the hub
  bool hub = false;
  double worst = -1;  // the worst corner's score
};

// angle(at, next, prev): the cell's interior angle (radians, [0, 2 pi)) at polygon vertex `at`
// (n: the hub) between its side towards `next` and its side towards `prev` (counter-clockwise).
using CornerAngle = std::function<double(int at, int next, int prev)>;

// patches(cell): the worst corner score of the quad patches the cell's subdivision makes
// (corners at its sides' midpoints and centre; its own corners are scored by `angle`).
using PatchScore = std::function<double(const std::vector<int>& cell)>;

// Returns the best partition of the n-gon (n >= 3), cells scored by their corners and (when
// given) by their patches' corners.
Triangulation chooseTriangulation(int n, const CornerAngle& angle, const PatchScore& patches = {});
// Returns a corner's score.
double cornerScore(double angle);

}  // namespace isoquad::general
