#include "param/global/seamless_param.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <string>

#include "param/global/message.h"
#include "param/global/signed_union.h"

namespace isoquad {
namespace {

using OpenMesh::HalfedgeHandle;
using param::SignedUnion;

// Coordinate c of R^k (u, v) is sign * coordinate src of (u, v).
struct QuarterEntry {
  int src, sign;
};
QuarterEntry quarterEntry(int k, int c) {
  static const QuarterEntry table[4][2] = {{{0, 1}, {1, 1}}, {{1, -1}, {0, 1}}, {{0, -1}, {1, -1}}, {{1, 1}, {0, -1}}};
  return table[((k % 4) + 4) % 4][c];
}

// The corner wedges of a cut edge's endpoints: left and right of `h` at from(h) and to(h).
struct EdgeWedges {
  int left_from, left_to, right_from, right_to;
};
EdgeWedges edgeWedges(const TriMesh& m, const CutGraph& g, HalfedgeHandle h) {
  const HalfedgeHandle o = m.opposite_halfedge_handle(h);
  return {g.corner_wedge[size_t(h.idx())], g.corner_wedge[size_t(m.next_halfedge_handle(h).idx())],
          g.corner_wedge[size_t(m.next_halfedge_handle(o).idx())], g.corner_wedge[size_t(o.idx())]};
}

// A face's corners in its combed frame: local 2D points, hat-function gradients, area.
struct FaceGeometry {
  int wedge[3];
  double grad[3][2];
  double area;
};
FaceGeometry faceGeometry(const TriMesh& m, const CutGraph& g, OpenMesh::FaceHandle f) {
  FaceGeometry fg{};
  HalfedgeHandle h = m.halfedge_handle(f);
  double q[3][2];
  const Vec3 p0 = m.point(m.from_vertex_handle(h));
  const Vec3& d1 = g.d1[size_t(f.idx())];
  const Vec3& d2 = g.d2[size_t(f.idx())];
  for (int i = 0; i < 3; ++i, h = m.next_halfedge_handle(h)) {
    fg.wedge[i] = g.corner_wedge[size_t(h.idx())];
    const Vec3 d = m.point(m.from_vertex_handle(h)) - p0;
    q[i][0] = OpenMesh::dot(d, d1), q[i][1] = OpenMesh::dot(d, d2);
  }
  const double twice = (q[1][0] - q[0][0]) * (q[2][1] - q[0][1]) - (q[1][1] - q[0][1]) * (q[2][0] - q[0][0]);
  fg.area = twice / 2;
  for (int i = 0; i < 3; ++i) {
    const double* a = q[(i + 1) % 3];
    const double* b = q[(i + 2) % 3];
    fg.grad[i][0] = twice != 0 ? -(b[1] - a[1]) / twice : 0;  // perp(b - a) / 2A
    fg.grad[i][1] = twice != 0 ? (b[0] - a[0]) / twice : 0;
  }
  return fg;
}

double signedUvArea(const FaceGeometry& fg, const std::vector<UV>& uv) {
  const UV& a = uv[size_t(fg.wedge[0])];
  const UV& b = uv[size_t(fg.wedge[1])];
  const UV& c = uv[size_t(fg.wedge[2])];
  return ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2;
}

// The constrained coordinate of an iso-line edge: the halfedge on its face side and which
// coordinate is constant along it (1 = v, when d1 runs along it); coord -1 when the edge is no
// iso-line, -2 when no field direction follows it within the tolerance.
struct IsoEdge {
  HalfedgeHandle h;
  int coord = -1;
};
IsoEdge isoEdge(const TriMesh& m, const CutGraph& g, const std::vector<char>& iso, OpenMesh::EdgeHandle e, double tol) {
  IsoEdge out;
  if (!m.is_boundary(e) && (iso.empty() || !iso[size_t(e.idx())])) return out;
  out.h = m.halfedge_handle(e, 0);
  if (m.is_boundary(out.h)) out.h = m.opposite_halfedge_handle(out.h);
  const size_t f = size_t(m.face_handle(out.h).idx());
  const Vec3 d = m.point(m.to_vertex_handle(out.h)) - m.point(m.from_vertex_handle(out.h));
  const double a1 = std::abs(OpenMesh::dot(d, g.d1[f])), a2 = std::abs(OpenMesh::dot(d, g.d2[f]));
  out.coord = std::atan2(std::min(a1, a2), std::max(a1, a2)) > tol ? -2 : a1 >= a2 ? 1 : 0;
  return out;
}

// The faces marked, and every face sharing a vertex with one.
std::vector<char> growByRing(const TriMesh& mesh, const std::vector<char>& mark) {
  std::vector<char> next = mark;
  for (auto f : mesh.faces())
    if (mark[size_t(f.idx())])
      for (auto v : mesh.fv_range(f))
        for (auto g : mesh.vf_range(v)) next[size_t(g.idx())] = 1;
  return next;
}

}  // namespace

size_t countFlipped(const TriMesh& mesh, const CutGraph& cut, const std::vector<UV>& uv, std::vector<char>* flipped) {
  size_t n = 0;
  if (flipped) flipped->assign(mesh.n_faces(), 0);
  for (auto f : mesh.faces()) {
    const bool bad = !(signedUvArea(faceGeometry(mesh, cut, f), uv) > 0);
    n += bad;
    if (flipped) (*flipped)[size_t(f.idx())] = bad;
  }
  return n;
}

double maxTransitionResidual(const TriMesh& mesh, const CutGraph& cut, const std::vector<std::array<int, 2>>& translation,
                             const std::vector<UV>& uv) {
  double worst = 0;
  for (size_t a = 0; a < cut.arcs.size(); ++a)
    for (int hi : cut.arcs[a].halfedges) {
      const EdgeWedges w = edgeWedges(mesh, cut, HalfedgeHandle(hi));
      for (auto [l, r] : {std::pair{w.left_from, w.right_from}, std::pair{w.left_to, w.right_to}}) {
        const UV x = rotateQuarter(cut.arcs[a].k, uv[size_t(l)]);
        const double du = uv[size_t(r)][0] - (x[0] + translation[a][0]), dv = uv[size_t(r)][1] - (x[1] + translation[a][1]);
        worst = std::max(worst, std::hypot(du, dv));
      }
    }
  return worst;
}

Result<SeamlessParam> solveSeamless(const TriMesh& mesh, const CutGraph& cut, const SeamlessInput& in,
                                    const SeamlessOptions& opt) {
  using R = Result<SeamlessParam>;
  const size_t nw = cut.wedge_vertex.size();
  if (cut.corner_wedge.size() != mesh.n_halfedges() || cut.d1.size() != mesh.n_faces())
    return R::failure("seamless parameterization: the cut graph is not of this mesh");
  if (!(in.scale > 0) || !std::isfinite(in.scale))
    return R::failure("seamless parameterization: scale " + param::num(in.scale) + " (parameter units per length) must be positive");
  if (in.translation.size() != cut.arcs.size())
    return R::failure("seamless parameterization: " + std::to_string(in.translation.size()) + " translations for " +
                      std::to_string(cut.arcs.size()) + " cut arcs");
  if (!in.iso_edge.empty() && in.iso_edge.size() != mesh.n_edges())
    return R::failure("seamless parameterization: iso_edge has " + std::to_string(in.iso_edge.size()) + " entries for " +
                      std::to_string(mesh.n_edges()) + " edges");

  if (!in.flat_face.empty() && in.flat_face.size() != mesh.n_faces())
    return R::failure("seamless parameterization: flat_face has " + std::to_string(in.flat_face.size()) + " entries for " +
                      std::to_string(mesh.n_faces()) + " faces");
  if (!in.reference.empty() && in.reference.size() != nw)
    return R::failure("seamless parameterization: the reference map has " + std::to_string(in.reference.size()) +
                      " points for " + std::to_string(nw) + " wedges");
  SeamlessParam out;
  SeamlessReport& rep = out.report;
  SignedUnion su(2 * nw);
  auto contradiction = [&](double off, const std::string& what) {
    return R::failure("seamless parameterization: " + what + " contradicts the constraints before it (off by " + param::num(off) +
                      " parameter units)");
  };
  const double tol = 1e-9;
  auto tolFor = [&](double x) { return tol * std::max(1.0, std::abs(x)); };

  // Transitions across the cut.
  for (size_t a = 0; a < cut.arcs.size(); ++a) {
    const CutArc& arc = cut.arcs[a];
    for (int hi : arc.halfedges) {
      const EdgeWedges w = edgeWedges(mesh, cut, HalfedgeHandle(hi));
      for (auto [l, r, v] : {std::tuple{w.left_from, w.right_from, mesh.from_vertex_handle(HalfedgeHandle(hi)).idx()},
                             std::tuple{w.left_to, w.right_to, mesh.to_vertex_handle(HalfedgeHandle(hi)).idx()}})
        for (int c = 0; c < 2; ++c) {
          const QuarterEntry q = quarterEntry(arc.k, c);
          const double off = su.relate(2 * size_t(r) + size_t(c), 2 * size_t(l) + size_t(q.src), q.sign, in.translation[a][size_t(c)]);
          ++rep.constraints;
          if (off > tolFor(in.translation[a][size_t(c)]))
            return contradiction(off, "the transition across cut arc " + std::to_string(a) + " (vertices " +
                                          std::to_string(arc.start) + " to " + std::to_string(arc.end) + ", " +
                                          std::to_string(arc.k) + " quarter turns, translation (" +
                                          std::to_string(in.translation[a][0]) + ", " + std::to_string(in.translation[a][1]) +
                                          ")) at vertex " + std::to_string(v));
        }
    }
  }
  // Iso-lines: the coordinate across the edge's direction is constant along it.
  for (auto e : mesh.edges()) {
    const IsoEdge ie = isoEdge(mesh, cut, in.iso_edge, e, opt.iso_alignment_tolerance);
    if (ie.coord == -2) ++rep.iso_edges_skipped;
    if (ie.coord < 0) continue;
    const size_t c = size_t(ie.coord);
    const size_t w0 = size_t(cut.corner_wedge[size_t(ie.h.idx())]);
    const size_t w1 = size_t(cut.corner_wedge[size_t(mesh.next_halfedge_handle(ie.h).idx())]);
    const double off = su.relate(2 * w1 + c, 2 * w0 + c, 1, 0);
    ++rep.constraints, ++rep.iso_edges;
    if (off > tol)
      return contradiction(off, std::string("the iso-line ") + (c ? "v" : "u") + " = const along edge " +
                                    std::to_string(e.idx()));
  }
  // Fixed coordinates.
  for (const FixedCoordinate& fc : in.fixed) {
    const std::string where = "fixed coordinate at vertex " + std::to_string(fc.vertex) + " of face " + std::to_string(fc.face);
    if (fc.face < 0 || size_t(fc.face) >= mesh.n_faces() || fc.coord < 0 || fc.coord > 1 || !std::isfinite(fc.value))
      return R::failure("seamless parameterization: " + where + ": no such face, coordinate " + std::to_string(fc.coord) +
                        " or value " + param::num(fc.value));
    int w = -1;
    for (auto h : mesh.fh_range(OpenMesh::FaceHandle(fc.face)))
      if (mesh.from_vertex_handle(h).idx() == fc.vertex) w = cut.corner_wedge[size_t(h.idx())];
    if (w < 0) return R::failure("seamless parameterization: " + where + ": the vertex is not a corner of the face");
    const double off = su.setValue(2 * size_t(w) + size_t(fc.coord), fc.value);
    ++rep.constraints;
    if (off > tolFor(fc.value)) return contradiction(off, where + " (" + (fc.coord ? "v" : "u") + " = " + param::num(fc.value) + ")");
  }
  // A translation of the whole map that keeps every constraint (no arc turns, no coordinate
  // fixed, no soft point) is pinned at a cone (else wedge 0).
  bool turns = false;
  for (const CutArc& arc : cut.arcs) turns |= arc.k != 0;
  if (!turns) {
    bool has[2] = {false, false};
    for (const FixedCoordinate& fc : in.fixed) has[fc.coord] = true;
    // Soft points with weight hold the map in place as well.
    for (const SoftPoint& sp : in.soft)
      if (sp.weight > 0) has[0] = has[1] = true;
    size_t w0 = 0;
    if (!cut.cones.empty())
      for (size_t w = 0; w < nw; ++w)
        if (cut.wedge_vertex[w] == cut.cones[0]) { w0 = w; break; }
    for (int c = 0; c < 2; ++c)
      if (!has[c] && nw > 0) su.setValue(2 * w0 + size_t(c), 0.0), ++rep.pinned;
  }

  // Cones at integer points.
  for (size_t w = 0; w < nw; ++w) {
    const int v = cut.wedge_vertex[w];
    if (!std::binary_search(cut.cones.begin(), cut.cones.end(), v)) continue;
    for (int c = 0; c < 2; ++c) {
      const size_t i = 2 * w + size_t(c);
      const std::string name = std::string(c ? "v" : "u");
      if (!su.isFixed(i))
        return R::failure("seamless parameterization: cone at vertex " + std::to_string(v) + ": its " + name +
                          " is not fixed by the translations, iso-lines and fixed coordinates, so it cannot be made an "
                          "integer (fix it, or an iso-line through it)");
      const double x = su.value(i);
      if (std::abs(x - std::round(x)) > opt.integer_tolerance)
        return R::failure("seamless parameterization: cone at vertex " + std::to_string(v) + " would be at " + name + " = " +
                          param::num(x) + ", not an integer: the translations (or iso-values) round it are not those of a "
                          "quad layout");
    }
  }

  // Reduced unknowns: one per free root.
  std::vector<int> var(2 * nw, -1), sign(2 * nw, 0);
  std::vector<double> offset(2 * nw, 0.0);
  int nvar = 0;
  std::vector<int> root_var(2 * nw, -1);
  for (size_t i = 0; i < 2 * nw; ++i) {
    const auto t = su.find(i);
    if (su.isFixed(i)) {
      offset[i] = su.value(i);
      continue;
    }
    if (root_var[t.root] < 0) root_var[t.root] = nvar++;
    var[i] = root_var[t.root], sign[i] = t.sign, offset[i] = t.offset;
  }
  rep.unknowns = size_t(nvar);

  std::vector<FaceGeometry> geo;
  geo.reserve(mesh.n_faces());
  for (auto f : mesh.faces()) {
    geo.push_back(faceGeometry(mesh, cut, f));
    if (!(geo.back().area > 0))
      return R::failure("seamless parameterization: face " + std::to_string(f.idx()) + " is degenerate (area " +
                        param::num(geo.back().area) + ")");
  }
  for (const SoftPoint& sp : in.soft)
    if (sp.face < 0 || size_t(sp.face) >= mesh.n_faces() || !(sp.weight >= 0) || !std::isfinite(sp.target[0]) ||
        !std::isfinite(sp.target[1]))
      return R::failure("seamless parameterization: soft point in face " + std::to_string(sp.face) +
                        ": no such face, or a negative weight or non-finite target");
  std::vector<double> weight(mesh.n_faces(), 1.0);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  bool analysed = false;
  out.uv.assign(nw, UV{0, 0});
  std::vector<char> flipped;
  size_t best = 0;  // the solve with the fewest flips (reweighting can move folds, not only remove them)
  std::vector<UV> best_uv;
  std::vector<char> pinned_face(mesh.n_faces(), 0);  // faces whose corners are pinned to the reference
  std::vector<std::vector<int>> iso_neighbours(mesh.n_vertices());  // along constrained iso-line edges
  for (auto e : mesh.edges())
    if (isoEdge(mesh, cut, in.iso_edge, e, opt.iso_alignment_tolerance).coord >= 0) {
      const auto h = mesh.halfedge_handle(e, 0);
      const int a = mesh.from_vertex_handle(h).idx(), b = mesh.to_vertex_handle(h).idx();
      iso_neighbours[size_t(a)].push_back(b), iso_neighbours[size_t(b)].push_back(a);
    }
  for (;;) {
    std::vector<Eigen::Triplet<double>> trip;
    trip.reserve(mesh.n_faces() * 18);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nvar);
    for (size_t f = 0; f < geo.size(); ++f) {
      const FaceGeometry& fg = geo[f];
      const double wa = weight[f] * fg.area;
      for (int c = 0; c < 2; ++c)
        for (int i = 0; i < 3; ++i) {
          const size_t xi = 2 * size_t(fg.wedge[i]) + size_t(c);
          if (var[xi] < 0) continue;
          double r = wa * in.scale * fg.grad[i][c];  // b_i
          for (int j = 0; j < 3; ++j) {
            const size_t xj = 2 * size_t(fg.wedge[j]) + size_t(c);
            const double k = wa * (fg.grad[i][0] * fg.grad[j][0] + fg.grad[i][1] * fg.grad[j][1]);
            r -= k * offset[xj];
            if (var[xj] >= 0) trip.emplace_back(var[xi], var[xj], double(sign[xi] * sign[xj]) * k);
          }
          rhs[var[xi]] += sign[xi] * r;
        }
    }
    // Soft points: weight * (sum_i b_i x_i - target)^2 per coordinate.
    for (const SoftPoint& sp : in.soft) {
      const FaceGeometry& fg = geo[size_t(sp.face)];
      for (int c = 0; c < 2; ++c) {
        double fixed_part = -sp.target[size_t(c)];
        for (int j = 0; j < 3; ++j) {
          const size_t xj = 2 * size_t(fg.wedge[j]) + size_t(c);
          fixed_part += sp.bary[size_t(j)] * offset[xj];
        }
        for (int i = 0; i < 3; ++i) {
          const size_t xi = 2 * size_t(fg.wedge[i]) + size_t(c);
          if (var[xi] < 0) continue;
          const double bi = sp.weight * sp.bary[size_t(i)] * sign[xi];
          rhs[var[xi]] -= bi * fixed_part;
          for (int j = 0; j < 3; ++j) {
            const size_t xj = 2 * size_t(fg.wedge[j]) + size_t(c);
            if (var[xj] >= 0) trip.emplace_back(var[xi], var[xj], bi * sp.bary[size_t(j)] * sign[xj]);
          }
        }
      }
    }
    Eigen::VectorXd y;
    if (nvar > 0) {  // (every coordinate fixed: nothing to solve; Eigen is not given empty systems)
      Eigen::SparseMatrix<double> Q(nvar, nvar);
      Q.setFromTriplets(trip.begin(), trip.end());
      if (!analysed) ldlt.analyzePattern(Q), analysed = true;
      ldlt.factorize(Q);
      if (ldlt.info() != Eigen::Success)
        return R::failure("seamless parameterization: the reduced system (" + std::to_string(nvar) +
                          " unknowns) could not be factorized");
      y = ldlt.solve(rhs);
    }
    if (nvar > 0 && !y.allFinite())
      return R::failure("seamless parameterization: the reduced system is singular (a free coordinate the energy does not see)");
    for (size_t w = 0; w < nw; ++w)
      for (int c = 0; c < 2; ++c) {
        const size_t i = 2 * w + size_t(c);
        out.uv[w][size_t(c)] = (var[i] >= 0 ? sign[i] * y[var[i]] : 0.0) + offset[i];
      }
    countFlipped(mesh, cut, out.uv, &flipped);
    size_t flips = 0;
    for (size_t f = 0; f < flipped.size(); ++f) {
      if (flipped[f] && !in.flat_face.empty() && in.flat_face[f]) flipped[f] = 0;
      flips += flipped[f];
    }
    rep.flipped.push_back(flips);
    if (rep.flipped.back() < rep.flipped[best]) best = rep.flipped.size() - 1, best_uv = out.uv;
    if (best_uv.empty()) best_uv = out.uv;
    if (rep.flipped.back() == 0) break;
    // With a reference to pin to, reweighting goes on only while it removes folds.
    const size_t n_solves = rep.flipped.size();
    const bool reweighting_helps =
        in.reference.empty() || n_solves < 2 || (rep.pin_rounds == 0 && flips < rep.flipped[n_solves - 2]);
    if (rep.rounds < opt.max_reweight_rounds && reweighting_helps) {
      // Reweight the flipped triangles and their rings.
      std::vector<char> mark = flipped;
      for (int ring = 0; ring < opt.reweight_rings; ++ring) mark = growByRing(mesh, mark);
      for (size_t f = 0; f < weight.size(); ++f)
        if (mark[f]) weight[f] *= opt.reweight_factor;
      ++rep.rounds;
      continue;
    }
    if (in.reference.empty() || rep.pin_rounds >= opt.max_pin_rounds) break;
    // Folds the reweighting left: the flipped triangles, with every face pinned before grown by
    // one ring each round, get the reference map's coordinates wherever theirs are free -- and
    // so does every iso-line chain through one of their corners, whole: a chain pinned only in
    // part would have its free vertices overtake the pinned ones along it, which folds. The
    // reference keeps every constraint, so this cannot contradict them; pinned everywhere, the
    // map would be the reference itself.
    for (size_t f = 0; f < flipped.size(); ++f) pinned_face[f] |= flipped[f];
    pinned_face = growByRing(mesh, pinned_face);
    std::vector<char> pinned_vertex(mesh.n_vertices(), 0);
    for (auto f : mesh.faces())
      if (pinned_face[size_t(f.idx())])
        for (auto v : mesh.fv_range(f)) pinned_vertex[size_t(v.idx())] = 1;
    for (auto f : mesh.faces()) {
      if (!flipped[size_t(f.idx())]) continue;
      for (auto v0 : mesh.fv_range(f)) {
        std::vector<int> stack{v0.idx()};
        while (!stack.empty()) {
          const int v = stack.back();
          stack.pop_back();
          pinned_vertex[size_t(v)] = 2;
          if (iso_neighbours[size_t(v)].size() != 2 && v != v0.idx()) continue;  // a chain ends where iso-lines meet
          for (int w : iso_neighbours[size_t(v)])
            if (pinned_vertex[size_t(w)] != 2) stack.push_back(w);
        }
      }
    }
    std::vector<double> root_value(size_t(nvar), std::nan(""));
    for (size_t w = 0; w < nw; ++w) {
      if (!pinned_vertex[size_t(cut.wedge_vertex[w])]) continue;
      for (int c = 0; c < 2; ++c) {
        const size_t xi = 2 * w + size_t(c);
        if (var[xi] >= 0 && std::isnan(root_value[size_t(var[xi])]))
          root_value[size_t(var[xi])] = sign[xi] * (in.reference[w][size_t(c)] - offset[xi]);
      }
    }
    std::vector<int> renumber(size_t(nvar), -1);
    int kept = 0;
    for (int j = 0; j < nvar; ++j)
      if (std::isnan(root_value[size_t(j)])) renumber[size_t(j)] = kept++;
    for (size_t i = 0; i < 2 * nw; ++i) {
      if (var[i] < 0) continue;
      const double rv = root_value[size_t(var[i])];
      if (std::isnan(rv)) {
        var[i] = renumber[size_t(var[i])];
      } else {
        offset[i] += sign[i] * rv, var[i] = -1, ++rep.pinned_coordinates;
      }
    }
    nvar = kept, analysed = false;
    ++rep.pin_rounds;
  }
  if (best + 1 != rep.flipped.size()) out.uv = std::move(best_uv);
  rep.kept_round = int(best);
  rep.folds = rep.flipped[best];

  for (const FaceGeometry& fg : geo)
    for (int c = 0; c < 2; ++c) {
      double g[2] = {0, 0};
      for (int i = 0; i < 3; ++i)
        for (int d = 0; d < 2; ++d) g[d] += out.uv[size_t(fg.wedge[i])][size_t(c)] * fg.grad[i][d];
      g[c] -= in.scale;
      rep.energy += fg.area * (g[0] * g[0] + g[1] * g[1]);
    }
  for (const SoftPoint& sp : in.soft) {
    const FaceGeometry& fg = geo[size_t(sp.face)];
    for (int c = 0; c < 2; ++c) {
      double x = -sp.target[size_t(c)];
      for (int j = 0; j < 3; ++j) x += sp.bary[size_t(j)] * out.uv[size_t(fg.wedge[j])][size_t(c)];
      rep.soft_energy += sp.weight * x * x;
    }
  }
  rep.max_transition_residual = maxTransitionResidual(mesh, cut, in.translation, out.uv);
  for (auto e : mesh.edges()) {
    const IsoEdge ie = isoEdge(mesh, cut, in.iso_edge, e, opt.iso_alignment_tolerance);
    if (ie.coord < 0) continue;
    const size_t c = size_t(ie.coord);
    rep.max_iso_residual = std::max(rep.max_iso_residual,
                                    std::abs(out.uv[size_t(cut.corner_wedge[size_t(mesh.next_halfedge_handle(ie.h).idx())])][c] -
                                             out.uv[size_t(cut.corner_wedge[size_t(ie.h.idx())])][c]));
  }
  for (int cone : cut.cones)
    for (size_t w = 0; w < nw; ++w)
      if (cut.wedge_vertex[w] == cone) {
        out.cone_uv.push_back(out.uv[w]);
        break;
      }
  return R::success(std::move(out));
}

}  // namespace isoquad
