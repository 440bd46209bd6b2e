#include "surface/harmonic.h"

#include <cmath>
#include <string>

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

namespace isoquad {

using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;

// tan(theta/2) for the angle between a and b, computed as |a x b| / (|a||b| + a.b): stable for
// small angles, and it only blows up for a straight angle (a degenerate triangle).
static double tan_half_angle(const Vec3& a, const Vec3& b) {
  double den = a.norm() * b.norm() + a.dot(b);
  double num = a.cross(b).norm();
  if (!(den > 1e-14 * a.norm() * b.norm())) return INFINITY;
  return num / den;
}

Result<std::vector<double>> mean_value_weights(const TriMesh& mesh) {
  std::vector<double> w(mesh.n_halfedges(), 0.0);
  for (HalfedgeHandle h : mesh.halfedges()) {
    if (mesh.status(mesh.edge_handle(h)).deleted()) continue;
    VertexHandle vi = mesh.from_vertex_handle(h), vj = mesh.to_vertex_handle(h);
    Vec3 eij = mesh.point(vj) - mesh.point(vi);
    double len = eij.norm();
    if (!(len > 0.0))
      return Result<std::vector<double>>::failure("zero-length edge between vertices " +
                                                  std::to_string(vi.idx()) + " and " + std::to_string(vj.idx()));
    double sum = 0.0;
    // Face on the left of h: its third vertex is to_vertex(next(h)); angle at vi between eij and vi->third.
    if (!mesh.is_boundary(h)) {
      Vec3 other = mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h))) - mesh.point(vi);
      sum += tan_half_angle(eij, other);
    }
    HalfedgeHandle o = mesh.opposite_halfedge_handle(h);
    if (!mesh.is_boundary(o)) {
      Vec3 other = mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(o))) - mesh.point(vi);
      sum += tan_half_angle(eij, other);
    }
    if (!std::isfinite(sum))
      return Result<std::vector<double>>::failure("degenerate (flat) triangle at edge " +
                                                  std::to_string(mesh.edge_handle(h).idx()));
    w[h.idx()] = sum / len;
  }
  return Result<std::vector<double>>::success(std::move(w));
}

Result<Eigen::MatrixXd> solve_harmonic(const TriMesh& mesh, const DirichletValues& fixed) {
  using R = Result<Eigen::MatrixXd>;
  const int n = int(mesh.n_vertices());
  const int k = int(fixed.values.cols());
  if (fixed.values.rows() != Eigen::Index(fixed.vertices.size())) return R::failure("Dirichlet values/vertices size mismatch");
  if (fixed.vertices.empty()) return R::failure("no Dirichlet vertices: the harmonic function is undetermined");
  std::vector<int> fixed_row(n, -1);
  for (size_t r = 0; r < fixed.vertices.size(); ++r) {
    int v = fixed.vertices[r];
    if (v < 0 || v >= n) return R::failure("Dirichlet vertex " + std::to_string(v) + " out of range");
    fixed_row[v] = int(r);
  }
  // A component without Dirichlet data has a singular block that LU may not flag reliably.
  std::vector<char> reached(n, 0);
  std::vector<int> stack = fixed.vertices;
  for (int v : stack) reached[v] = 1;
  while (!stack.empty()) {
    VertexHandle v(stack.back());
    stack.pop_back();
    for (VertexHandle w : mesh.vv_range(v))
      if (!reached[w.idx()]) reached[w.idx()] = 1, stack.push_back(w.idx());
  }
  for (int v = 0; v < n; ++v)
    if (!reached[v] && !mesh.status(VertexHandle(v)).deleted())
      return R::failure("vertex " + std::to_string(v) + " lies in a connected component without Dirichlet vertices");
  auto weights = mean_value_weights(mesh);
  if (!weights) return R::failure(weights.error);

  // Unknowns: free vertices only, so the matrix is the (non-symmetric) MVC Laplacian block.
  std::vector<int> unknown(n, -1);
  int m = 0;
  for (int v = 0; v < n; ++v)
    if (fixed_row[v] < 0 && !mesh.status(VertexHandle(v)).deleted()) unknown[v] = m++;
  Eigen::MatrixXd out(n, k);
  out.setZero();
  for (int v = 0; v < n; ++v)
    if (fixed_row[v] >= 0) out.row(v) = fixed.values.row(fixed_row[v]);
  if (m == 0) return R::success(std::move(out));

  std::vector<Eigen::Triplet<double>> trip;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(m, k);
  for (int v = 0; v < n; ++v) {
    int row = unknown[v];
    if (row < 0) continue;
    VertexHandle vh(v);
    double diag = 0.0;
    for (HalfedgeHandle h : mesh.voh_range(vh)) {
      double w = weights.value[h.idx()];
      int j = mesh.to_vertex_handle(h).idx();
      diag += w;
      if (unknown[j] >= 0)
        trip.emplace_back(row, unknown[j], -w);
      else
        rhs.row(row) += w * fixed.values.row(fixed_row[j]);
    }
    if (!(diag > 0.0)) return R::failure("isolated vertex " + std::to_string(v));
    trip.emplace_back(row, row, diag);
  }
  Eigen::SparseMatrix<double> A(m, m);
  A.setFromTriplets(trip.begin(), trip.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(A);
  if (lu.info() != Eigen::Success)
    return R::failure("harmonic system is singular: a connected component has no Dirichlet vertex");
  Eigen::MatrixXd x = lu.solve(rhs);
  if (lu.info() != Eigen::Success || !x.allFinite()) return R::failure("harmonic solve failed");
  for (int v = 0; v < n; ++v)
    if (unknown[v] >= 0) out.row(v) = x.row(unknown[v]);
  return R::success(std::move(out));
}

Result<std::vector<double>> harmonic_function(const TriMesh& mesh, const std::vector<int>& zero,
                                              const std::vector<int>& one) {
  DirichletValues d;
  d.vertices = zero;
  d.vertices.insert(d.vertices.end(), one.begin(), one.end());
  d.values = Eigen::MatrixXd::Zero(Eigen::Index(d.vertices.size()), 1);
  d.values.bottomRows(Eigen::Index(one.size())).setOnes();
  auto r = solve_harmonic(mesh, d);
  if (!r) return Result<std::vector<double>>::failure(r.error);
  return Result<std::vector<double>>::success(std::vector<double>(r.value.data(), r.value.data() + r.value.rows()));
}

std::vector<std::vector<int>> boundary_loops(const TriMesh& mesh) {
  std::vector<std::vector<int>> loops;
  std::vector<char> seen(mesh.n_halfedges(), 0);
  for (HalfedgeHandle h : mesh.halfedges()) {
    if (seen[h.idx()] || !mesh.is_boundary(h) || mesh.status(mesh.edge_handle(h)).deleted()) continue;
    std::vector<int> loop;
    HalfedgeHandle c = h;
    size_t guard = 0;
    do {
      seen[c.idx()] = 1;
      loop.push_back(mesh.from_vertex_handle(c).idx());
      c = mesh.next_halfedge_handle(c);
    } while (c != h && ++guard <= mesh.n_halfedges());
    loops.push_back(std::move(loop));
  }
  return loops;
}

}  // namespace isoquad
