#pragma once
// Checks across the quad meshes of a family: identical connectivity (vertex i and quad q mean
// the same thing on every instance) and how far known landmarks drift from their vertex.
#include "quads/quad_mesh.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace isoquad {

// The first difference in connectivity between meshes[0] and another mesh (vertex count,
// quad or triangle count, first differing quad/triangle), naming the instance from `names`
// (index used when names is shorter); nullopt when all are identical.
std::optional<std::string> firstConnectivityDifference(const std::vector<const QuadMesh*>& meshes,
                                                       const std::vector<std::string>& names);

// Mean length of the mesh's distinct edges (0 for a mesh without faces).
double meanEdgeLength(const QuadMesh& mesh);

struct LandmarkDrift {
  std::vector<uint32_t> vertex;             // per landmark: nearest reference vertex
  std::vector<std::vector<double>> drift;   // [instance][landmark], in mean edge lengths
  double max = 0, mean = 0;
  size_t worst_instance = 0, worst_landmark = 0;
};

// For each landmark, the vertex nearest to it on meshes[reference]; then on every instance
// the distance from that same-index vertex to the instance's own landmark point, divided by
// the instance's mean edge length. landmarks[i] holds instance i's points, all instances the
// same number, in the same order; throws std::invalid_argument otherwise.
LandmarkDrift landmarkDrift(const std::vector<const QuadMesh*>& meshes,
                            const std::vector<std::vector<std::array<double, 3>>>& landmarks,
                            size_t reference = 0);

}  // namespace isoquad
