// The CGAL translation unit for self-intersections (CGAL TUs are costly: keep them few).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <boost/function_output_iterator.hpp>

#include "mesh/checks.h"

namespace isoquad {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Surface = CGAL::Surface_mesh<Kernel::Point_3>;
struct LimitReached {};

}  // namespace

std::vector<std::pair<int, int>> selfIntersections(const TriMesh& mesh, size_t limit) {
  // Surface_mesh keeps OpenMesh's vertex and face order, so indices map one to one.
  Surface sm;
  sm.reserve(Surface::size_type(mesh.n_vertices()), Surface::size_type(mesh.n_edges()),
             Surface::size_type(mesh.n_faces()));
  for (auto v : mesh.vertices()) {
    const Vec3& p = mesh.point(v);
    sm.add_vertex(Kernel::Point_3(p[0], p[1], p[2]));
  }
  for (auto f : mesh.faces()) {
    std::vector<Surface::Vertex_index> vs;
    for (auto v : mesh.fv_range(f)) vs.push_back(Surface::Vertex_index(Surface::size_type(v.idx())));
    sm.add_face(vs);
  }
  std::vector<std::pair<int, int>> pairs;
  // Stop early by throwing from the output iterator, as CGAL's documentation suggests.
  auto out = boost::make_function_output_iterator([&](const std::pair<Surface::Face_index, Surface::Face_index>& p) {
    pairs.emplace_back(int(p.first), int(p.second));
    if (pairs.size() >= limit) throw LimitReached{};
  });
  try {
    CGAL::Polygon_mesh_processing::self_intersections(sm, out);
  } catch (const LimitReached&) {
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace isoquad
