#include "rom/snapshots.h"

#include <stdexcept>

#include "quads/quad_mesh_io.h"

namespace isoquad::rom {
namespace {

template <size_t K>
std::string faceText(const std::array<uint32_t, K>& f) {
  std::string s = "(";
  for (size_t i = 0; i < K; ++i) s += (i ? "," : "") + std::to_string(f[i]);
  return s + ")";
}

}  // namespace

std::string connectivityDifference(const QuadMesh& reference, const QuadMesh& mesh) {
  if (mesh.positions.size() != reference.positions.size())
    return "has " + std::to_string(mesh.positions.size()) + " vertices, the first instance " +
           std::to_string(reference.positions.size());
  if (mesh.quads.size() != reference.quads.size())
    return "has " + std::to_string(mesh.quads.size()) + " quads, the first instance " +
           std::to_string(reference.quads.size());
  if (mesh.triangles.size() != reference.triangles.size())
    return "has " + std::to_string(mesh.triangles.size()) + " triangles, the first instance " +
           std::to_string(reference.triangles.size());
  for (size_t f = 0; f < mesh.quads.size(); ++f)
    if (mesh.quads[f] != reference.quads[f])
      return "quad " + std::to_string(f) + " is " + faceText(mesh.quads[f]) + ", the first instance's is " +
             faceText(reference.quads[f]);
  for (size_t f = 0; f < mesh.triangles.size(); ++f)
    if (mesh.triangles[f] != reference.triangles[f])
      return "triangle " + std::to_string(f) + " is " + faceText(mesh.triangles[f]) +
             ", the first instance's is " + faceText(reference.triangles[f]);
  return "";
}

Snapshots collectSnapshots(size_t count, const std::function<QuadMesh(size_t)>& load,
                           const std::function<std::string(size_t)>& name, Progress& progress) {
  if (count < 2) throw std::runtime_error("a ROM needs at least 2 instances, got " + std::to_string(count));
  Snapshots s;
  for (size_t i = 0; i < count; ++i) {
    progress.report("snapshots", i + 1, count, name(i));
    QuadMesh m = load(i);
    if (i == 0) {
      if (m.quads.empty() && m.triangles.empty()) throw std::runtime_error(name(0) + ": no faces");
      s.matrix.resize(Eigen::Index(3 * m.positions.size()), Eigen::Index(count));
      s.topology = m;
    } else if (std::string diff = connectivityDifference(s.topology, m); !diff.empty()) {
      throw std::runtime_error("instance " + std::to_string(i) + " (" + name(i) +
                               ") does not have the family's connectivity: " + diff);
    }
    for (size_t v = 0; v < m.positions.size(); ++v)
      for (int k = 0; k < 3; ++k) s.matrix(Eigen::Index(3 * v + k), Eigen::Index(i)) = m.positions[v][size_t(k)];
  }
  progress.done("snapshots", std::to_string(count) + " instances, " +
                                 std::to_string(s.topology.positions.size()) + " vertices");
  return s;
}

Snapshots readSnapshots(const std::vector<std::string>& paths, Progress& progress) {
  return collectSnapshots(
      paths.size(), [&](size_t i) { return readQuadMesh(paths[i]); },
      [&](size_t i) { return paths[i]; }, progress);
}

}  // namespace isoquad::rom
