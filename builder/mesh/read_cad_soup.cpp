// CAD input as a polygon soup: mesh/cad's welded triangulation, its B-Rep tags alongside.
#include "mesh/brep_tags.h"
#include "mesh/read_formats.h"

namespace isoquad::detail {

PolygonSoup readCadSoup(const std::string& path, const cad::CadOptions& options, cad::CadSummary& summary) {
  cad::CadMesh m = cad::readCad(path, options);
  // Points no triangle uses (only possible next to dropped pole slivers) are left out, so the
  // mesh has no isolated vertices; the tags are renumbered with them.
  std::vector<int> index(m.points.size(), -1);
  for (const auto& t : m.triangles)
    for (int v : t) index[size_t(v)] = 0;
  PolygonSoup soup;
  auto tags = std::make_shared<BrepTags>();
  for (size_t i = 0; i < m.points.size(); ++i)
    if (index[i] == 0) {
      index[i] = int(soup.points.size());
      soup.points.push_back(Vec3(m.points[i][0], m.points[i][1], m.points[i][2]));
      tags->vertex_of_point.push_back(m.point_vertex[i]);
    }
  soup.faces.reserve(m.triangles.size());
  for (const auto& t : m.triangles) soup.faces.push_back({index[size_t(t[0])], index[size_t(t[1])], index[size_t(t[2])]});
  tags->face_of_triangle = std::move(m.triangle_face);
  for (auto& e : m.edges) {
    std::vector<int> kept;
    for (int p : e.points)
      if (index[size_t(p)] >= 0) kept.push_back(index[size_t(p)]);
    e.points = std::move(kept);
  }
  tags->edges = std::move(m.edges);
  tags->summary = m.summary;
  summary = m.summary;
  soup.brep = std::move(tags);
  return soup;
}

}  // namespace isoquad::detail
