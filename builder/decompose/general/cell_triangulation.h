#pragma once
// Internal to the general construction: which cells (triangles and quadrilaterals) cut a
// region's polygon (its loop nodes counter-clockwise round its disk). Candidates: every
// partition of the polygon by chords into triangles and quadrilaterals (dynamic programming),
// and the fan of triangles from one hub inside it. Each cell corner becomes the corner of one
// quad patch, so a candidate is scored by its worst corner: sin(angle), and -1 for an angle of
// 180 degrees or more (a corner the patch cannot make). The best worst corner wins, ties by
// the mean over cells of their worst corners.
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

// Returns the best partition of the n-gon (n >= 3).
Triangulation chooseTriangulation(int n, const CornerAngle& angle);
// Returns a corner's score.
double cornerScore(double angle);

}  // namespace isoquad::general
