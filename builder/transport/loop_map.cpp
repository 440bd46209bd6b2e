// Loop correspondences: anchors, rotation by shape alignment, arc length between anchors.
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

double alignLoop(const TriMesh& instance, const LoopParam& inst, const std::vector<Vec3>& ref_samples) {
  const auto y = loopSamples(instance, inst);
  std::vector<double> cost(kSamples, 0.0);
  for (int k = 0; k < kSamples; ++k)
    for (int i = 0; i < kSamples; ++i) cost[size_t(k)] += (y[size_t((i + k) % kSamples)] - ref_samples[size_t(i)]).sqrnorm();
  const int k = int(std::min_element(cost.begin(), cost.end()) - cost.begin());
  // Parabola through the neighbours: the rotation moves continuously with the shape.
  const double cm = cost[size_t((k + kSamples - 1) % kSamples)], c0 = cost[size_t(k)], cp = cost[size_t((k + 1) % kSamples)];
  const double den = cm - 2 * c0 + cp;
  const double off = den > 0 ? std::clamp(0.5 * (cm - cp) / den, -0.5, 0.5) : 0.0;
  return mod((k + off) / kSamples, 1.0);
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
                        const std::vector<Vec3>& ref_samples, const Vec3& ref_centre, const PartAffine* part) {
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
    m.rotation = alignLoop(instance, inst, ref_samples);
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
