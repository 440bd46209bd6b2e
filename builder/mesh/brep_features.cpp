#include "mesh/brep_features.h"

#include <algorithm>
#include <cmath>

#include "mesh/feature_curves.h"

namespace isoquad {

bool isBrepFeature(const cad::CadEdge& e, const FeatureOptions& options) {
  return e.kind == cad::EdgeKind::kFree || (e.kind == cad::EdgeKind::kCrease && e.crease_deg > options.sharp_angle_deg);
}

FeatureGraph detectBrepFeatures(TriMesh& mesh, const BrepTags& brep, const FeatureOptions& options) {
  OpenMesh::EPropHandleT<bool> feature;
  OpenMesh::VPropHandleT<bool> corner;
  OpenMesh::EPropHandleT<int> brep_edge;
  OpenMesh::VPropHandleT<int> brep_vertex;
  if (!mesh.get_property_handle(feature, kPropFeatureEdge)) mesh.add_property(feature, kPropFeatureEdge);
  if (!mesh.get_property_handle(corner, kPropCorner)) mesh.add_property(corner, kPropCorner);
  mesh.get_property_handle(brep_edge, kPropBrepEdge);
  mesh.get_property_handle(brep_vertex, kPropBrepVertex);

  std::vector<char> chosen(brep.edges.size());
  for (size_t i = 0; i < brep.edges.size(); ++i) chosen[i] = isBrepFeature(brep.edges[i], options);
  FeatureGraph g;
  std::vector<char> is_feature(mesh.n_edges(), 0), is_corner(mesh.n_vertices(), 0);
  for (auto e : mesh.edges()) {
    const int b = mesh.property(brep_edge, e);
    const bool boundary = mesh.is_boundary(e);
    const bool is = boundary || (b >= 0 && chosen[size_t(b)]);
    mesh.property(feature, e) = is;
    is_feature[size_t(e.idx())] = is;
    if (boundary) ++g.boundary_edges;
    else if (is) ++g.sharp_edges;
  }

  // Directions leaving each B-Rep vertex along its feature edges (a closed edge: both ends).
  std::vector<std::vector<Vec3>> leaving(brep.summary.vertices);
  for (size_t i = 0; i < brep.edges.size(); ++i)
    if (chosen[i])
      for (int k = 0; k < 2; ++k) {
        const int v = brep.edges[i].vertices[size_t(k)];
        const auto& t = brep.edges[i].out_tangent[size_t(k)];
        if (v >= 0 && size_t(v) < leaving.size()) leaving[size_t(v)].push_back(Vec3(t[0], t[1], t[2]));
      }
  const std::vector<int> degree = featureDegrees(mesh, is_feature);
  for (auto v : mesh.vertices()) {
    const int b = mesh.property(brep_vertex, v), d = degree[size_t(v.idx())];
    bool is = b >= 0 && d > 0 && d != 2;
    if (b >= 0 && d == 2) {
      const auto& dir = leaving[size_t(b)];
      if (dir.size() == 2 && dir[0].sqrnorm() > 0 && dir[1].sqrnorm() > 0) {
        // Straight on: the two directions are opposite (180 deg apart); the turn is 180 - that.
        const double c = std::clamp(OpenMesh::dot(dir[0], dir[1]), -1.0, 1.0);
        is = 180.0 - std::acos(c) * 180.0 / M_PI > options.corner_turn_deg;
      }
      g.turn_corners += is;
    }
    mesh.property(corner, v) = is;
    is_corner[size_t(v.idx())] = is;
    if (is) {
      g.corners.push_back(v.idx());
      ++g.corner_degrees[d];
    }
  }
  chainFeatureCurves(mesh, is_feature, is_corner, g);
  return g;
}

}  // namespace isoquad
