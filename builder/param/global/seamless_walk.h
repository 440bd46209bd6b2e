#pragma once
// Walking a seamless parameterization (seamless_param.h) across its cut: the frame of one face
// carried into a neighbour's (the cut arc's transition where the edge is cut), a point's
// preimage found breadth first from a face, and the preimage of a straight segment traced face
// by face. What layout embedding optimization (param/embedding_optimization.h) needs to put
// nodes at their integer points and re-trace arcs as iso-lines.
#include <array>
#include <optional>
#include <vector>

#include "param/global/seamless_param.h"

namespace isoquad {

// x -> R^q x + tau: a face's uv carried into another face's frame.
struct SheetMap {
  int q = 0;
  UV tau{0, 0};
  UV operator()(UV x) const;
  SheetMap inverse() const;
  SheetMap after(const SheetMap& first) const;  // this o first
};

// A point of the mesh: a face and barycentrics of its corners in fh_range order from
// halfedge_handle(face) (the order of solveSeamless's faces).
struct FacePoint {
  int face = -1;
  std::array<double, 3> bary{1, 0, 0};
};

class SeamlessWalk {
 public:
  // `uv` per wedge of `cut`, seamless under `translation` (solveSeamless's input and output).
  SeamlessWalk(const TriMesh& mesh, const CutGraph& cut, const std::vector<std::array<int, 2>>& translation,
               const std::vector<UV>& uv);

  // The map from the frame of the face across halfedge h into face(h)'s frame.
  SheetMap across(OpenMesh::HalfedgeHandle h) const;
  // Per face reached breadth first from `start` (at most max_faces faces): its frame -> start's
  // (std::nullopt for faces not reached).
  std::vector<std::optional<SheetMap>> unfold(int start, size_t max_faces) const;
  // The first face, breadth first from `start`, whose image (carried into start's frame)
  // contains `target` (start's frame), within `tol` parameter units; with its map into start's frame.
  std::optional<std::pair<FacePoint, SheetMap>> locate(int start, UV target, size_t max_faces, double tol = 1e-9) const;
  // The preimage of the segment from a to b (start's frame; a in face `start`'s closure, the
  // segment entering the face there): its end points and every crossing of an edge, each
  // consecutive pair in one face. Empty when the segment leaves the mesh or the map folds on it.
  std::vector<FacePoint> trace(int start, UV a, UV b) const;
  // The corners' uv of face f in its own frame.
  std::array<UV, 3> corners(int f) const;

 private:
  const TriMesh& mesh_;
  const CutGraph& cut_;
  const std::vector<std::array<int, 2>>& translation_;
  const std::vector<UV>& uv_;
};

}  // namespace isoquad
