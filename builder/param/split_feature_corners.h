#pragma once
// One-triangle corners split for a cross field: a face with two or more feature (or boundary)
// edges is split at its centroid, so no sector of a feature vertex is a single triangle (a
// field aligned to one of that triangle's edges cannot turn through the corner), with the
// per-face charts carried over (linear, so the centroid's point is the corners' mean).
#include <vector>

#include "mesh/tri_mesh.h"
#include "param/global/seamless_param.h"

namespace isoquad {

struct SplitMesh {
  TriMesh mesh;                   // the input's vertices first (same indices), then one per split face
  std::vector<int> face_origin;   // face -> input face
  std::vector<char> feature;      // per edge: an input feature edge (the new edges are not)
  std::vector<UV> corner_uv;      // per halfedge with a face: its from_vertex in the face's chart
  std::vector<char> centroid;     // per vertex: 1 for a split face's centroid
};

// `on_curve`: per input edge, 1 = feature; `corner_uv`: per input halfedge with a face, the
// chart point of its from_vertex.
SplitMesh splitFeatureCorners(const TriMesh& mesh, const std::vector<char>& on_curve, const std::vector<UV>& corner_uv);

}  // namespace isoquad
