#include "mesh/components.h"

#include <algorithm>
#include <cstdio>

#include "mesh/topology.h"

namespace isoquad {

bool parseComponentChoice(const std::string& text, ComponentChoice& out, std::string& error) {
  if (text == "largest") {
    out.rank = 1;
    return true;
  }
  char* end = nullptr;
  const long n = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || n < 1 || n > 1000000) {
    error = "--component must be 'largest' or a rank N >= 1 (the N-th largest component by area), not '" + text + "'";
    return false;
  }
  out.rank = int(n);
  return true;
}

std::string componentChoiceText(const ComponentChoice& c) {
  return c.rank == 1 ? "largest" : c.rank > 1 ? std::to_string(c.rank) : "";
}

std::vector<ComponentInfo> rankedComponents(const TriMesh& mesh, std::vector<int>& component) {
  const int n = faceComponents(mesh, component);
  std::vector<ComponentInfo> out(size_t(std::max(n, 0)));
  std::vector<char> seen(out.size(), 0);
  for (auto f : mesh.faces()) {
    ComponentInfo& c = out[size_t(component[size_t(f.idx())])];
    c.id = component[size_t(f.idx())];
    ++c.faces;
    c.area += mesh.calc_face_area(f);
    for (auto v : mesh.fv_range(f)) {
      const Vec3& p = mesh.point(v);
      if (!seen[size_t(c.id)]) c.box_min = c.box_max = p, seen[size_t(c.id)] = 1;
      c.box_min.minimize(p), c.box_max.maximize(p);
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const ComponentInfo& a, const ComponentInfo& b) { return a.area > b.area; });
  return out;
}

std::string describeComponents(const std::vector<ComponentInfo>& ranked) {
  std::string out;
  for (size_t k = 0; k < ranked.size(); ++k) {
    const ComponentInfo& c = ranked[k];
    char b[256];
    std::snprintf(b, sizeof b, "%s%zu: %zu triangles, area %.4g, box (%.4g, %.4g, %.4g)-(%.4g, %.4g, %.4g)", k ? "; " : "",
                  k + 1, c.faces, c.area, c.box_min[0], c.box_min[1], c.box_min[2], c.box_max[0], c.box_max[1], c.box_max[2]);
    out += b;
  }
  return out;
}

TriMesh extractComponent(const TriMesh& mesh, const std::vector<int>& component, int id,
                         std::vector<int>* new_vertex) {
  TriMesh out;
  std::vector<int> to_new(mesh.n_vertices(), -1);
  std::vector<TriMesh::VertexHandle> vs;
  for (auto f : mesh.faces()) {
    if (component[size_t(f.idx())] != id) continue;
    vs.clear();
    for (auto v : mesh.fv_range(f)) {
      int& n = to_new[size_t(v.idx())];
      if (n < 0) n = out.add_vertex(mesh.point(v)).idx();
      vs.push_back(TriMesh::VertexHandle(n));
    }
    out.add_face(vs);
  }
  if (new_vertex) *new_vertex = std::move(to_new);
  return out;
}

}  // namespace isoquad
