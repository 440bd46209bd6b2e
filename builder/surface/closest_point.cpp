// A CGAL AABB tree of the mesh's triangles, each primitive knowing its face.
#include "surface/closest_point.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <vector>

namespace isoquad {

namespace {
using K = CGAL::Simple_cartesian<double>;
using Triangle = K::Triangle_3;
using Primitive = CGAL::AABB_triangle_primitive<K, std::vector<Triangle>::const_iterator>;
using AabbTree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
}  // namespace

struct ClosestPoint::Tree {
  std::vector<Triangle> triangles;
  std::vector<int> face;  // per triangle
  AabbTree tree;
};

ClosestPoint::ClosestPoint(const TriMesh& mesh) : mesh_(mesh), tree_(std::make_unique<Tree>()) {
  auto pt = [&](OpenMesh::VertexHandle v) {
    const Vec3& x = mesh.point(v);
    return K::Point_3(x[0], x[1], x[2]);
  };
  for (auto f : mesh.faces()) {
    const auto c = face_corners(mesh, f);
    tree_->triangles.emplace_back(pt(c[0]), pt(c[1]), pt(c[2]));
    tree_->face.push_back(f.idx());
  }
  tree_->tree.insert(tree_->triangles.cbegin(), tree_->triangles.cend());
  tree_->tree.accelerate_distance_queries();
}

ClosestPoint::~ClosestPoint() = default;

SurfacePoint ClosestPoint::operator()(const Vec3& x) const {
  if (tree_->triangles.empty()) return SurfacePoint{};
  const auto [p, it] = tree_->tree.closest_point_and_primitive(K::Point_3(x[0], x[1], x[2]));
  const OpenMesh::FaceHandle f(tree_->face[size_t(it - tree_->triangles.cbegin())]);
  // Barycentrics of p in the face (p lies in its plane).
  const auto c = face_corners(mesh_, f);
  const Vec3 a = mesh_.point(c[0]), e1 = mesh_.point(c[1]) - a, e2 = mesh_.point(c[2]) - a, d = Vec3(p.x(), p.y(), p.z()) - a;
  const double d11 = OpenMesh::dot(e1, e1), d12 = OpenMesh::dot(e1, e2), d22 = OpenMesh::dot(e2, e2);
  const double b1 = OpenMesh::dot(d, e1), b2 = OpenMesh::dot(d, e2), det = d11 * d22 - d12 * d12;
  if (!(std::abs(det) > 0)) return from_barycentric(mesh_, f, {1.0, 0.0, 0.0});
  const double v = (d22 * b1 - d12 * b2) / det, w = (d11 * b2 - d12 * b1) / det;
  return from_barycentric(mesh_, f, {1.0 - v - w, v, w});
}

}  // namespace isoquad
