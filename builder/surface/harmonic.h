#pragma once
// Discrete harmonic functions with Floater's mean value coordinate weights
//   w_ij = (tan(a_ij/2) + tan(b_ij/2)) / |x_j - x_i|
// (a_ij, b_ij: the angles at x_i next to edge ij). The weights are positive on any
// non-degenerate mesh, so solutions obey a discrete maximum principle: no interior extrema,
// and iso-curves do not break. The system is not symmetric; it is solved with Eigen SparseLU.
#include <vector>

#include <Eigen/Core>

#include "mesh/tri_mesh.h"
#include "surface/result.h"

namespace isoquad {

// Dirichlet data: vertex indices and one row of values (one column per function) for each.
struct DirichletValues {
  std::vector<int> vertices;
  Eigen::MatrixXd values;  // vertices.size() x k
};

// Returns the MVC weight of each halfedge h (weight of to_vertex(h) in from_vertex(h)'s row), or an error on degenerate geometry.
Result<std::vector<double>> mean_value_weights(const TriMesh& mesh);
// Returns n_vertices x k harmonic functions matching `fixed`; one LU factorisation serves all k columns.
Result<Eigen::MatrixXd> solve_harmonic(const TriMesh& mesh, const DirichletValues& fixed);
// Returns the harmonic function that is 0 on `zero` and 1 on `one`.
Result<std::vector<double>> harmonic_function(const TriMesh& mesh, const std::vector<int>& zero,
                                              const std::vector<int>& one);
// Returns the vertex indices of each boundary loop, in the order of the mesh's boundary halfedges.
std::vector<std::vector<int>> boundary_loops(const TriMesh& mesh);

}  // namespace isoquad
