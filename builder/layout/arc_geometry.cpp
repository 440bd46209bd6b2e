#include "layout/arc_geometry.h"

#include <algorithm>

namespace isoquad {

double polylineLength(const std::vector<Vec3>& polyline) {
  double len = 0.0;
  for (size_t i = 1; i < polyline.size(); ++i) len += (polyline[i] - polyline[i - 1]).norm();
  return len;
}

std::vector<Vec3> sampleByArcLength(const std::vector<Vec3>& polyline, int n) {
  if (polyline.size() < 2 || n < 1)
    throw LayoutError("sampleByArcLength: needs >= 2 points and n >= 1");
  std::vector<double> cum(polyline.size(), 0.0);
  for (size_t i = 1; i < polyline.size(); ++i)
    cum[i] = cum[i - 1] + (polyline[i] - polyline[i - 1]).norm();
  const double total = cum.back();
  std::vector<Vec3> out;
  out.reserve(n + 1);
  out.push_back(polyline.front());
  size_t seg = 1;
  for (int k = 1; k < n; ++k) {
    const double s = total * k / n;
    while (seg + 1 < polyline.size() && cum[seg] < s) ++seg;
    const double len = cum[seg] - cum[seg - 1];
    const double t = len > 0 ? std::clamp((s - cum[seg - 1]) / len, 0.0, 1.0) : 0.0;
    out.push_back(polyline[seg - 1] * (1.0 - t) + polyline[seg] * t);
  }
  out.push_back(polyline.back());
  return out;
}

}  // namespace isoquad
