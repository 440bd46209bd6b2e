#include "param/global/chart_translations.h"

#include <cmath>
#include <string>

#include "param/global/message.h"

namespace isoquad {
namespace {

using OpenMesh::HalfedgeHandle;

UV add(UV a, UV b) { return {a[0] + b[0], a[1] + b[1]}; }
UV sub(UV a, UV b) { return {a[0] - b[0], a[1] - b[1]}; }
double dist(UV a, UV b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }

// The face's chart carried into the developed chart: x -> R^q x + tau.
struct ChartMap {
  int q = 0;
  UV tau{0, 0};
  UV operator()(UV x) const { return add(rotateQuarter(q, x), tau); }
};

}  // namespace

Result<ChartTranslations> translationsFromCharts(const TriMesh& mesh, const CutGraph& cut, const std::vector<UV>& corner_uv,
                                                 double tolerance) {
  using R = Result<ChartTranslations>;
  const size_t nf = mesh.n_faces();
  if (corner_uv.size() != mesh.n_halfedges())
    return R::failure("chart translations: " + std::to_string(corner_uv.size()) + " corner points for " +
                      std::to_string(mesh.n_halfedges()) + " halfedges");
  if (cut.tree_parent_edge.size() != nf) return R::failure("chart translations: the cut graph is not of this mesh");
  auto chart = [&](HalfedgeHandle h) { return corner_uv[size_t(h.idx())]; };
  // Faces in tree order (parents first).
  std::vector<std::vector<int>> children(nf);
  for (size_t f = 0; f < nf; ++f) {
    const int e = cut.tree_parent_edge[f];
    if (e < 0) continue;
    const auto h = mesh.halfedge_handle(OpenMesh::EdgeHandle(e), 0);
    const int a = mesh.face_handle(h).idx(), b = mesh.face_handle(mesh.opposite_halfedge_handle(h)).idx();
    children[size_t(a == int(f) ? b : a)].push_back(int(f));
  }
  std::vector<ChartMap> map(nf);
  std::vector<int> order{0};
  for (size_t i = 0; i < order.size(); ++i)
    for (int c : children[size_t(order[i])]) {
      const auto fc = OpenMesh::FaceHandle(c);
      const auto e = OpenMesh::EdgeHandle(cut.tree_parent_edge[size_t(c)]);
      HalfedgeHandle hc = mesh.halfedge_handle(e, 0);
      if (mesh.face_handle(hc) != fc) hc = mesh.opposite_halfedge_handle(hc);
      const HalfedgeHandle hp = mesh.opposite_halfedge_handle(hc);  // in the parent, the other way round
      const ChartMap& P = map[size_t(order[i])];
      // Shared vertices a = from(hc) = to(hp), b = to(hc) = from(hp).
      const UV ca = chart(hc), cb = chart(mesh.next_halfedge_handle(hc));
      const UV da = P(chart(mesh.next_halfedge_handle(hp))), db = P(chart(hp));
      const UV want = sub(db, da), have = sub(cb, ca);
      int best = 0;
      double best_dot = -1e300;
      for (int q = 0; q < 4; ++q) {
        const UV r = rotateQuarter(q, have);
        const double d = r[0] * want[0] + r[1] * want[1];
        if (d > best_dot) best_dot = d, best = q;
      }
      ChartMap& C = map[size_t(c)];
      C.q = best;
      C.tau = sub(da, rotateQuarter(best, ca));
      if (dist(C(cb), db) > tolerance * (1 + std::hypot(db[0], db[1])))
        return R::failure("chart translations: the charts of faces " + std::to_string(order[i]) + " and " + std::to_string(c) +
                          " do not differ by a quarter-turn rotation and a translation across edge " +
                          std::to_string(e.idx()) + " (off by " + param::num(dist(C(cb), db)) + ")");
      order.push_back(c);
    }

  // The quarter that aligns the developed map's u gradient with d1, by area.
  double vote[4] = {0, 0, 0, 0};
  std::vector<int> face_quarter(nf, 0);
  for (auto f : mesh.faces()) {
    HalfedgeHandle h = mesh.halfedge_handle(f);
    Vec3 p[3];
    UV x[3];
    for (int i = 0; i < 3; ++i, h = mesh.next_halfedge_handle(h))
      p[i] = mesh.point(mesh.from_vertex_handle(h)), x[i] = map[size_t(f.idx())](chart(h));
    // grad u of the linear interpolant, in the face's (d1, d2) frame.
    const Vec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
    const size_t fi = size_t(f.idx());
    const double a11 = OpenMesh::dot(e1, cut.d1[fi]), a12 = OpenMesh::dot(e1, cut.d2[fi]);
    const double a21 = OpenMesh::dot(e2, cut.d1[fi]), a22 = OpenMesh::dot(e2, cut.d2[fi]);
    const double det = a11 * a22 - a12 * a21;
    if (det == 0) continue;
    const double du1 = x[1][0] - x[0][0], du2 = x[2][0] - x[0][0];
    const double g1 = (a22 * du1 - a12 * du2) / det, g2 = (-a21 * du1 + a11 * du2) / det;
    const double ang = std::atan2(g2, g1);
    face_quarter[fi] = int(((std::lround(ang / (M_PI / 2)) % 4) + 4) % 4);
    vote[face_quarter[fi]] += det;
  }
  ChartTranslations out;
  for (int q = 1; q < 4; ++q)
    if (vote[q] > vote[out.quarter]) out.quarter = q;
  for (size_t f = 0; f < nf; ++f) out.misaligned_faces += face_quarter[f] != out.quarter;
  for (ChartMap& m : map) m.q += out.quarter, m.tau = rotateQuarter(out.quarter, m.tau);

  // Per wedge, checking the corners agree.
  const size_t nw = cut.wedge_vertex.size();
  out.wedge_uv.assign(nw, UV{0, 0});
  std::vector<char> seen(nw, 0);
  for (auto h : mesh.halfedges()) {
    if (mesh.is_boundary(h)) continue;
    const size_t w = size_t(cut.corner_wedge[size_t(h.idx())]);
    const UV x = map[size_t(mesh.face_handle(h).idx())](chart(h));
    if (!seen[w]) {
      out.wedge_uv[w] = x, seen[w] = 1;
    } else if (dist(out.wedge_uv[w], x) > tolerance * (1 + std::hypot(x[0], x[1]))) {
      return R::failure("chart translations: the reference is not seamless at vertex " +
                        std::to_string(mesh.from_vertex_handle(h).idx()) + " (off the cut; its charts differ by " +
                        param::num(dist(out.wedge_uv[w], x)) + ")");
    }
  }

  // Per arc, where its sides meet.
  out.translation.assign(cut.arcs.size(), UV{0, 0});
  for (size_t a = 0; a < cut.arcs.size(); ++a) {
    const CutArc& arc = cut.arcs[a];
    bool first = true;
    for (int hi : arc.halfedges) {
      const HalfedgeHandle h(hi), o = mesh.opposite_halfedge_handle(h);
      const int lw[2] = {cut.corner_wedge[size_t(h.idx())], cut.corner_wedge[size_t(mesh.next_halfedge_handle(h).idx())]};
      const int rw[2] = {cut.corner_wedge[size_t(mesh.next_halfedge_handle(o).idx())], cut.corner_wedge[size_t(o.idx())]};
      for (int i = 0; i < 2; ++i) {
        const UV t = sub(out.wedge_uv[size_t(rw[i])], rotateQuarter(arc.k, out.wedge_uv[size_t(lw[i])]));
        if (first) {
          out.translation[a] = t, first = false;
        } else if (dist(t, out.translation[a]) > tolerance * (1 + std::hypot(t[0], t[1]))) {
          return R::failure("chart translations: across cut arc " + std::to_string(a) + " (vertices " +
                            std::to_string(arc.start) + " to " + std::to_string(arc.end) +
                            ") the reference's two sides do not differ by the field's rotation (" + std::to_string(arc.k) +
                            " quarter turns) and one translation: it changes by " + param::num(dist(t, out.translation[a])));
        }
      }
    }
  }
  return R::success(std::move(out));
}

Result<std::vector<std::array<int, 2>>> integerTranslations(const ChartTranslations& t, double tolerance) {
  using R = Result<std::vector<std::array<int, 2>>>;
  std::vector<std::array<int, 2>> out;
  for (size_t a = 0; a < t.translation.size(); ++a) {
    std::array<int, 2> n{};
    for (int c = 0; c < 2; ++c) {
      const double x = t.translation[a][size_t(c)];
      if (!(std::abs(x - std::round(x)) <= tolerance) || std::abs(x) > 1e9)
        return R::failure("chart translations: cut arc " + std::to_string(a) + " has translation " +
                          param::num(t.translation[a][0]) + ", " + param::num(t.translation[a][1]) + ": not an integer");
      n[size_t(c)] = int(std::lround(x));
    }
    out.push_back(n);
  }
  return R::success(std::move(out));
}

}  // namespace isoquad
