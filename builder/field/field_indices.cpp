#include "field/field_indices.h"

#include <cmath>

namespace isoquad::field {

std::vector<int> fieldIndices(const TriMesh& mesh, const Connection& c, const std::vector<double>& theta,
                              const std::vector<double>& rotation) {
  std::vector<int> index(mesh.n_vertices(), 0);
  for (auto v : mesh.vertices()) {
    if (mesh.valence(v) == 0) continue;
    if (!mesh.is_boundary(v)) {
      // Index = (angle defect + the field's turn round the vertex, relative to transport) / 2 pi.
      double turn = 2 * kPi;
      for (auto h : mesh.voh_range(v))
        turn += crossingSign(mesh, h) * rotation[size_t(mesh.edge_handle(h).idx())] - cornerAngleAtStart(mesh, h);
      index[size_t(v.idx())] = int(std::lround(turn / kQuarter));
      continue;
    }
    // Boundary: the fan from the outgoing boundary edge that has a face, counter-clockwise to
    // the one that has none; n quarter turns = (corner + psi_last - psi_first - sum rotation) / 90deg.
    OpenMesh::HalfedgeHandle first;
    for (auto h : mesh.voh_range(v))
      if (!mesh.is_boundary(h) && mesh.is_boundary(mesh.edge_handle(h))) first = h;
    if (!first.is_valid()) continue;
    auto edgeAngle = [&](OpenMesh::HalfedgeHandle h, int f) {  // outgoing edge h's direction in face f
      return angleInFace(c, f, mesh.point(mesh.to_vertex_handle(h)) - mesh.point(mesh.from_vertex_handle(h)));
    };
    const int f0 = mesh.face_handle(first).idx();
    const double psi_first = wrapAngle(theta[size_t(f0)] - edgeAngle(first, f0), kQuarter);
    double angle = cornerAngleAtStart(mesh, first), turned = 0;
    OpenMesh::HalfedgeHandle cur = first;
    for (size_t guard = 0; guard <= mesh.valence(v); ++guard) {
      const auto next = ccwOutgoing(mesh, cur);
      if (mesh.is_boundary(next)) {
        const int fk = mesh.face_handle(cur).idx();
        const double psi_last = wrapAngle(theta[size_t(fk)] - edgeAngle(next, fk), kQuarter);
        index[size_t(v.idx())] = 2 - int(std::lround((angle + psi_last - psi_first - turned) / kQuarter));
        break;
      }
      turned += crossingSign(mesh, next) * rotation[size_t(mesh.edge_handle(next).idx())];
      angle += cornerAngleAtStart(mesh, next);
      cur = next;
    }
  }
  return index;
}

std::vector<int> cornerIndices(const TriMesh& mesh, const FeatureStructure& fs) {
  std::vector<int> index(mesh.n_vertices(), 0);
  for (auto v : mesh.vertices()) {
    if (!fs.feature_vertex[size_t(v.idx())]) continue;
    int quarters = 0;
    for (int s : fs.vertex_sectors[size_t(v.idx())]) quarters += cornerQuarters(fs.sectors[size_t(s)].angle);
    index[size_t(v.idx())] = (mesh.is_boundary(v) ? 2 : 4) - quarters;
  }
  return index;
}

}  // namespace isoquad::field
