#pragma once
// Cutting a triangle mesh along surface curves (design decision 1): the curves' points are
// inserted into the triangulation (each original face is re-triangulated with the curve
// points and segments as constraints: this covers edge splits and face splits at once), then
// the mesh is split along the inserted edges, duplicating vertices, into connected patches
// that are unions of faces, with maps back to the original mesh.
#include <array>
#include <vector>

#include "mesh/tri_mesh.h"
#include "surface/result.h"
#include "surface/surface_point.h"

namespace isoquad {

// The original mesh with the curves' points and segments inserted (no vertex duplicated yet).
struct RefinedMesh {
  TriMesh mesh;
  std::vector<SurfacePoint> vertex_origin;  // refined vertex -> point on the original mesh
  std::vector<int> face_origin;             // refined face -> original face
  std::vector<char> on_curve;               // refined edge -> 1 if it lies on an inserted curve
  std::vector<std::vector<int>> curve_vertices;  // per input curve, its points as refined vertices
};

// One connected piece of the cut mesh.
struct Patch {
  TriMesh mesh;
  std::vector<int> vertex_refined;  // patch vertex -> refined vertex
  std::vector<int> face_refined;    // patch face -> refined face
  // patch vertex -> which side of the cut it was copied for: +1 left of the curve's direction,
  // -1 right, 2 both (curve end point inside the mesh), 0 not on a curve.
  std::vector<int> cut_side;
};

struct CutMesh {
  RefinedMesh refined;
  std::vector<int> face_patch;  // refined face -> patch index
  std::vector<Patch> patches;
};

// Returns the mesh with the curves inserted; error if a curve point is invalid, two consecutive
// points share no face, or two curves cross inside a face without a common point.
Result<RefinedMesh> insert_curves(const TriMesh& mesh, const std::vector<SurfaceCurve>& curves);
// Returns the mesh cut along the curves and split into connected patches (vertices duplicated along cuts).
Result<CutMesh> cut_along(const TriMesh& mesh, const std::vector<SurfaceCurve>& curves);
// Returns the point of the original mesh that the point p of patch `patch` maps to (index -1 if p or patch is invalid).
SurfacePoint to_original(const TriMesh& original, const CutMesh& cut, int patch, const SurfacePoint& p);
// Returns the curve c (on patch `patch`) as a curve on the original mesh.
SurfaceCurve to_original(const TriMesh& original, const CutMesh& cut, int patch, const SurfaceCurve& c);

}  // namespace isoquad
