// Loop correspondences: anchors, rotation by shape alignment, arc length between anchors.
#include "transport/loop_map.h"

#include <algorithm>
#include <cmath>
#include <string>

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
  for (const auto& region : paths)
    for (const CutPath& p : region)
      for (auto [k, v] : {std::pair{p.from, p.start}, std::pair{p.to, p.end}}) {
        const LoopParam& P = s.params[size_t(k)];
        auto& A = out[size_t(k)];
        if (std::none_of(A.begin(), A.end(), [&](const LoopAnchor& x) { return x.vertex == v; }))
          A.push_back({P.s[size_t(P.at.at(v))], v, -1});
      }
  for (auto& A : out) std::sort(A.begin(), A.end(), [](const LoopAnchor& x, const LoopAnchor& y) { return x.s < y.s; });
  return out;
}

std::vector<Vec3> loopSamples(const TriMesh& mesh, const LoopParam& loop) {
  std::vector<Vec3> out;
  Vec3 mean(0, 0, 0);
  for (int i = 0; i < kSamples; ++i) out.push_back(positionAt(mesh, loop, loop.length * i / kSamples)), mean += out.back();
  mean /= double(kSamples);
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
                        const std::vector<Vec3>& ref_samples, const double* rotation) {
  using R = Result<LoopMap>;
  LoopMap m;
  m.ref_length = ref.length, m.inst_length = inst.length;
  if (ref.corners.size() != inst.corners.size())
    return R::failure(std::to_string(inst.corners.size()) + " corners, the reference's loop has " + std::to_string(ref.corners.size()));
  // The first correspondence: through the corners, or a rotation.
  LoopMap first = m;
  if (!ref.corners.empty()) {
    for (size_t c = 0; c < ref.corners.size(); ++c)
      first.ref_s.push_back(ref.s[size_t(ref.corners[c])]), first.inst_s.push_back(inst.s[size_t(inst.corners[c])]);
  } else {
    m.rotation = rotation ? *rotation : alignLoop(instance, inst, ref_samples);
    first.ref_s = {0.0};
    first.inst_s = {m.rotation * inst.length};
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
      size_t j = size_t(std::upper_bound(inst.s.begin(), inst.s.end(), s) - inst.s.begin()) - 1;
      const double next = j + 1 < inst.s.size() ? inst.s[j + 1] : inst.length;
      iv = int(s - inst.s[j] <= next - s ? j : (j + 1) % inst.s.size());
    }
    m.ref_s.push_back(a.s);
    m.inst_s.push_back(inst.s[size_t(iv)]);
    m.vertex[a.vertex] = inst.vertices[size_t(iv)];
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
