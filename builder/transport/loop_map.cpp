// Loop correspondences: anchors, rotation by position or shape, arc length between anchors.
#include "transport/loop_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Dense>

namespace isoquad::transport {

using OpenMesh::VertexHandle;

namespace {

constexpr int kSamples = 128;  // shape samples per loop: a rotation resolution of 1/128 turn before refinement

double mod(double x, double period) {
  x = std::fmod(x, period);
  return x < 0 ? x + period : x;
}

Vec3 positionAt(const TriMesh& mesh, const LoopParam& loop, double s) {
  return position(mesh, pointAt(mesh, loop, s));
}

// Piecewise linear through anchors a -> b on loops of lengths la, lb (a sorted ascending, b
// cyclically increasing); one anchor: a rotation.
double through(const std::vector<double>& a, const std::vector<double>& b, double la, double lb, double x) {
  if (a.size() == 1) return mod(b[0] + mod(x - a[0], la) / la * lb, lb);
  const size_t n = a.size();
  for (size_t j = 0; j < n; ++j) {
    const double span_a = j + 1 < n ? a[j + 1] - a[j] : mod(a[0] - a[j], la) == 0 ? la : mod(a[0] - a[j], la);
    const double d = mod(x - a[j], la);
    if (d < span_a || j + 1 == n) {
      const double span_b = mod(b[(j + 1) % n] - b[j], lb);
      return mod(b[j] + (span_a > 0 ? d / span_a : 0) * (span_b == 0 ? lb : span_b), lb);
    }
  }
  return x;
}

}  // namespace

std::vector<LoopAnchors> referenceAnchors(const RegionSet& s, const std::vector<std::vector<CutPath>>& paths) {
  std::vector<LoopAnchors> out(s.params.size());
  for (size_t k = 0; k < s.params.size(); ++k) {
    const LoopParam& P = s.params[k];
    for (size_t c = 0; c < P.corners.size(); ++c)
      out[k].push_back({P.s[size_t(P.corners[c])], P.vertices[size_t(P.corners[c])], int(c)});
  }
  // A cut end anchors every loop through its vertex, not only the loop its path ends on: loops
  // that share a sharp curve (a face's outline and a side face's) then place every point of that
  // curve alike, and a layout node on it is where the arcs of both regions reach it.
  for (const auto& region : paths)
    for (const CutPath& p : region)
      for (int v : {p.start, p.end})
        for (size_t k = 0; k < s.params.size(); ++k) {
          const LoopParam& P = s.params[k];
          const auto at = P.at.find(v);
          if (at == P.at.end()) continue;
          auto& A = out[k];
          if (std::none_of(A.begin(), A.end(), [&](const LoopAnchor& x) { return x.vertex == v; })) A.push_back({P.s[size_t(at->second)], v, -1});
        }
  for (auto& A : out) std::sort(A.begin(), A.end(), [](const LoopAnchor& x, const LoopAnchor& y) { return x.s < y.s; });
  return out;
}

std::optional<PartAffine> partAffine(const std::vector<std::pair<Vec3, Vec3>>& corners) {
  const size_t n = corners.size();
  if (n < 4) return std::nullopt;
  Eigen::MatrixXd X(n, 3), Y(n, 3);
  for (size_t i = 0; i < n; ++i) {
    const auto& [x, y] = corners[i];
    X.row(Eigen::Index(i)) << x[0], x[1], x[2];
    Y.row(Eigen::Index(i)) << y[0], y[1], y[2];
  }
  // Fitted about the centroids: columns of one unit (lengths), so the solver's pivoting and the
  // result do not depend on the length unit (a column of ones beside them would).
  const Eigen::RowVector3d cx = X.colwise().mean(), cy = Y.colwise().mean();
  X.rowwise() -= cx, Y.rowwise() -= cy;
  // The corners must span space (not all in one plane): else the map is not determined.
  const Eigen::Vector3d sv = Eigen::JacobiSVD<Eigen::MatrixXd>(X).singularValues();
  if (!(sv[2] > 1e-3 * sv[0])) return std::nullopt;
  PartAffine out;
  const Eigen::Matrix3d L = X.colPivHouseholderQr().solve(Y);  // row form: y - cy = (x - cx) L
  out.map.topRows<3>() = L;
  out.map.row(3) = cy - cx * L;
  return out;
}

std::vector<Vec3> loopSamples(const TriMesh& mesh, const LoopParam& loop, Vec3* centre) {
  std::vector<Vec3> out;
  Vec3 mean(0, 0, 0);
  for (int i = 0; i < kSamples; ++i) out.push_back(positionAt(mesh, loop, loop.length * i / kSamples)), mean += out.back();
  mean /= double(kSamples);
  if (centre) *centre = mean;
  for (Vec3& p : out) p -= mean;
  return out;
}

namespace {

// Parabola through three neighbouring costs: the offset of its minimum from the middle one, so a
// rotation moves continuously with the shape.
double parabolaOffset(const std::vector<double>& cost, int k) {
  const int n = int(cost.size());
  const double cm = cost[size_t((k + n - 1) % n)], c0 = cost[size_t(k)], cp = cost[size_t((k + 1) % n)];
  const double den = cm - 2 * c0 + cp;
  return den > 0 ? std::clamp(0.5 * (cm - cp) / den, -0.5, 0.5) : 0.0;
}

// The plane's normal of a centred closed polyline, oriented by its sense of traversal.
Vec3 loopNormal(const std::vector<Vec3>& p) {
  Vec3 n(0, 0, 0);
  for (size_t i = 0; i < p.size(); ++i) n += OpenMesh::cross(p[i], p[(i + 1) % p.size()]);
  const double l = n.norm();
  return l > 0 ? n / l : Vec3(0, 0, 1);
}

// The rotation taking unit vector a onto unit vector b (Rodrigues), applied to x.
Vec3 turnOnto(const Vec3& a, const Vec3& b, const Vec3& x) {
  const Vec3 axis = OpenMesh::cross(a, b);
  const double s = axis.norm(), c = OpenMesh::dot(a, b);
  if (s < 1e-12) {
    if (c > 0) return x;
    // opposite: half a turn about any axis perpendicular to a
    Vec3 u = std::abs(a[0]) < 0.9 ? OpenMesh::cross(a, Vec3(1, 0, 0)) : OpenMesh::cross(a, Vec3(0, 1, 0));
    u.normalize();
    return u * (2 * OpenMesh::dot(u, x)) - x;
  }
  const Vec3 k = axis / s;
  return x * c + OpenMesh::cross(k, x) * s + k * (OpenMesh::dot(k, x) * (1 - c));
}

}  // namespace

namespace {

// The best rotation about `normal` and scale that fit curve y, read from sample i + shift
// (fractional: between samples, on the chord), onto ref's sample i (similarity Procrustes), the
// parts along the normal matched alongside (a saddle-shaped loop keeps its heights).
struct SimilarityFit {
  double angle = 0, scale = 0;
  double residual = 0;  // |ref|^2 - fit^2 / |y|^2
};

SimilarityFit fitAt(const std::vector<Vec3>& y, const std::vector<Vec3>& ref, const Vec3& normal, double shift) {
  const int n = int(ref.size());
  const double base = std::floor(shift), f = shift - base;
  double c = 0, s = 0, along = 0, ref_sq = 0, y_sq = 0;
  for (int i = 0; i < n; ++i) {
    const int j = int(mod(i + base, double(n)));
    const Vec3 a = y[size_t(j)] * (1 - f) + y[size_t((j + 1) % n)] * f;
    const Vec3& b = ref[size_t(i)];
    const double az = OpenMesh::dot(a, normal), bz = OpenMesh::dot(b, normal);
    c += OpenMesh::dot(a, b) - az * bz;
    s += OpenMesh::dot(normal, OpenMesh::cross(a, b));
    along += az * bz;
    ref_sq += b.sqrnorm(), y_sq += a.sqrnorm();
  }
  const double fit = std::hypot(c, s) + along;
  SimilarityFit out;
  out.residual = ref_sq;
  if (!(y_sq > 0 && fit > 0)) return out;
  out.angle = std::atan2(s, c), out.scale = fit / y_sq;
  out.residual = std::max(0.0, ref_sq - fit * fit / y_sq);
  return out;
}

double shapeResidual(const std::vector<Vec3>& y, const std::vector<Vec3>& ref, const Vec3& normal, double shift) {
  return fitAt(y, ref, normal, shift).residual;
}

// y turned from its own plane onto ref's (their normals by the sense of traversal); `normal`
// receives ref's.
std::vector<Vec3> inPlaneOf(const std::vector<Vec3>& y, const std::vector<Vec3>& ref, Vec3& normal) {
  normal = loopNormal(ref);
  const Vec3 ny = loopNormal(y);
  std::vector<Vec3> t(y.size());
  for (size_t i = 0; i < y.size(); ++i) t[i] = turnOnto(ny, normal, y[i]);
  return t;
}

}  // namespace

double alignShift(const std::vector<Vec3>& y, const std::vector<Vec3>& ref_samples, double fallback, double* told) {
  if (told) *told = 0;
  const int n = int(ref_samples.size());
  if (n < 3 || int(y.size()) != n) return fallback;
  // By shape: per shift, the instance curve turned (its plane onto the reference's, then about the
  // normal) and scaled to fit best; the residual says how well that shift explains the curve's
  // shape. An elliptic or lobed curve that turned with the part (a twisting section) fits only
  // where its material points meet again.
  Vec3 nr;
  const std::vector<Vec3> t = inPlaneOf(y, ref_samples, nr);
  double ref_sq = 0;
  for (const Vec3& x : ref_samples) ref_sq += x.sqrnorm();
  std::vector<double> shape(size_t(n), 0.0);
  for (int k = 0; k < n; ++k) shape[size_t(k)] = shapeResidual(t, ref_samples, nr, k);
  // What is no evidence: a misfit below what the reference shows against itself a quarter of a
  // sample off (the resolution of a shift read between samples), and the instance's residual at
  // its fallback read at the fallback's fractional shift (a regular polygon's symmetric fits lie
  // between samples).
  const double noise = std::max(shapeResidual(ref_samples, ref_samples, nr, 0.25), 1e-15 * ref_sq);
  const double at_fallback = shapeResidual(t, ref_samples, nr, fallback);
  // The shape's minimum in whose basin the fallback lies (downhill from it): the part turned by
  // less than the curve's symmetry allows to tell (an ellipse's basins span half a turn, a
  // k-lobed curve's 1/k); a better fit in another basin is another lobe of the same shape, or
  // noise (a near-round curve's bumps), never a reason to turn further.
  int k_shape = int(std::lround(mod(fallback, double(n)))) % n;
  for (;;) {
    const int lo = (k_shape + n - 1) % n, hi = (k_shape + 1) % n;
    const int next = shape[size_t(lo)] < shape[size_t(hi)] ? lo : hi;
    if (!(shape[size_t(next)] < shape[size_t(k_shape)])) break;
    k_shape = next;
  }
  const double by_shape = k_shape + parabolaOffset(shape, k_shape);
  const double best = std::max(shapeResidual(t, ref_samples, nr, by_shape), noise);
  // How much better the shape fits there than at the fallback: not at all below 1.5 times (a
  // round curve: the triangulations' noise), fully from twice, in proportion between (so the
  // shift changes continuously over a family).
  constexpr double kFrom = 1.5, kClear = 2.0;
  const double w = std::clamp((at_fallback / best - kFrom) / (kClear - kFrom), 0.0, 1.0);
  if (!(w > 0)) return fallback;
  if (told) *told = w;
  const double d = mod(by_shape - fallback + 0.5 * n, double(n)) - 0.5 * n;
  return fallback + w * d;
}

std::vector<double> curveCorrespondence(const std::vector<Vec3>& y, const std::vector<Vec3>& ref_samples, double shift) {
  const int n = int(ref_samples.size());
  std::vector<double> uniform(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) uniform[size_t(i)] = i + shift;
  if (n < 8 || int(y.size()) != n) return uniform;
  // y turned onto the reference's plane, then about its normal and scaled as the fit at `shift`.
  Vec3 nr;
  std::vector<Vec3> t = inPlaneOf(y, ref_samples, nr);
  const SimilarityFit fit = fitAt(t, ref_samples, nr, shift);
  if (!(fit.scale > 0)) return uniform;
  const double cp = std::cos(fit.angle), sp = std::sin(fit.angle);
  for (Vec3& x : t) x = (x * cp + OpenMesh::cross(nr, x) * sp + nr * (OpenMesh::dot(nr, x) * (1 - cp))) * fit.scale;
  // Each reference sample's nearest point on that curve, searched within a quarter of the curve
  // of where the uniform shift puts it (so no sample jumps to the far side of a thin curve).
  std::vector<double> d(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const Vec3& b = ref_samples[size_t(i)];
    double best = std::numeric_limits<double>::infinity(), at = 0;
    for (int k = -n / 4; k < n / 4; ++k) {
      const double x0 = std::floor(i + shift) + k;
      const Vec3& p = t[size_t(int(mod(x0, double(n))))];
      const Vec3& q = t[size_t(int(mod(x0 + 1, double(n))))];
      const double len2 = (q - p).sqrnorm();
      const double u = len2 > 0 ? std::clamp(OpenMesh::dot(b - p, q - p) / len2, 0.0, 1.0) : 0.0;
      const double e = (p + (q - p) * u - b).sqrnorm();
      if (e < best) best = e, at = x0 + u;
    }
    d[size_t(i)] = at - (i + shift);
  }
  // Smoothed to its first two harmonics round the curve: a squeezed section that turns moves its
  // points by angles that vary as cos 2 theta; finer wiggles are the triangulations' noise.
  std::vector<double> out(static_cast<size_t>(n));
  double a0 = 0, ca[3] = {0, 0, 0}, sa[3] = {0, 0, 0};
  for (int i = 0; i < n; ++i) {
    const double th = 2 * M_PI * i / n;
    a0 += d[size_t(i)] / n;
    for (int m = 1; m <= 2; ++m) ca[m] += 2 * d[size_t(i)] * std::cos(m * th) / n, sa[m] += 2 * d[size_t(i)] * std::sin(m * th) / n;
  }
  for (int i = 0; i < n; ++i) {
    const double th = 2 * M_PI * i / n;
    double v = a0;
    for (int m = 1; m <= 2; ++m) v += ca[m] * std::cos(m * th) + sa[m] * std::sin(m * th);
    out[size_t(i)] = i + shift + v;
  }
  // Kept in order round the curve, else the uniform shift.
  for (int i = 0; i < n; ++i) {
    const double next = i + 1 < n ? out[size_t(i + 1)] : out[0] + n;
    if (!(next > out[size_t(i)])) return uniform;
  }
  return out;
}

double alignLoop(const TriMesh& instance, const LoopParam& inst, const std::vector<Vec3>& ref_samples, bool by_shape) {
  const auto y = loopSamples(instance, inst);
  const int n = kSamples;
  // By position: the shift that puts every point nearest its reference point, i.e. the loop keeps
  // its world directions. Right for a round loop (its shape tells nothing) on a part that does
  // not turn; a loop whose shape tells its turn follows it (alignShift).
  std::vector<double> cost(size_t(n), 0.0);
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < n; ++i) cost[size_t(k)] += (y[size_t((i + k) % n)] - ref_samples[size_t(i)]).sqrnorm();
  const int k_world = int(std::min_element(cost.begin(), cost.end()) - cost.begin());
  const double world = k_world + parabolaOffset(cost, k_world);
  return mod((by_shape ? alignShift(y, ref_samples, world) : world) / n, 1.0);
}

namespace {

// The point of the instance loop nearest x; returns its arc length.
double nearestOnLoop(const TriMesh& mesh, const LoopParam& loop, const Vec3& x) {
  const size_t n = loop.vertices.size();
  double best = 0, best_d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < n; ++i) {
    const Vec3 a = mesh.point(VertexHandle(loop.vertices[i])), b = mesh.point(VertexHandle(loop.vertices[(i + 1) % n]));
    const double len = (b - a).norm();
    const double t = len > 0 ? std::clamp(OpenMesh::dot(x - a, b - a) / (len * len), 0.0, 1.0) : 0.0;
    const double d = (a + (b - a) * t - x).sqrnorm();
    if (d < best_d) best_d = d, best = mod(loop.s[i] + t * len, loop.length);
  }
  return best;
}

// Whether the instance arc lengths s run once round the loop, in order.
bool runsRoundInOrder(const std::vector<double>& s, double length) {
  double total = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    const double d = mod(s[(i + 1) % s.size()] - s[i], length);
    if (!(d > 0) || d > 0.5 * length) return false;
    total += d;
  }
  return std::abs(total - length) <= 1e-9 * length;
}

// A corner-free loop's correspondence at its reference samples from the part's affine map: each
// sample's image under it, on the nearest point of the instance loop, blended with `start` (the
// rotation's arc-length correspondence) by how well the map explains the loop: fully while its
// images lie within 1 % of the loop's size of the loop (RMS, against the RMS radius), not at all
// from 2 %, in proportion between (so the correspondence changes continuously over a family).
// Under an affine change of the part (a circle becoming an ellipse) this is exact, where a rotation and arc
// length are not, and the loop's own shape cannot tell it (a circle's image is the same ellipse
// however the circle turned); a hole that moves on its own is not explained and keeps `start`.
// Returns the samples' instance arc lengths (empty when not in order) and the weight.
std::pair<std::vector<double>, double> correspondenceFromPart(const TriMesh& instance, const LoopParam& inst, const std::vector<Vec3>& ref_samples,
                                                              const Vec3& centre, const PartAffine* part, const std::vector<double>& start) {
  if (!part) return {{}, 0.0};
  std::vector<double> s;
  double off = 0;
  for (const Vec3& x : ref_samples) {
    const Eigen::RowVector3d b = Eigen::RowVector4d(x[0] + centre[0], x[1] + centre[1], x[2] + centre[2], 1.0) * part->map;
    const Vec3 y(b[0], b[1], b[2]);
    s.push_back(nearestOnLoop(instance, inst, y));
    off += (positionAt(instance, inst, s.back()) - y).sqrnorm();
  }
  double size = 0;
  for (const Vec3& x : ref_samples) size += x.sqrnorm();
  constexpr double kExplained = 0.01;  // the map puts the loop within 1 % of its size (RMS): trusted fully; from 2 %: not at all
  const double w = size > 0 ? std::clamp(2.0 - std::sqrt(off / size) / kExplained, 0.0, 1.0) : 0.0;
  if (!(w > 0) || !runsRoundInOrder(s, inst.length)) return {{}, 0.0};
  for (size_t i = 0; i < s.size(); ++i) {
    const double d = mod(s[i] - start[i] + 0.5 * inst.length, inst.length) - 0.5 * inst.length;
    s[i] = mod(start[i] + w * d, inst.length);
  }
  if (!runsRoundInOrder(s, inst.length)) return {{}, 0.0};
  return {s, w};
}

}  // namespace

double LoopMap::toInstance(double s) const { return through(ref_s, inst_s, ref_length, inst_length, s); }
double LoopMap::toReference(double s) const { return through(back_from, back_to, inst_length, ref_length, s); }
int LoopMap::instanceVertex(int reference_vertex) const {
  auto it = vertex.find(reference_vertex);
  return it == vertex.end() ? -1 : it->second;
}

namespace {

// The inverse's anchors: the same construction with the roles swapped, sorted by instance arc length.
LoopMap withInverse(LoopMap m) {
  std::vector<size_t> order(m.inst_s.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return m.inst_s[a] < m.inst_s[b]; });
  m.back_from.clear(), m.back_to.clear();
  for (size_t i : order) m.back_from.push_back(m.inst_s[i]), m.back_to.push_back(m.ref_s[i]);
  return m;
}

}  // namespace

Result<LoopMap> mapLoop(const TriMesh& instance, const LoopParam& ref, const LoopParam& inst, const LoopAnchors& anchors,
                        const std::vector<Vec3>& ref_samples, const Vec3& ref_centre, const PartAffine* part, bool by_shape) {
  using R = Result<LoopMap>;
  LoopMap m;
  m.ref_length = ref.length, m.inst_length = inst.length;
  if (ref.corners.size() != inst.corners.size())
    return R::failure(std::to_string(inst.corners.size()) + " corners, the reference's loop has " + std::to_string(ref.corners.size()));
  // The first correspondence: through the corners, or a rotation.
  m.exact_images = !ref.corners.empty();
  LoopMap first = m;
  if (!ref.corners.empty()) {
    for (size_t c = 0; c < ref.corners.size(); ++c)
      first.ref_s.push_back(ref.s[size_t(ref.corners[c])]), first.inst_s.push_back(inst.s[size_t(inst.corners[c])]);
  } else {
    m.rotation = alignLoop(instance, inst, ref_samples, by_shape);
    first.ref_s = {0.0};
    first.inst_s = {m.rotation * inst.length};
    {
      std::vector<double> start;
      for (size_t i = 0; i < ref_samples.size(); ++i) start.push_back(mod((m.rotation + double(i) / double(ref_samples.size())) * inst.length, inst.length));
      const auto [fitted, weight] = correspondenceFromPart(instance, inst, ref_samples, ref_centre, part, start);
      if (!fitted.empty()) {
        first.ref_s.clear(), first.inst_s = fitted;
        for (size_t i = 0; i < fitted.size(); ++i) first.ref_s.push_back(ref.length * double(i) / double(fitted.size()));
        m.rotation = fitted.front() / inst.length;
        m.exact_images = weight >= 1;
      }
    }
  }
  if (anchors.empty()) {
    first.rotation = m.rotation;
    return R::success(withInverse(std::move(first)));
  }
  // Anchors: corners exactly, cut ends at the instance vertex nearest their first image.
  for (const LoopAnchor& a : anchors) {
    int iv;
    if (a.corner >= 0) {
      iv = int(inst.corners[size_t(a.corner)]);
    } else {
      const double s = first.toInstance(a.s);
      m.cut_end_image.push_back(s);
      size_t j = size_t(std::upper_bound(inst.s.begin(), inst.s.end(), s) - inst.s.begin()) - 1;
      const double next = j + 1 < inst.s.size() ? inst.s[j + 1] : inst.length;
      iv = int(s - inst.s[j] <= next - s ? j : (j + 1) % inst.s.size());
    }
    m.ref_s.push_back(a.s);
    m.inst_s.push_back(inst.s[size_t(iv)]);
    m.vertex[a.vertex] = inst.vertices[size_t(iv)];
  }
  // A corner-free loop keeps its fitted correspondence between the cut ends: walking round from
  // an anchor by reference arc length, a sample joins when its instance point comes after the
  // last point kept and before the next anchor's (the anchors took their nearest vertices).
  if (ref.corners.empty() && first.ref_s.size() > 1 && !m.ref_s.empty()) {
    struct Pair { double ref, inst; bool anchor; };
    std::vector<Pair> all;
    for (size_t i = 0; i < m.ref_s.size(); ++i) all.push_back({m.ref_s[i], m.inst_s[i], true});
    for (size_t i = 0; i < first.ref_s.size(); ++i)  // not at an anchor's own place: the anchor is what holds there
      if (std::none_of(m.ref_s.begin(), m.ref_s.end(), [&](double a) { return std::abs(mod(first.ref_s[i] - a + 0.5 * ref.length, ref.length) - 0.5 * ref.length) < 1e-9 * ref.length; }))
        all.push_back({first.ref_s[i], first.inst_s[i], false});
    std::sort(all.begin(), all.end(), [](const Pair& a, const Pair& b) { return a.ref < b.ref; });
    const auto start = std::find_if(all.begin(), all.end(), [](const Pair& p) { return p.anchor; });
    std::rotate(all.begin(), start, all.end());
    const double gap = 1e-6 * inst.length, origin = all.front().inst;
    auto offset = [&](double y) { return mod(y - origin, inst.length); };
    // the offset of the next anchor after each entry (the first anchor again, a turn on, at the end)
    std::vector<double> next_anchor(all.size(), inst.length);
    for (size_t i = all.size() - 1; i > 0; --i) next_anchor[i - 1] = all[i].anchor ? offset(all[i].inst) : next_anchor[i];
    std::vector<Pair> kept;
    double last = -1;
    for (size_t i = 0; i < all.size(); ++i) {
      const double o = i == 0 ? 0.0 : offset(all[i].inst);
      if (!all[i].anchor && (o <= last + gap || o >= next_anchor[i] - gap)) continue;
      kept.push_back(all[i]);
      last = o;
    }
    std::sort(kept.begin(), kept.end(), [](const Pair& a, const Pair& b) { return a.ref < b.ref; });
    m.ref_s.clear(), m.inst_s.clear();
    for (const Pair& p : kept) m.ref_s.push_back(p.ref), m.inst_s.push_back(p.inst);
  }
  double turn = 0;
  const size_t n = m.inst_s.size();
  for (size_t j = 0; j < n && n > 1; ++j) {
    const double d = mod(m.inst_s[(j + 1) % n] - m.inst_s[j], inst.length);
    if (d <= 0) return R::failure("two of its anchors (corners, cut ends) fall on one instance vertex: the instance's loop is too coarse");
    turn += d;
  }
  if (n > 1 && std::abs(turn - inst.length) > 1e-9 * inst.length)
    return R::failure("its anchors (corners, cut ends) lie in another order on the instance");
  return R::success(withInverse(std::move(m)));
}

}  // namespace isoquad::transport
