#include "mesh/sharp_features.h"

#include <algorithm>
#include <cmath>

#include "mesh/brep_features.h"
#include "mesh/brep_tags.h"
#include "mesh/feature_curves.h"

namespace isoquad {
namespace {

Vec3 faceNormal(const TriMesh& m, TriMesh::FaceHandle f) {
  auto h = m.halfedge_handle(f);
  const Vec3 &a = m.point(m.from_vertex_handle(h)), &b = m.point(m.to_vertex_handle(h)),
             &c = m.point(m.to_vertex_handle(m.next_halfedge_handle(h)));
  Vec3 n = OpenMesh::cross(b - a, c - a);
  double len = n.norm();
  return len > 0 ? n / len : n;
}

double angleDeg(const Vec3& a, const Vec3& b) {
  double c = std::clamp(OpenMesh::dot(a, b), -1.0, 1.0);
  return std::acos(c) * 180.0 / M_PI;
}

}  // namespace

FeatureGraph detectSharpFeatures(TriMesh& mesh, const FeatureOptions& options) {
  if (const BrepTags* brep = brepTags(mesh)) return detectBrepFeatures(mesh, *brep, options);
  OpenMesh::EPropHandleT<bool> feature;
  OpenMesh::VPropHandleT<bool> corner;
  if (!mesh.get_property_handle(feature, kPropFeatureEdge)) mesh.add_property(feature, kPropFeatureEdge);
  if (!mesh.get_property_handle(corner, kPropCorner)) mesh.add_property(corner, kPropCorner);

  FeatureGraph g;
  std::vector<Vec3> fn(mesh.n_faces());
  for (auto f : mesh.faces()) fn[f.idx()] = faceNormal(mesh, f);
  for (auto e : mesh.edges()) {
    bool is = false;
    if (mesh.is_boundary(e)) {
      is = true;
      ++g.boundary_edges;
    } else {
      auto a = mesh.face_handle(mesh.halfedge_handle(e, 0)), b = mesh.face_handle(mesh.halfedge_handle(e, 1));
      // The angle between the two normals is the deviation from flat (0 = coplanar).
      if (angleDeg(fn[a.idx()], fn[b.idx()]) > options.sharp_angle_deg) {
        is = true;
        ++g.sharp_edges;
      }
    }
    mesh.property(feature, e) = is;
  }

  // Degree of each vertex in the feature graph, then corners.
  const std::vector<int> degree = featureDegrees(mesh, feature);
  for (auto v : mesh.vertices()) {
    bool is = degree[v.idx()] > 0 && degree[v.idx()] != 2;
    if (degree[v.idx()] == 2) {
      Vec3 dir[2];
      int k = 0;
      for (auto h : mesh.voh_range(v))
        if (mesh.property(feature, mesh.edge_handle(h)))
          dir[k++] = (mesh.point(mesh.to_vertex_handle(h)) - mesh.point(v)).normalized();
      // Straight on: the two edges point opposite ways (angle 180); the turn is 180 - angle.
      if (180.0 - angleDeg(dir[0], dir[1]) > options.corner_turn_deg) {
        is = true;
        ++g.turn_corners;
      }
    }
    mesh.property(corner, v) = is;
    if (is) {
      g.corners.push_back(v.idx());
      ++g.corner_degrees[degree[v.idx()]];
    }
  }

  chainFeatureCurves(mesh, g);
  return g;
}

}  // namespace isoquad
