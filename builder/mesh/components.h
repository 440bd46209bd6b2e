#pragma once
// A mesh of several connected components (a multi-solid or an assembly exported as one file):
// the components described (for the refusal that names them), and one chosen when asked
// (`--component largest|N`). Components are ranked by surface area, largest first: a measure
// of the part, not of its triangulation, so that rank N is the same body on every instance of
// a family whose bodies differ clearly in size.
#include <string>
#include <vector>

#include "mesh/tri_mesh.h"

namespace isoquad {

struct ComponentChoice {
  int rank = 0;  // 0: refuse a mesh of several components; N >= 1: keep the N-th largest by area
  bool chosen() const { return rank > 0; }
};

// Returns the choice parsed from "largest" (rank 1) or a rank N >= 1; false with `error` set.
bool parseComponentChoice(const std::string& text, ComponentChoice& out, std::string& error);
// Returns "largest" for rank 1, else the rank ("" when none is chosen).
std::string componentChoiceText(const ComponentChoice& c);

struct ComponentInfo {
  int id = 0;               // faceComponents' number
  size_t faces = 0;
  double area = 0;
  Vec3 box_min{0, 0, 0}, box_max{0, 0, 0};
};

// Returns the components ranked by area, largest first; `component[f]` gets each face's id.
std::vector<ComponentInfo> rankedComponents(const TriMesh& mesh, std::vector<int>& component);
// Returns "1: 2400 triangles, area 1.2e+04, box (x, y, z)-(x, y, z); 2: ...".
std::string describeComponents(const std::vector<ComponentInfo>& ranked);
// Returns the faces of component `id` as a mesh of their own (vertices renumbered in order of use,
// faces kept in order); `new_vertex`, when given, gets each old vertex's new id (-1: dropped).
TriMesh extractComponent(const TriMesh& mesh, const std::vector<int>& component, int id,
                         std::vector<int>* new_vertex = nullptr);

}  // namespace isoquad
