#include "field/trivial_connection.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <string>

namespace isoquad::field {
namespace {

struct Row {
  std::map<int, double> coef;  // unknown column -> coefficient
  double target = 0;
  int region = -1;
  bool local = true;
};

// The dual spanning tree of every region (breadth first from its root) and the field angles
// it integrates from x.
struct DualTree {
  std::vector<int> root;                            // per region
  std::vector<OpenMesh::HalfedgeHandle> parent;     // per face: crossed from parent into the face
  std::vector<char> tree_edge;                      // per edge
};

DualTree dualTree(const TriMesh& mesh, const FeatureStructure& fs) {
  DualTree t;
  t.root.assign(size_t(fs.regions), -1);
  for (auto f : mesh.faces()) {  // the first constraint face, else the first face
    int& r = t.root[size_t(fs.region[size_t(f.idx())])];
    if (r < 0 || (fs.constraint_edge[size_t(r)] < 0 && fs.constraint_edge[size_t(f.idx())] >= 0)) r = f.idx();
  }
  t.parent.assign(mesh.n_faces(), OpenMesh::HalfedgeHandle());
  t.tree_edge.assign(mesh.n_edges(), 0);
  std::vector<char> seen(mesh.n_faces(), 0);
  std::deque<int> queue;
  for (int r : t.root) {
    seen[size_t(r)] = 1;
    queue.assign(1, r);
    while (!queue.empty()) {
      const auto f = TriMesh::FaceHandle(queue.front());
      queue.pop_front();
      for (auto h : mesh.fh_range(f)) {
        const auto e = mesh.edge_handle(h);
        if (fs.feature[size_t(e.idx())]) continue;
        const auto into = mesh.opposite_halfedge_handle(h);  // crossing from f into face(into)
        const int g = mesh.face_handle(into).idx();
        if (seen[size_t(g)]) continue;
        seen[size_t(g)] = 1, t.parent[size_t(g)] = into, t.tree_edge[size_t(e.idx())] = 1;
        queue.push_back(g);
      }
    }
  }
  return t;
}

// Field angles: the root at its constraint angle (or 0), then theta(child) = theta(parent) +
// s (kappa + x) down the tree.
std::vector<double> integrate(const TriMesh& mesh, const Connection& c, const FeatureStructure& fs, const DualTree& t,
                              const std::vector<double>& x) {
  std::vector<double> theta(mesh.n_faces(), 0.0);
  std::vector<char> done(mesh.n_faces(), 0);
  for (int r : t.root) theta[size_t(r)] = fs.constraint_edge[size_t(r)] >= 0 ? constraintAngle(mesh, c, fs, r) : 0.0;
  for (int r : t.root) done[size_t(r)] = 1;
  // Faces in breadth-first order: walk each face's parent chain (cached by `done`).
  std::vector<int> chain;
  for (auto f0 : mesh.faces()) {
    chain.clear();
    for (int f = f0.idx(); !done[size_t(f)]; f = mesh.face_handle(mesh.opposite_halfedge_handle(t.parent[size_t(f)])).idx())
      chain.push_back(f);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      const auto h = t.parent[size_t(*it)];
      const int from = mesh.face_handle(mesh.opposite_halfedge_handle(h)).idx();
      const size_t e = size_t(mesh.edge_handle(h).idx());
      theta[size_t(*it)] = theta[size_t(from)] + crossingSign(mesh, h) * (c.kappa[e] + x[e]);
      done[size_t(*it)] = 1;
    }
  }
  return theta;
}

// Adds the tree path from face f up to its root, traversed upwards, times `sign`.
void addPathUp(const TriMesh& mesh, const DualTree& t, const std::vector<int>& col, int f, double sign,
               std::map<int, double>& coef) {
  while (t.parent[size_t(f)].is_valid()) {
    const auto h = t.parent[size_t(f)];
    coef[col[size_t(mesh.edge_handle(h).idx())]] -= sign * crossingSign(mesh, h);
    f = mesh.face_handle(mesh.opposite_halfedge_handle(h)).idx();
  }
}

// Euler characteristic of each region cut along the features.
std::vector<long> regionEuler(const TriMesh& mesh, const FeatureStructure& fs) {
  std::vector<long> chi(size_t(fs.regions), 0);
  for (auto f : mesh.faces()) ++chi[size_t(fs.region[size_t(f.idx())])];
  for (auto e : mesh.edges())
    for (int k = 0; k < 2; ++k) {
      const auto f = mesh.face_handle(mesh.halfedge_handle(e, k));
      if (!f.is_valid()) continue;
      if (fs.feature[size_t(e.idx())] || k == 0) --chi[size_t(fs.region[size_t(f.idx())])];
    }
  for (auto v : mesh.vertices()) {
    if (fs.feature_vertex[size_t(v.idx())]) continue;
    if (auto h = mesh.halfedge_handle(v); h.is_valid() && mesh.face_handle(h).is_valid())
      ++chi[size_t(fs.region[size_t(mesh.face_handle(h).idx())])];
  }
  for (const Sector& s : fs.sectors) ++chi[size_t(s.region)];
  return chi;
}

}  // namespace

double constraintAngle(const TriMesh& mesh, const Connection& c, const FeatureStructure& fs, int f) {
  const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(fs.constraint_edge[size_t(f)]), 0);
  return angleInFace(c, f, mesh.point(mesh.to_vertex_handle(h)) - mesh.point(mesh.from_vertex_handle(h)));
}

Result<TrivialConnection> solveTrivialConnection(const TriMesh& mesh, const Connection& c, const FeatureStructure& fs,
                                                 const std::vector<int>& index4, const std::vector<int>& sector_shift,
                                                 int max_rounds) {
  using R = Result<TrivialConnection>;
  std::vector<int> col(mesh.n_edges(), -1);
  std::vector<int> col_edge;
  for (auto e : mesh.edges())
    if (!fs.feature[size_t(e.idx())]) col[size_t(e.idx())] = int(col_edge.size()), col_edge.push_back(e.idx());
  const int n = int(col_edge.size());

  // Local rows: vertices off the features, then sectors.
  std::vector<Row> rows;
  std::vector<double> defect(mesh.n_vertices(), 2 * kPi);
  for (auto f : mesh.faces())
    for (auto h : mesh.fh_range(f)) defect[size_t(mesh.from_vertex_handle(h).idx())] -= cornerAngleAtStart(mesh, h);
  std::vector<long> index_sum(size_t(fs.regions), 0);
  for (auto v : mesh.vertices()) {
    if (fs.feature_vertex[size_t(v.idx())] || mesh.valence(v) == 0) continue;
    Row r;
    for (auto h : mesh.voh_range(v)) r.coef[col[size_t(mesh.edge_handle(h).idx())]] += crossingSign(mesh, h);
    r.target = kQuarter * index4[size_t(v.idx())] - defect[size_t(v.idx())];
    r.region = fs.region[size_t(mesh.face_handle(mesh.halfedge_handle(v)).idx())];
    index_sum[size_t(r.region)] += index4[size_t(v.idx())];
    rows.push_back(std::move(r));
  }
  for (size_t si = 0; si < fs.sectors.size(); ++si) {
    const Sector& s = fs.sectors[si];
    if (s.crossed.empty()) {
      if (sector_shift[si] != 0)
        return R::failure("cross field: vertex " + std::to_string(s.vertex) +
                          ": a prescribed index needs the field to turn inside a corner that is a single triangle");
      continue;
    }
    Row r;
    double turn = constraintAngle(mesh, c, fs, s.last_face) - constraintAngle(mesh, c, fs, s.first_face);
    for (auto h : s.crossed) {
      const size_t e = size_t(mesh.edge_handle(h).idx());
      r.coef[col[e]] += crossingSign(mesh, h);
      turn -= crossingSign(mesh, h) * c.kappa[e];
    }
    // The turn is known only up to quarter turns; which one is meant is the sector's count q:
    // the field turns by the corner angle less q quarters. Taking the representative nearest
    // that (not the one nearest 0 and then the shift) matters where the angle is an odd
    // multiple of 45deg: there the nearest-0 choice is a tie that rounding decides either way,
    // one quarter off in a sector of exactly such a corner (a 45deg or 135deg corner).
    const double nominal = s.angle - kQuarter * (cornerQuarters(s.angle) + sector_shift[si]);
    r.target = nominal + wrapAngle(turn - nominal, kQuarter);
    r.region = s.region;
    rows.push_back(std::move(r));
  }

  // Gauss-Bonnet per region: the local targets must sum to zero; then one row goes.
  std::vector<double> target_sum(size_t(fs.regions), 0.0);
  std::vector<int> last_row(size_t(fs.regions), -1);
  for (size_t i = 0; i < rows.size(); ++i) target_sum[size_t(rows[i].region)] += rows[i].target, last_row[size_t(rows[i].region)] = int(i);
  const std::vector<long> chi = regionEuler(mesh, fs);
  for (int g = 0; g < fs.regions; ++g) {
    const long off4 = std::lround(target_sum[size_t(g)] / kQuarter);
    if (std::abs(target_sum[size_t(g)]) < 1e-6 * kQuarter) continue;
    const long corners4 = off4 - index_sum[size_t(g)] + 4 * chi[size_t(g)];
    long faces = 0;
    for (auto f : mesh.faces()) faces += fs.region[size_t(f.idx())] == g;
    return R::failure("cross field: the prescribed singularities do not fit the topology of region " + std::to_string(g) +
                      " (" + std::to_string(faces) + " faces between features, Euler characteristic " +
                      std::to_string(chi[size_t(g)]) + "): its singular indices sum to " + std::to_string(index_sum[size_t(g)]) +
                      "/4 and its feature and boundary corners give " + std::to_string(corners4) + "/4, but they must sum to " +
                      std::to_string(chi[size_t(g)]) + " (" + std::to_string(4 * chi[size_t(g)]) + "/4)");
  }
  std::vector<char> dropped(rows.size(), 0);
  for (int g = 0; g < fs.regions; ++g)
    if (last_row[size_t(g)] >= 0) dropped[size_t(last_row[size_t(g)])] = 1;

  Eigen::VectorXd winv(n);
  for (int j = 0; j < n; ++j) {
    const double w = c.weight[size_t(col_edge[size_t(j)])];
    winv[j] = w > 1e-8 ? 1.0 / w : 1e8;  // a degenerate edge costs (almost) nothing to turn across
  }
  const DualTree tree = dualTree(mesh, fs);
  TrivialConnection out;
  out.x.assign(mesh.n_edges(), 0.0);
  for (;;) {
    std::vector<Eigen::Triplet<double>> trip;
    Eigen::VectorXd b;
    std::vector<double> bv;
    int m = 0;
    for (size_t i = 0; i < rows.size(); ++i) {
      if (dropped[i]) continue;
      for (const auto& [j, a] : rows[i].coef)
        if (a != 0) trip.emplace_back(m, j, a);
      bv.push_back(rows[i].target);
      ++m;
    }
    Eigen::SparseMatrix<double> A(m, n);
    A.setFromTriplets(trip.begin(), trip.end());
    b = Eigen::Map<Eigen::VectorXd>(bv.data(), m);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    if (m > 0) {
      const Eigen::SparseMatrix<double> At = A.transpose();
      const Eigen::SparseMatrix<double> M = A * winv.asDiagonal() * At;
      Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(M);
      if (ldlt.info() != Eigen::Success) return R::failure("cross field: the holonomy system is singular (factorization failed)");
      const Eigen::VectorXd lambda = ldlt.solve(b);
      x = winv.asDiagonal() * (At * lambda);
      const double res = (A * x - b).lpNorm<Eigen::Infinity>();
      if (!(res < 1e-6)) return R::failure("cross field: the holonomy system is singular (residual " + std::to_string(res) + " rad)");
    }
    for (int j = 0; j < n; ++j) out.x[size_t(col_edge[size_t(j)])] = x[j];
    out.theta = integrate(mesh, c, fs, tree, out.x);

    // Unsatisfied global conditions: per region the one closest to satisfied.
    std::vector<double> best(size_t(fs.regions), 1e300);
    std::vector<Row> pick(size_t(fs.regions));
    auto consider = [&](int region, double violation, Row&& r) {
      if (std::abs(violation) < 1e-7 || std::abs(violation) >= best[size_t(region)]) return;
      best[size_t(region)] = std::abs(violation), pick[size_t(region)] = std::move(r);
    };
    for (int j = 0; j < n; ++j) {
      const auto e = TriMesh::EdgeHandle(col_edge[size_t(j)]);
      if (tree.tree_edge[size_t(e.idx())]) continue;
      const auto h0 = mesh.halfedge_handle(e, 0);
      const int fb = mesh.face_handle(h0).idx(), fa = mesh.face_handle(mesh.opposite_halfedge_handle(h0)).idx();
      const double v = wrapAngle(out.theta[size_t(fb)] - out.theta[size_t(fa)] - c.kappa[size_t(e.idx())] - x[j], kQuarter);
      if (std::abs(v) < 1e-7) continue;
      Row r;  // root -> A, A -> B, B -> root
      addPathUp(mesh, tree, col, fa, -1.0, r.coef);
      r.coef[j] += 1.0;
      addPathUp(mesh, tree, col, fb, 1.0, r.coef);
      double s = 0, k = 0;
      for (const auto& [jj, a] : r.coef) s += a * (c.kappa[size_t(col_edge[size_t(jj)])] + x[jj]), k += a * c.kappa[size_t(col_edge[size_t(jj)])];
      r.target = kQuarter * std::round(s / kQuarter) - k;
      r.region = fs.region[size_t(fa)], r.local = false;
      consider(r.region, v, std::move(r));
    }
    for (auto f : mesh.faces()) {
      const int fi = f.idx(), g = fs.region[size_t(fi)];
      if (fs.constraint_edge[size_t(fi)] < 0 || fi == tree.root[size_t(g)]) continue;
      const double goal = constraintAngle(mesh, c, fs, fi) - out.theta[size_t(tree.root[size_t(g)])];
      const double v = wrapAngle(out.theta[size_t(fi)] - constraintAngle(mesh, c, fs, fi), kQuarter);
      if (std::abs(v) < 1e-7) continue;
      Row r;  // root -> f
      addPathUp(mesh, tree, col, fi, -1.0, r.coef);
      double s = 0, k = 0;
      for (const auto& [jj, a] : r.coef) s += a * (c.kappa[size_t(col_edge[size_t(jj)])] + x[jj]), k += a * c.kappa[size_t(col_edge[size_t(jj)])];
      r.target = goal + kQuarter * std::round((s - goal) / kQuarter) - k;
      r.region = g, r.local = false;
      consider(g, v, std::move(r));
    }
    bool added = false;
    for (int g = 0; g < fs.regions; ++g)
      if (best[size_t(g)] < 1e300) rows.push_back(std::move(pick[size_t(g)])), dropped.push_back(0), ++out.global_rows, added = true;
    if (!added) break;
    if (++out.rounds > max_rounds)
      return R::failure("cross field: global holonomy rows still unsatisfied after " + std::to_string(max_rounds) + " rounds");
  }
  return R::success(std::move(out));
}

}  // namespace isoquad::field
