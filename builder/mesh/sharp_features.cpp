#include "mesh/sharp_features.h"

#include <algorithm>
#include <cmath>

#include "mesh/brep_features.h"
#include "mesh/brep_tags.h"
#include "mesh/feature_curves.h"
#include "mesh/feature_decision.h"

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

std::vector<double> edgeDihedrals(const TriMesh& mesh) {
  std::vector<Vec3> fn(mesh.n_faces());
  for (auto f : mesh.faces()) fn[size_t(f.idx())] = faceNormal(mesh, f);
  std::vector<double> out(mesh.n_edges(), 0.0);
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) continue;
    auto a = mesh.face_handle(mesh.halfedge_handle(e, 0)), b = mesh.face_handle(mesh.halfedge_handle(e, 1));
    // The angle between the two normals is the deviation from flat (0 = coplanar).
    out[size_t(e.idx())] = angleDeg(fn[size_t(a.idx())], fn[size_t(b.idx())]);
  }
  return out;
}

FeatureGraph featureGraphOfEdges(const TriMesh& mesh, std::vector<char> feature, double corner_turn_deg) {
  FeatureGraph g;
  feature.resize(mesh.n_edges(), 0);
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) {
      feature[size_t(e.idx())] = 1;
      ++g.boundary_edges;
    } else if (feature[size_t(e.idx())]) {
      ++g.sharp_edges;
    }
  }
  auto is_feature = [&](TriMesh::HalfedgeHandle h) { return feature[size_t(mesh.edge_handle(h).idx())] != 0; };

  // Degree of each vertex in the feature graph, then corners.
  const std::vector<int> degree = featureDegrees(mesh, feature);
  std::vector<char> corner(mesh.n_vertices(), 0);
  for (auto v : mesh.vertices()) {
    const int d = degree[size_t(v.idx())];
    bool is = d > 0 && d != 2;
    if (d == 2) {
      Vec3 dir[2];
      int k = 0;
      for (auto h : mesh.voh_range(v))
        if (is_feature(h)) dir[k++] = (mesh.point(mesh.to_vertex_handle(h)) - mesh.point(v)).normalized();
      // Straight on: the two edges point opposite ways (angle 180); the turn is 180 - angle.
      if (180.0 - angleDeg(dir[0], dir[1]) > corner_turn_deg) {
        is = true;
        ++g.turn_corners;
      }
    }
    corner[size_t(v.idx())] = is;
    if (is) {
      g.corners.push_back(v.idx());
      ++g.corner_degrees[d];
    }
  }

  chainFeatureCurves(mesh, feature, corner, g);
  return g;
}

FeatureGraph detectSharpFeatures(TriMesh& mesh, const FeatureOptions& options) {
  // A mesh read from CAD takes its B-Rep's crease edges, and no family decision: the decision
  // exists because a triangulation alone can flip a curve's sharpness, while the B-Rep edges are
  // the same on every instance whatever the triangulation (options.reference is not consulted).
  if (const BrepTags* brep = brepTags(mesh)) return detectBrepFeatures(mesh, *brep, options);
  FeatureDecision d = decideFeatures(mesh, options);
  FeatureGraph g = std::move(d.graph);

  OpenMesh::EPropHandleT<bool> feature;
  OpenMesh::VPropHandleT<bool> corner;
  if (!mesh.get_property_handle(feature, kPropFeatureEdge)) mesh.add_property(feature, kPropFeatureEdge);
  if (!mesh.get_property_handle(corner, kPropCorner)) mesh.add_property(corner, kPropCorner);
  for (auto e : mesh.edges()) mesh.property(feature, e) = mesh.is_boundary(e) || d.feature_edge[size_t(e.idx())];
  for (auto v : mesh.vertices()) mesh.property(corner, v) = false;
  for (int c : g.corners) mesh.property(corner, TriMesh::VertexHandle(c)) = true;
  return g;
}

std::string featureRefusal(const FeatureGraph& g) {
  auto some = [](const std::vector<std::string>& v) {
    std::string out;
    for (size_t i = 0; i < v.size() && i < 3; ++i) out += (i ? "; " : "") + v[i];
    if (v.size() > 3) out += "; and " + std::to_string(v.size() - 3) + " more";
    return out;
  };
  if (!g.differences.empty()) return "sharp features differ from the reference's: " + some(g.differences);
  if (!g.dangling.empty())
    return some(g.dangling) + ": no layout construction ends arcs inside a region yet (a strong curve is kept, not dropped)";
  return "";
}

}  // namespace isoquad
