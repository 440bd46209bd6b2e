#pragma once
// What the readers produce before any connectivity is built: points and polygons as index
// lists, exactly as in the file. Checks run on this form because a half-edge mesh cannot even
// hold the defects (non-manifold edges, flipped faces) they must report.
#include <memory>
#include <vector>

#include "mesh/tri_mesh.h"

namespace isoquad {

struct BrepTags;  // mesh/brep_tags.h

struct PolygonSoup {
  std::vector<Vec3> points;
  std::vector<std::vector<int>> faces;  // indices into points, as read (any polygon size)
  // CAD input only: the B-Rep faces, edges and vertices over these indices. Soup operations
  // that renumber points or faces (merging, repairs) are not applied to such a soup.
  std::shared_ptr<const BrepTags> brep;
};

}  // namespace isoquad
