#include "field/cross_field.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include "field/connection.h"
#include "field/feature_sectors.h"
#include "field/field_indices.h"
#include "field/trivial_connection.h"
#include "mesh/curvature.h"
#include "mesh/sharp_features.h"

namespace isoquad {
namespace {

using namespace field;

// Quarter turns removed from each sector's nearest count so a prescribed feature vertex gets
// its index: each turn goes to the sector it costs the least angle in (sectors of one face
// cannot turn).
Result<std::vector<int>> sectorShifts(const TriMesh& mesh, const FeatureStructure& fs, const std::vector<int>& corner4,
                                      const std::vector<PrescribedSingularity>& prescribed,
                                      const std::vector<PrescribedCorner>& corners) {
  using R = Result<std::vector<int>>;
  std::vector<int> shift(fs.sectors.size(), 0);
  std::vector<int> named(fs.sectors.size(), 0);
  std::vector<char> is_named(fs.sectors.size(), 0);
  for (const PrescribedCorner& pc : corners) {
    if (pc.vertex < 0 || size_t(pc.vertex) >= mesh.n_vertices() || !fs.feature_vertex[size_t(pc.vertex)])
      return R::failure("cross field: prescribed corner at vertex " + std::to_string(pc.vertex) +
                        ", which is not a vertex on a feature or the boundary");
    int found = -1;
    for (int si : fs.vertex_sectors[size_t(pc.vertex)]) {
      const Sector& sec = fs.sectors[size_t(si)];
      bool in = sec.first_face == pc.face;
      for (auto h : sec.crossed) in |= mesh.face_handle(h).idx() == pc.face;
      if (in) found = si;
    }
    if (found < 0)
      return R::failure("cross field: prescribed corner at vertex " + std::to_string(pc.vertex) + ": face " +
                        std::to_string(pc.face) + " is not one of its faces");
    named[size_t(found)] += pc.quarters, is_named[size_t(found)] = 1;
  }
  for (size_t si = 0; si < fs.sectors.size(); ++si) {
    if (!is_named[si]) continue;
    const Sector& sec = fs.sectors[si];
    shift[si] = named[si] - cornerQuarters(sec.angle);
    if (shift[si] != 0 && sec.crossed.empty())
      return R::failure("cross field: vertex " + std::to_string(sec.vertex) + " cannot take " + std::to_string(named[si]) +
                        " quarter turns in a corner that is a single triangle");
  }
  for (const PrescribedSingularity& p : prescribed) {
    if (!fs.feature_vertex[size_t(p.vertex)]) continue;
    int need = corner4[size_t(p.vertex)] - p.index4;  // quarter turns to add to the sectors
    while (need != 0) {
      const int step = need > 0 ? 1 : -1;
      int best = -1;
      double cost = 1e300;
      for (int s : fs.vertex_sectors[size_t(p.vertex)]) {
        const Sector& sec = fs.sectors[size_t(s)];
        const int q = cornerQuarters(sec.angle) + shift[size_t(s)] + step;
        if (sec.crossed.empty() || q < 0) continue;
        const double c = std::abs(sec.angle - q * kQuarter);
        if (c < cost) cost = c, best = s;
      }
      if (best < 0)
        return R::failure("cross field: vertex " + std::to_string(p.vertex) + " cannot take index " +
                                                 std::to_string(p.index4) + "/4: its corners are single triangles");
      shift[size_t(best)] += step;
      need -= step;
    }
  }
  return R::success(std::move(shift));
}

// Rotates each region that no feature orients to the reliable principal curvature directions;
// returns the faces that voted.
size_t alignFreeRegions(const TriMesh& mesh, const Connection& c, const FeatureStructure& fs,
                        const CrossFieldOptions& o, std::vector<double>& theta, size_t& free_regions) {
  std::vector<char> oriented(size_t(fs.regions), 0);
  for (auto f : mesh.faces())
    if (fs.constraint_edge[size_t(f.idx())] >= 0) oriented[size_t(fs.region[size_t(f.idx())])] = 1;
  free_regions = size_t(std::count(oriented.begin(), oriented.end(), 0));
  if (free_regions == 0 || !o.align_curvature) return 0;

  TriMesh copy = mesh;  // the curvature fit stores its results as properties
  computePrincipalCurvatures(copy);
  OpenMesh::VPropHandleT<double> k1, k2;
  OpenMesh::VPropHandleT<Vec3> d1;
  copy.get_property_handle(k1, kPropK1), copy.get_property_handle(k2, kPropK2), copy.get_property_handle(d1, kPropD1);
  const double edge = meanEdgeLength(mesh);
  std::vector<double> aniso(mesh.n_vertices(), std::nan(""));
  for (auto v : copy.vertices()) aniso[size_t(v.idx())] = std::abs(copy.property(k1, v) - copy.property(k2, v));
  std::vector<char> reliable(mesh.n_vertices(), 0);
  for (auto v : mesh.vertices()) {
    const double a = aniso[size_t(v.idx())];
    if (!std::isfinite(a) || a * edge < o.min_anisotropy) continue;
    double var = 0;
    int k = 0;
    for (auto w : mesh.vv_range(v))
      if (std::isfinite(aniso[size_t(w.idx())])) var += std::pow(aniso[size_t(w.idx())] - a, 2), ++k;
    reliable[size_t(v.idx())] = k > 0 && a > o.reliable_contrast * std::sqrt(var / k);
  }
  std::vector<std::complex<double>> vote(size_t(fs.regions), 0.0);
  size_t voted = 0;
  for (auto f : mesh.faces()) {
    const size_t g = size_t(fs.region[size_t(f.idx())]);
    if (oriented[g]) continue;
    std::complex<double> z = 0;
    for (auto v : mesh.fv_range(f))
      if (reliable[size_t(v.idx())])
        z += aniso[size_t(v.idx())] * std::polar(1.0, 4 * (angleInFace(c, f.idx(), copy.property(d1, v)) - theta[size_t(f.idx())]));
    if (z == 0.0) continue;
    vote[g] += mesh.calc_face_area(f) * z;
    ++voted;
  }
  for (auto f : mesh.faces()) {
    const size_t g = size_t(fs.region[size_t(f.idx())]);
    if (!oriented[g] && vote[g] != 0.0) theta[size_t(f.idx())] += std::arg(vote[g]) / 4;
  }
  return voted;
}

}  // namespace

std::vector<char> sharpFeatureEdges(const TriMesh& mesh) {
  std::vector<char> out(mesh.n_edges(), 0);
  OpenMesh::EPropHandleT<bool> p;
  if (!mesh.get_property_handle(p, kPropFeatureEdge)) return out;
  for (auto e : mesh.edges()) out[size_t(e.idx())] = mesh.property(p, e) && !mesh.is_boundary(e);
  return out;
}

Result<CrossField> computeCrossField(const TriMesh& mesh, const CrossFieldInput& input, const CrossFieldOptions& options) {
  using R = Result<CrossField>;
  if (!input.feature_edge.empty() && input.feature_edge.size() != mesh.n_edges())
    return R::failure("cross field: feature_edge has " + std::to_string(input.feature_edge.size()) + " entries for " +
                      std::to_string(mesh.n_edges()) + " edges");
  if (mesh.n_faces() == 0) return R::failure("cross field: the mesh has no faces");
  std::vector<int> index4(mesh.n_vertices(), 0);
  std::vector<int> expected4;
  std::vector<char> prescribed(mesh.n_vertices(), 0);
  for (const PrescribedSingularity& p : input.singularities) {
    if (p.vertex < 0 || size_t(p.vertex) >= mesh.n_vertices())
      return R::failure("cross field: prescribed singularity at vertex " + std::to_string(p.vertex) + ", the mesh has " +
                        std::to_string(mesh.n_vertices()) + " vertices");
    if (prescribed[size_t(p.vertex)])
      return R::failure("cross field: vertex " + std::to_string(p.vertex) + " is prescribed twice");
    prescribed[size_t(p.vertex)] = 1, index4[size_t(p.vertex)] = p.index4;
  }

  const Connection c = levelCivitaConnection(mesh);
  const FeatureStructure fs = featureStructure(mesh, input.feature_edge);
  expected4 = cornerIndices(mesh, fs);
  for (const PrescribedCorner& pc : input.corners)
    if (pc.vertex >= 0 && size_t(pc.vertex) < mesh.n_vertices() && prescribed[size_t(pc.vertex)])
      return R::failure("cross field: vertex " + std::to_string(pc.vertex) + " has both a singularity and corners prescribed");
  auto shift = sectorShifts(mesh, fs, expected4, input.singularities, input.corners);
  if (!shift) return R::failure(shift.error);
  for (const PrescribedSingularity& p : input.singularities) expected4[size_t(p.vertex)] = p.index4;
  for (const PrescribedCorner& pc : input.corners) {  // the vertex's index with its sectors' counts
    int quarters = 0;
    for (int si : fs.vertex_sectors[size_t(pc.vertex)])
      quarters += cornerQuarters(fs.sectors[size_t(si)].angle) + shift.value[size_t(si)];
    expected4[size_t(pc.vertex)] = (mesh.is_boundary(TriMesh::VertexHandle(pc.vertex)) ? 2 : 4) - quarters;
    prescribed[size_t(pc.vertex)] = 1;
  }

  auto tc = solveTrivialConnection(mesh, c, fs, index4, shift.value, options.max_rounds);
  if (!tc) return R::failure(tc.error);
  std::vector<double> theta = std::move(tc.value.theta);

  CrossField out;
  CrossFieldReport& rep = out.report;
  rep.regions = size_t(fs.regions);
  rep.global_rows = tc.value.global_rows;
  rep.rounds = tc.value.rounds;
  rep.curvature_faces = alignFreeRegions(mesh, c, fs, options, theta, rep.free_regions);

  out.direction.resize(mesh.n_faces());
  for (auto f : mesh.faces()) {
    theta[size_t(f.idx())] = wrapAngle(theta[size_t(f.idx())], kQuarter);
    out.direction[size_t(f.idx())] = vectorInFace(c, f.idx(), theta[size_t(f.idx())]);
  }
  out.constraint_edge = fs.constraint_edge;
  out.matching.assign(mesh.n_edges(), -1);
  out.rotation.assign(mesh.n_edges(), 0.0);
  std::vector<double> visible(mesh.n_edges(), 0.0);  // the turn less its nearest quarter
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) continue;
    const auto h0 = mesh.halfedge_handle(e, 0);
    const int b = mesh.face_handle(h0).idx(), a = mesh.face_handle(mesh.opposite_halfedge_handle(h0)).idx();
    const size_t i = size_t(e.idx());
    const double turn = theta[size_t(b)] - theta[size_t(a)] - c.kappa[i];
    // Off features the turn is the trivial connection's adjustment (exactly the prescribed
    // indices, whatever its size); on feature edges it is what the alignment leaves.
    visible[i] = wrapAngle(turn, kQuarter);
    out.rotation[i] = fs.feature[i] ? visible[i] : tc.value.x[i];
    const long p = std::lround((turn - out.rotation[i]) / kQuarter);
    out.matching[i] = int(((p % 4) + 4) % 4);
    rep.energy += c.weight[i] * out.rotation[i] * out.rotation[i];
    if (!fs.feature[i]) rep.max_rotation = std::max(rep.max_rotation, std::abs(out.rotation[i]));
    rep.ambiguous_edges += std::abs(out.rotation[i]) >= kQuarter / 2 - 1e-9;
  }
  for (auto e : mesh.edges()) {
    if (!fs.feature[size_t(e.idx())]) continue;
    const auto h0 = mesh.halfedge_handle(e, 0);
    const Vec3 d = mesh.point(mesh.to_vertex_handle(h0)) - mesh.point(mesh.from_vertex_handle(h0));
    for (int k = 0; k < 2; ++k) {
      const auto f = mesh.face_handle(mesh.halfedge_handle(e, k));
      if (!f.is_valid()) continue;
      const double r = std::abs(wrapAngle(theta[size_t(f.idx())] - angleInFace(c, f.idx(), d), kQuarter));
      rep.alignment_max = std::max(rep.alignment_max, r);
      if (fs.constraint_edge[size_t(f.idx())] == e.idx()) rep.constraint_alignment_max = std::max(rep.constraint_alignment_max, r);
    }
  }
  const std::vector<int> index = fieldIndices(mesh, c, theta, out.rotation);
  const std::vector<int> seen = fieldIndices(mesh, c, theta, visible);
  for (auto v : mesh.vertices()) {
    const size_t i = size_t(v.idx());
    if (seen[i] != expected4[i]) rep.seen_elsewhere.push_back(v.idx());
    if (index[i] == 0 && expected4[i] == 0) continue;
    Singularity s;
    s.vertex = v.idx(), s.index4 = index[i], s.expected4 = expected4[i];
    s.kind = index[i] != expected4[i] ? SingularityKind::Unexpected
             : prescribed[i]          ? SingularityKind::Prescribed
                                      : SingularityKind::FeatureCorner;
    rep.unexpected += s.kind == SingularityKind::Unexpected;
    rep.singularities.push_back(s);
  }
  return R::success(std::move(out));
}

}  // namespace isoquad
