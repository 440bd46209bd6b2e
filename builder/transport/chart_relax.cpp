// ARAP local/global relaxation of an instance chart against the reference chart.
#include "transport/chart_relax.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <Eigen/SVD>
#include <Eigen/SparseCholesky>

#include "surface/square_map.h"

namespace isoquad::transport {

using OpenMesh::FaceHandle;
using OpenMesh::VertexHandle;

namespace {

// A triangle's corners in an orthonormal frame of its own plane: x0 = 0, x1 on the first axis.
bool localFrame(const Vec3& a, const Vec3& b, const Vec3& c, Eigen::Vector2d& p1, Eigen::Vector2d& p2) {
  const Vec3 e1 = b - a, e2 = c - a;
  const double l = e1.norm();
  const Vec3 n = OpenMesh::cross(e1, e2);
  if (!(l > 0) || !(n.norm() > 0)) return false;
  const Vec3 x = e1 / l, y = OpenMesh::cross(n / n.norm(), x);
  p1 = Eigen::Vector2d(l, 0);
  p2 = Eigen::Vector2d(OpenMesh::dot(e2, x), OpenMesh::dot(e2, y));
  return true;
}

// The rotation nearest to m (2x2, det +1).
Eigen::Matrix2d nearestRotation(const Eigen::Matrix2d& m) {
  const double a = m(0, 0) + m(1, 1), b = m(1, 0) - m(0, 1);
  const double r = std::hypot(a, b);
  if (!(r > 0)) return Eigen::Matrix2d::Identity();
  Eigen::Matrix2d R;
  R << a / r, -b / r, b / r, a / r;
  return R;
}

using Affine = Eigen::Matrix<double, 4, 3>;  // x -> [x 1] B

Vec3 apply(const Affine& B, const Vec3& x) {
  const Eigen::RowVector3d y = Eigen::RowVector4d(x[0], x[1], x[2], 1.0) * B;
  return Vec3(y[0], y[1], y[2]);
}

// The affine map that best carries the reference region's boundary onto the instance's, point
// by point through the boundary correspondence (least squares). A flat boundary (one planar
// loop) of a flat region does not tell the scale across its plane: the plane's normal then goes
// to the instance's, scaled by the mean of the in-plane scales. Identity when the boundary spans
// no plane, when a flat boundary holds a curved region, and when the change is not affine.
Affine boundaryAffine(const RegionChart& ref, const RegionChart& inst) {
  Affine B = Affine::Zero();
  B.topRows<3>().setIdentity();
  std::vector<Eigen::Vector3d> xs, ys;
  for (size_t i = 0; i < inst.boundary.size(); ++i) {
    const Eigen::Vector2d uv(std::cos(2 * M_PI * inst.tau[i]), std::sin(2 * M_PI * inst.tau[i]));
    auto p = ref.locator->locate(intoDisk(ref, uv), 1e-9);
    if (!p) continue;
    const Vec3 x = position(*ref.disk, p.value), y = inst.disk->point(VertexHandle(inst.boundary[i]));
    xs.emplace_back(x[0], x[1], x[2]), ys.emplace_back(y[0], y[1], y[2]);
  }
  const Eigen::Index n = Eigen::Index(xs.size());
  if (n < 4) return B;
  Eigen::MatrixXd X(n, 3), Y(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) X.row(i) = xs[size_t(i)].transpose(), Y.row(i) = ys[size_t(i)].transpose();
  const Eigen::RowVector3d cx = X.colwise().mean(), cy = Y.colwise().mean();
  X.rowwise() -= cx, Y.rowwise() -= cy;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(X, Eigen::ComputeThinV);
  const Eigen::Vector3d sv = svd.singularValues();
  constexpr double kSpan = 1e-2;  // a boundary thinner than 1 % of its extent in a direction spans no more than the rest
  Eigen::Matrix3d L;                // column-vector form: y - cy = L (x - cx)
  if (sv[2] > kSpan * sv[0]) {
    L = X.colPivHouseholderQr().solve(Y).transpose();
  } else if (sv[1] > kSpan * sv[0]) {
    const Eigen::Matrix3d V = svd.matrixV();
    // A curved region inside a flat boundary (a cup) does not show its change across the plane.
    for (auto v : ref.disk->vertices()) {
      const Vec3 p = ref.disk->point(v);
      if (std::abs((Eigen::RowVector3d(p[0], p[1], p[2]) - cx).dot(V.col(2))) > kSpan * sv[0] / std::sqrt(double(n))) return B;
    }
    const Eigen::MatrixXd P = X * V.leftCols<2>();                  // in-plane coordinates
    const Eigen::Matrix<double, 3, 2> l = P.colPivHouseholderQr().solve(Y).transpose();
    const Eigen::Vector3d nrm = l.col(0).cross(l.col(1));
    if (!(nrm.norm() > 0)) return B;
    Eigen::Matrix3d image;
    image << l.col(0), l.col(1), nrm / std::sqrt(nrm.norm());  // |l0 x l1| = product of in-plane scales
    L = image * V.transpose();
  } else {
    return B;
  }
  Affine fit = B;
  fit.topRows<3>() = L.transpose();
  fit.row(3) = cy - cx * L.transpose();
  // Only an affine change that the boundary shows: the fit leaves less than the boundary's own
  // discretisation (its mean edge) unexplained. Parts whose pieces move apart (arms that
  // lengthen) are not carried by one affine map; ARAP against the reference itself serves them.
  double r2 = 0, edge = 0;
  for (Eigen::Index i = 0; i < n; ++i) r2 += (X.row(i) * L.transpose() - Y.row(i)).squaredNorm();
  for (size_t i = 0; i < inst.boundary.size(); ++i)
    edge += (inst.disk->point(VertexHandle(inst.boundary[i])) - inst.disk->point(VertexHandle(inst.boundary[(i + 1) % inst.boundary.size()]))).norm();
  edge /= double(inst.boundary.size());
  // Trusted fully to half an edge, not at all from one edge, in proportion between: the map
  // then changes continuously over a family whose boundaries drift across that band.
  const double w = std::clamp(2.0 - 2.0 * std::sqrt(r2 / double(n)) / edge, 0.0, 1.0);
  return (1 - w) * B + w * fit;
}

}  // namespace

Result<RelaxReport> relaxChart(const RegionChart& ref, RegionChart& inst, const RelaxOptions& options) {
  using R = Result<RelaxReport>;
  RelaxReport rep;
  const TriMesh& D = *inst.disk;
  const size_t nv = D.n_vertices(), nf = D.n_faces();
  // Reference faces, carried by the region's affine change (boundaryAffine): the map uv ->
  // that image of the reference surface (its face's own frame), M = Y W^-1. Rigid against the
  // affinely carried reference, an affine change of a flat region is mapped exactly, which
  // ARAP against the reference itself does not do (it spreads a shear unevenly).
  const Affine B = boundaryAffine(ref, inst);
  std::vector<Eigen::Matrix2d> ref_m(ref.disk->n_faces(), Eigen::Matrix2d::Identity());
  for (FaceHandle f : ref.disk->faces()) {
    const auto c = face_corners(*ref.disk, f);
    Eigen::Vector2d y1, y2;
    if (!localFrame(apply(B, ref.disk->point(c[0])), apply(B, ref.disk->point(c[1])), apply(B, ref.disk->point(c[2])), y1, y2)) continue;
    Eigen::Matrix2d Y, W;
    Y << y1, y2;
    W << ref.uv[size_t(c[1].idx())] - ref.uv[size_t(c[0].idx())], ref.uv[size_t(c[2].idx())] - ref.uv[size_t(c[0].idx())];
    if (std::abs(W.determinant()) > 0) ref_m[size_t(f.idx())] = Y * W.inverse();
  }
  // Instance faces: gradient basis g_k (grad of the hat function of corner k, in the face's
  // frame) and area.
  std::vector<std::array<Eigen::Vector2d, 3>> grad(nf);
  std::vector<double> area(nf, 0.0);
  std::vector<std::array<int, 3>> corner(nf);
  for (FaceHandle f : D.faces()) {
    const auto c = face_corners(D, f);
    for (int k = 0; k < 3; ++k) corner[size_t(f.idx())][size_t(k)] = c[size_t(k)].idx();
    Eigen::Vector2d p1, p2;
    if (!localFrame(D.point(c[0]), D.point(c[1]), D.point(c[2]), p1, p2)) continue;
    const std::array<Eigen::Vector2d, 3> p{Eigen::Vector2d::Zero(), p1, p2};
    const double a2 = p1.x() * p2.y() - p1.y() * p2.x();
    area[size_t(f.idx())] = 0.5 * std::abs(a2);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d e = p[size_t((k + 2) % 3)] - p[size_t((k + 1) % 3)];  // the edge opposite corner k
      grad[size_t(f.idx())][size_t(k)] = Eigen::Vector2d(-e.y(), e.x()) / a2;
    }
  }
  std::vector<int> unknown(nv, -1);
  std::vector<char> fixed(nv, 0);
  for (int b : inst.boundary) fixed[size_t(b)] = 1;
  int n = 0;
  for (size_t v = 0; v < nv; ++v)
    if (!fixed[v]) unknown[v] = n++;
  if (n == 0) return R::success(rep);
  // The system over the interior vertices (the boundary stays): K = sum_t w_t A_t g_i . g_j.
  std::vector<double> weight(nf, 1.0);  // per triangle, the strain norm's reweighting
  auto assemble = [&](Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>& solver) {
    std::vector<Eigen::Triplet<double>> trip;
    for (size_t t = 0; t < nf; ++t)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          const int a = unknown[size_t(corner[t][size_t(i)])], b = unknown[size_t(corner[t][size_t(j)])];
          if (a >= 0 && b >= 0) trip.emplace_back(a, b, weight[t] * area[t] * grad[t][size_t(i)].dot(grad[t][size_t(j)]));
        }
    Eigen::SparseMatrix<double> K(n, n);
    K.setFromTriplets(trip.begin(), trip.end());
    solver.compute(K);
  };
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  assemble(solver);
  if (solver.info() != Eigen::Success) return R::failure("the ARAP system cannot be factorised");
  auto jacobian = [&](size_t t, const std::vector<Eigen::Vector2d>& uv) {
    Eigen::Matrix2d G = Eigen::Matrix2d::Zero();
    for (int k = 0; k < 3; ++k) G += uv[size_t(corner[t][size_t(k)])] * grad[t][size_t(k)].transpose();
    return G;  // rows u, v; columns the face's frame axes
  };
  // Targets L_t = M^-1 R: M at the face's place in the reference's disk, R the rotation nearest
  // to the composite Jacobian M G.
  std::vector<Eigen::Matrix2d> L(nf), Ms(nf, Eigen::Matrix2d::Identity());
  auto targets = [&](const std::vector<Eigen::Vector2d>& uv, std::vector<Eigen::Matrix2d>& L) {
    for (size_t t = 0; t < nf; ++t) {
      const Eigen::Vector2d centre = (uv[size_t(corner[t][0])] + uv[size_t(corner[t][1])] + uv[size_t(corner[t][2])]) / 3.0;
      auto p = ref.locator->locate(intoDisk(ref, centre), 1e-9);
      Eigen::Matrix2d M = Eigen::Matrix2d::Identity();
      if (p) M = ref_m[size_t(incident_faces(*ref.disk, p.value).front().idx())];
      const Eigen::Matrix2d G = jacobian(t, uv);
      L[t] = std::abs(M.determinant()) > 0 ? Eigen::Matrix2d(M.inverse() * nearestRotation(M * G)) : G;
      Ms[t] = M;
    }
  };
  // The worst triangle's shape under the composite map: det / squared Frobenius norm of M G,
  // 1/2 for a similarity, 0 for a collapsed triangle, negative for a flipped one.
  auto worstShape = [&](const std::vector<Eigen::Vector2d>& uv) {
    double w = 0.5;
    for (size_t t = 0; t < nf; ++t) {
      if (!(area[t] > 0)) continue;
      const Eigen::Matrix2d J = Ms[t] * jacobian(t, uv);
      const double f2 = J.squaredNorm();
      if (f2 > 0) w = std::min(w, J.determinant() / f2);
    }
    return w;
  };
  targets(inst.uv, L);
  for (int it = 0; it < options.iterations; ++it) {
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 2);
    for (size_t t = 0; t < nf; ++t)
      for (int i = 0; i < 3; ++i) {
        const int a = unknown[size_t(corner[t][size_t(i)])];
        if (a < 0) continue;
        for (int c = 0; c < 2; ++c) {
          const double wa = weight[t] * area[t];
          double r = wa * grad[t][size_t(i)].dot(L[t].row(c).transpose());
          for (int j = 0; j < 3; ++j)  // the fixed boundary's share moves to the right-hand side
            if (const int v = corner[t][size_t(j)]; fixed[size_t(v)]) r -= wa * grad[t][size_t(i)].dot(grad[t][size_t(j)]) * inst.uv[size_t(v)][c];
          rhs(a, c) += r;
        }
      }
    const Eigen::MatrixXd x = solver.solve(rhs);
    if (solver.info() != Eigen::Success || !x.allFinite()) return R::failure("the ARAP solve failed");
    std::vector<Eigen::Vector2d> uv = inst.uv;
    const double before = options.norm < 2 ? worstShape(inst.uv) : 0;
    bool taken = false;
    // Plain ARAP takes the step whole or not at all; the L1 steps are halved up to 6 times.
    const double shortest = options.norm < 2 ? 1.0 / 64 : 1.0;
    for (double alpha = 1; alpha >= shortest && !taken; alpha /= 2) {
      for (size_t v = 0; v < nv; ++v)
        if (unknown[v] >= 0) uv[v] = inst.uv[v] + alpha * (Eigen::Vector2d(x.row(unknown[v]).transpose()) - inst.uv[v]);
      taken = flipped_faces(D, uv, false).empty() && (options.norm >= 2 || worstShape(uv) >= std::min(before, options.worst_shape));
    }
    if (!taken) {
      rep.stopped_by_flip = true;
      break;
    }
    inst.uv = std::move(uv);
    rep.iterations = it + 1;
    targets(inst.uv, L);
    if (options.norm < 2) {
      for (size_t t = 0; t < nf; ++t) {
        const double r = (jacobian(t, inst.uv) - L[t]).norm() / std::max(1e-300, L[t].norm());
        weight[t] = std::pow(std::max(r, options.strain_floor), options.norm - 2);
      }
      assemble(solver);
      if (solver.info() != Eigen::Success) return R::failure("the ARAP system cannot be factorised");
    }
  }
  inst.locator = std::make_unique<UvLocator>(*inst.disk, inst.uv);
  return R::success(rep);
}

RelaxOptions relaxOptionsFor(const std::string& strain) {
  RelaxOptions o;
  if (strain == "l1") o.norm = 1, o.iterations = 40;
  return o;
}

}  // namespace isoquad::transport
