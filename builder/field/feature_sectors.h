#pragma once
// What the features impose on a cross field: the face regions between feature edges, each
// feature face's constraint edge, and the sectors -- at a vertex on a feature, the fan of faces
// between two consecutive feature edges (counter-clockwise), across which the field must turn
// from one edge's direction to the next one's by a whole number of quarter turns.
#include <vector>

#include "mesh/tri_mesh.h"

namespace isoquad::field {

struct Sector {
  int vertex = -1;
  int region = -1;
  int first_face = -1, last_face = -1;           // the fan's ends (equal for a one-face fan)
  std::vector<OpenMesh::HalfedgeHandle> crossed;  // outgoing halfedges of the edges crossed, in order
  double angle = 0;                               // sum of the fan's corner angles at the vertex
};

struct FeatureStructure {
  std::vector<char> feature;            // per edge: sharp feature or boundary
  std::vector<int> region;              // per face
  int regions = 0;
  std::vector<int> constraint_edge;     // per face: longest feature edge, -1 if none
  std::vector<char> feature_vertex;     // per vertex: on a feature edge
  std::vector<Sector> sectors;
  std::vector<std::vector<int>> vertex_sectors;  // per vertex: its sectors
};

// `sharp` per edge (may be empty); boundary edges are features too.
FeatureStructure featureStructure(const TriMesh& mesh, const std::vector<char>& sharp);

// Quarter turns a corner of `angle` radians takes when the field follows both its edges.
inline int cornerQuarters(double angle) { return int(std::lround(angle / (3.14159265358979323846 / 2))); }

}  // namespace isoquad::field
