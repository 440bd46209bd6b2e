#pragma once
// The snapshot matrix of an isotopological family: one column of 3N coordinates (xyz
// interleaved) per instance. Meshes are read one at a time and dropped once copied.
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "quads/quad_mesh.h"
#include "util/progress.h"

namespace isoquad::rom {

struct Snapshots {
  Eigen::MatrixXd matrix;  // 3N x n
  QuadMesh topology;       // the family's connectivity (positions: the first instance)
};

// Returns "" if `mesh` has the connectivity of `reference`, else what differs first (vertex
// count, face count, or "quad 17 is (..), the first instance's is (..)").
std::string connectivityDifference(const QuadMesh& reference, const QuadMesh& mesh);

// Returns the snapshots of `count` meshes, loading mesh i with `load(i)` and naming it
// `name(i)` in errors; throws std::runtime_error naming the first instance and face that
// differ from instance 0's connectivity.
Snapshots collectSnapshots(size_t count, const std::function<QuadMesh(size_t)>& load,
                           const std::function<std::string(size_t)>& name, Progress& progress);

// Returns the snapshots of the mesh files `paths` (OBJ/PLY), read one at a time.
Snapshots readSnapshots(const std::vector<std::string>& paths, Progress& progress);

}  // namespace isoquad::rom
