#include "quads/family_checks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace isoquad {
namespace {

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

template <size_t N>
std::string face(const std::array<uint32_t, N>& f) {
  std::string s = "(";
  for (size_t k = 0; k < N; ++k) s += (k ? " " : "") + std::to_string(f[k]);
  return s + ")";
}

template <class Faces>
std::optional<std::string> firstFaceDifference(const Faces& ref, const Faces& other,
                                               const char* what) {
  if (ref.size() != other.size())
    return std::to_string(other.size()) + " " + what + "s, the reference has " +
           std::to_string(ref.size());
  for (size_t i = 0; i < ref.size(); ++i)
    if (ref[i] != other[i])
      return std::string(what) + " " + std::to_string(i) + " is " + face(other[i]) +
             ", the reference's is " + face(ref[i]);
  return std::nullopt;
}

}  // namespace

std::optional<std::string> firstConnectivityDifference(const std::vector<const QuadMesh*>& meshes,
                                                       const std::vector<std::string>& names) {
  for (size_t m = 1; m < meshes.size(); ++m) {
    const QuadMesh &ref = *meshes[0], &other = *meshes[m];
    const std::string name = m < names.size() ? names[m] : "instance " + std::to_string(m);
    const std::string ref_name = !names.empty() ? names[0] : "instance 0";
    std::optional<std::string> diff;
    if (ref.positions.size() != other.positions.size())
      diff = std::to_string(other.positions.size()) + " vertices, the reference has " +
             std::to_string(ref.positions.size());
    if (!diff) diff = firstFaceDifference(ref.quads, other.quads, "quad");
    if (!diff) diff = firstFaceDifference(ref.triangles, other.triangles, "triangle");
    if (diff) return name + ": connectivity differs from " + ref_name + ": " + *diff;
  }
  return std::nullopt;
}

double meanEdgeLength(const QuadMesh& mesh) {
  std::vector<uint64_t> edges;
  edges.reserve(4 * mesh.quads.size() + 3 * mesh.triangles.size());
  auto add = [&](uint32_t a, uint32_t b) {
    uint64_t lo = std::min(a, b), hi = std::max(a, b);
    edges.push_back((lo << 32) | hi);
  };
  for (const auto& q : mesh.quads)
    for (int k = 0; k < 4; ++k) add(q[k], q[(k + 1) % 4]);
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) add(t[k], t[(k + 1) % 3]);
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  double sum = 0;
  for (uint64_t e : edges)
    sum += distance(mesh.positions.at(e >> 32), mesh.positions.at(e & 0xffffffffu));
  return edges.empty() ? 0.0 : sum / double(edges.size());
}

LandmarkDrift landmarkDrift(const std::vector<const QuadMesh*>& meshes,
                            const std::vector<std::vector<std::array<double, 3>>>& landmarks,
                            size_t reference) {
  if (meshes.empty() || landmarks.size() != meshes.size() || reference >= meshes.size())
    throw std::invalid_argument("landmarkDrift: need one landmark list per mesh and a valid reference");
  const size_t L = landmarks[reference].size();
  for (size_t i = 0; i < meshes.size(); ++i) {
    if (landmarks[i].size() != L)
      throw std::invalid_argument("landmarkDrift: instance " + std::to_string(i) + " has " +
                                  std::to_string(landmarks[i].size()) + " landmarks, the reference " +
                                  std::to_string(L));
    if (meshes[i]->positions.size() != meshes[reference]->positions.size())
      throw std::invalid_argument("landmarkDrift: instance " + std::to_string(i) +
                                  " has a different vertex count than the reference");
  }
  LandmarkDrift r;
  const QuadMesh& ref = *meshes[reference];
  if (ref.positions.empty()) throw std::invalid_argument("landmarkDrift: empty reference mesh");
  for (const auto& p : landmarks[reference]) {
    uint32_t best = 0;
    double best_d = std::numeric_limits<double>::max();
    for (uint32_t v = 0; v < ref.positions.size(); ++v) {
      double d = distance(ref.positions[v], p);
      if (d < best_d) best_d = d, best = v;
    }
    r.vertex.push_back(best);
  }
  double sum = 0;
  size_t count = 0;
  r.drift.resize(meshes.size());
  for (size_t i = 0; i < meshes.size(); ++i) {
    const double h = meanEdgeLength(*meshes[i]);
    for (size_t l = 0; l < L; ++l) {
      double d = distance(meshes[i]->positions[r.vertex[l]], landmarks[i][l]);
      d = h > 0 ? d / h : d;
      r.drift[i].push_back(d);
      sum += d;
      ++count;
      if (d > r.max) r.max = d, r.worst_instance = i, r.worst_landmark = l;
    }
  }
  r.mean = count ? sum / double(count) : 0.0;
  return r;
}

}  // namespace isoquad
