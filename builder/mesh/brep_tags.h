#pragma once
// The B-Rep structure a CAD file's triangulation carries (read by mesh/cad): the B-Rep face of
// every triangle, the B-Rep edge of every mesh edge on one, the B-Rep vertex of every point on
// one, and each B-Rep edge's kind. Kept on the TriMesh as named properties, so every stage that
// asks for sharp features (detectSharpFeatures) gets the B-Rep's instead of dihedral angles.
#include <memory>
#include <vector>

#include "mesh/cad/read_cad.h"
#include "mesh/tri_mesh.h"

namespace isoquad {

inline constexpr const char* kPropBrep = "isoquad:brep";                // mesh: shared_ptr<const BrepTags>
inline constexpr const char* kPropBrepFace = "isoquad:brep_face";       // int per face
inline constexpr const char* kPropBrepEdge = "isoquad:brep_edge";       // int per edge, -1 inside a face
inline constexpr const char* kPropBrepVertex = "isoquad:brep_vertex";   // int per vertex, -1 if none

struct BrepTags {
  std::vector<int> face_of_triangle;  // per soup face
  std::vector<int> vertex_of_point;   // per soup point, -1 if not a B-Rep vertex
  std::vector<cad::CadEdge> edges;    // polylines over soup point ids
  cad::CadSummary summary;
};

// Sets the four properties on `mesh`, built from the soup the tags index (same point and face
// order). Throws MeshError(path) when an edge polyline does not follow mesh edges.
void attachBrepTags(TriMesh& mesh, std::shared_ptr<const BrepTags> tags, const std::string& path);

// Returns `tags` restricted to the soup faces of component `id` (`component`: an id per face),
// over the points renumbered by `new_vertex` (-1: not in it; extractComponent's numbering). The
// B-Rep edges of other components are dropped; the summary stays the file's.
std::shared_ptr<const BrepTags> brepTagsOfComponent(const BrepTags& tags, const std::vector<int>& component, int id,
                                                    const std::vector<int>& new_vertex);

// Returns the mesh's B-Rep tags, or nullptr when it was not read from a CAD file.
const BrepTags* brepTags(const TriMesh& mesh);

}  // namespace isoquad
