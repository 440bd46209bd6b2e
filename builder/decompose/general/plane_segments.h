#pragma once
// Internal to the general construction: segments of a flat region's plane (or of a chart).
#include <Eigen/Core>

namespace isoquad::general {

// Whether segments p0-p1 and q0-q1 cross at a point inside both: each segment's ends clearly on
// either side of the other (by more than a millionth of their lengths' product: an end on the
// other segment, a spoke's end on its side, does not count).
inline bool segmentsCross(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, const Eigen::Vector2d& q0, const Eigen::Vector2d& q1) {
  auto orient = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
    return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  };
  const double eps = 1e-6 * (p1 - p0).norm() * (q1 - q0).norm();
  const double d1 = orient(q0, q1, p0), d2 = orient(q0, q1, p1), d3 = orient(p0, p1, q0), d4 = orient(p0, p1, q1);
  return ((d1 > eps && d2 < -eps) || (d1 < -eps && d2 > eps)) && ((d3 > eps && d4 < -eps) || (d3 < -eps && d4 > eps));
}

}  // namespace isoquad::general
