// Ring-by-ring turn of a corner-free disk's chart, by the sections' shapes.
#include "transport/ring_twist.h"

#include <algorithm>
#include <cmath>

#include "surface/square_map.h"
#include "transport/loop_map.h"

namespace isoquad::transport {

namespace {

constexpr int kRings = 8;     // rings enclosing 1/8 .. 7/8 of the region's area
constexpr int kSamples = 64;  // points per ring: 1/64 turn before the shift's refinement
constexpr int kPasses = 4;
constexpr double kSettled = 0.05;  // a shift below 1/20 sample (1/1280 turn) is no turn

// The radii (in the common domain) of the rings that enclose j / kRings of the reference
// region's area, j = 0 .. kRings: a disk map squeezes a deep region's far part into the centre
// (a cup's apex half into a small inner disk), so rings evenly spaced in r would all lie near the rim.
std::vector<double> equalAreaRadii(const RegionChart& ref) {
  std::vector<std::pair<double, double>> faces;  // (radius of the centroid's image, area)
  double total = 0;
  for (auto f : ref.disk->faces()) {
    Eigen::Vector2d c(0, 0);
    std::vector<Vec3> p;
    for (auto v : ref.disk->fv_range(f)) c += ref.uv[size_t(v.idx())], p.push_back(ref.disk->point(v));
    const double area = 0.5 * OpenMesh::cross(p[1] - p[0], p[2] - p[0]).norm();
    faces.push_back({(c / 3).norm(), area});
    total += area;
  }
  std::sort(faces.begin(), faces.end());
  std::vector<double> radius(kRings + 1, 1.0);
  radius[0] = 0;
  double sum = 0;
  int j = 1;
  for (const auto& [r, a] : faces) {
    sum += a;
    while (j < kRings && sum >= total * j / kRings) radius[size_t(j++)] = r;
  }
  return radius;
}

// The ring's points on the surface (the chart's own disk), centred; false when one has no image.
bool ringSamples(const RegionChart& c, double r, std::vector<Vec3>& out) {
  out.clear();
  Vec3 mean(0, 0, 0);
  for (int i = 0; i < kSamples; ++i) {
    const double a = 2 * M_PI * i / kSamples;
    auto p = c.locator->locate(Eigen::Vector2d(r * std::cos(a), r * std::sin(a)), 1e-9);
    if (!p) return false;
    out.push_back(position(*c.disk, p.value));
    mean += out.back();
  }
  mean /= double(kSamples);
  for (Vec3& x : out) x -= mean;
  return true;
}

// A ring's correspondence: per reference sample i (at angle 2 pi i / n of the domain), the
// angle (in samples, increasing, spanning n) of the instance point it goes to.
using RingMap = std::vector<double>;

RingMap identityRing() {
  RingMap m(kSamples);
  for (int i = 0; i < kSamples; ++i) m[size_t(i)] = i;
  return m;
}

// The angle (in samples) whose image under m is alpha: m inverted, piecewise linear, periodic.
double inverse(const RingMap& m, double alpha) {
  const double n = kSamples;
  double a = std::fmod(alpha - m[0], n);
  if (a < 0) a += n;
  a += m[0];  // in [m[0], m[0] + n)
  size_t i = size_t(std::upper_bound(m.begin(), m.end(), a) - m.begin()) - 1;
  const double lo = m[i], hi = i + 1 < m.size() ? m[i + 1] : m[0] + n;
  const double x = hi > lo ? (a - lo) / (hi - lo) : 0.0;
  return double(i) + x + (alpha - a);  // back to alpha's turn
}

// One pass: every ring's correspondence against the reference's, applied; false when none
// turned or the turn would flip a triangle.
bool twistOnce(const RegionChart& ref, RegionChart& inst, const std::vector<double>& radius, RingTwistReport& rep) {
  std::vector<RingMap> ring(kRings + 1, identityRing());  // the rim (ring kRings) stays
  std::vector<char> told(kRings + 1, 0);
  std::vector<double> turn(kRings + 1, 0.0);  // each ring's mean turn (radians)
  std::vector<Vec3> a, b;
  bool any = false;
  for (int j = 1; j < kRings; ++j) {
    const double r = radius[size_t(j)];
    if (!(r > 0 && r < 1) || !ringSamples(ref, r, a) || !ringSamples(inst, r, b)) continue;
    // Instance sample i + shift is where reference sample i should go.
    double w = 0;
    const double shift = alignShift(b, a, 0.0, &w);
    told[size_t(j)] = w > 0;
    if (!(w > 0)) continue;
    // The turn varies round the ring as the section's shape tells (curveCorrespondence), in the
    // proportion the shape decided.
    const std::vector<double> c = curveCorrespondence(b, a, shift);
    RingMap& m = ring[size_t(j)];
    for (int i = 0; i < kSamples; ++i) m[size_t(i)] = i + shift + w * (c[size_t(i)] - (i + shift));
    turn[size_t(j)] = 2 * M_PI * shift / kSamples;
    any = any || std::abs(shift) > kSettled;
  }
  if (!any) return false;
  // A ring whose shape tells nothing (a near-round one towards a pole) turns with the ring
  // outside it, once some ring outside told a turn: a cap turns as a whole, it is not sheared
  // against the ring that told. Inside the first ring, the first ring's map.
  bool outer_told = false;
  for (int j = kRings - 1; j >= 1; --j) {
    if (told[size_t(j)]) outer_told = true;
    else if (outer_told) ring[size_t(j)] = ring[size_t(j + 1)], turn[size_t(j)] = turn[size_t(j + 1)];
  }
  ring[0] = ring[1];
  // Each instance vertex at domain angle alpha (in samples) takes the angle whose image it is,
  // the backward turns of the two rings round it blended linearly in r.
  std::vector<Eigen::Vector2d> uv = inst.uv;
  for (size_t v = 0; v < uv.size(); ++v) {
    const double r = uv[v].norm();
    if (!(r > 0)) continue;
    const double alpha = std::atan2(uv[v][1], uv[v][0]) / (2 * M_PI) * kSamples;
    size_t j = size_t(std::upper_bound(radius.begin(), radius.end(), r) - radius.begin());
    j = std::clamp<size_t>(j, 1, size_t(kRings));
    const double span = radius[j] - radius[j - 1];
    const double x = span > 0 ? std::clamp((r - radius[j - 1]) / span, 0.0, 1.0) : 0.0;
    const double back = (1 - x) * (alpha - inverse(ring[j - 1], alpha)) + x * (alpha - inverse(ring[j], alpha));
    const double theta = (alpha - back) / kSamples * 2 * M_PI;
    uv[v] = Eigen::Vector2d(r * std::cos(theta), r * std::sin(theta));
  }
  if (!flipped_faces(*inst.disk, uv, false).empty()) return false;
  inst.uv = std::move(uv);
  inst.locator = std::make_unique<UvLocator>(*inst.disk, inst.uv);
  for (size_t j = 0; j < turn.size(); ++j) rep.turn[j] += turn[j];
  return true;
}

}  // namespace

RingTwistReport twistRings(const RegionChart& ref, RegionChart& inst) {
  RingTwistReport rep;
  rep.turn.assign(kRings + 1, 0.0);
  const std::vector<double> radius = equalAreaRadii(ref);
  // A ring whose shape told a turn only in part (alignShift blends by how clearly) is asked again.
  for (int pass = 0; pass < kPasses && twistOnce(ref, inst, radius, rep); ++pass) rep.applied = true;
  for (double t : rep.turn) rep.max_turn = std::max(rep.max_turn, std::abs(t) / (2 * M_PI));
  return rep;
}

}  // namespace isoquad::transport
