#pragma once
// CAD input (STEP, IGES, BREP) through OpenCASCADE: the file's B-Rep read, sewn when it is a
// set of loose faces, triangulated with BRepMesh and welded along the B-Rep edges, with every
// edge classified by how its two faces meet. This header is plain C++: OpenCASCADE stays inside
// builder/mesh/cad/. Throws MeshError naming the file for anything it cannot use.
#include <array>
#include <string>
#include <vector>

namespace isoquad::cad {

// The file extensions read here ("step", "stp", "iges", "igs", "brep"), lower case.
bool isCadExtension(const std::string& ext);

struct CadOptions {
  // BRepMesh's linear deflection (the largest distance between a triangle and its surface) as a
  // fraction of the bounding-box diagonal: 1e-3 is 0.1 mm on a 100 mm part.
  double deflection = 1e-3;
  // BRepMesh's angular deflection: the largest angle between the normals of adjacent
  // triangles' nodes on a curved face (degrees); 15 deg puts >= 24 segments around a circle.
  double angle_deg = 15.0;
  // Longest triangle edge, as a fraction of the bounding-box diagonal (0: no limit). BRepMesh
  // bounds only the deflection, leaving slivers as long as a flat or gently bent face; 2 % is
  // twice the layout's default quad edge (1 %), so the harmonic fields and geodesics the layout
  // is built from see near-isotropic triangles. Split points lie on the exact surface.
  double max_edge = 0.02;
  // Output length unit: "" (the file's own), "mm", "m" or "in".
  std::string unit;
};

// How the two faces of a B-Rep edge meet. Only kCrease and kFree edges can be layout features.
enum class EdgeKind {
  kCrease,      // two faces, normals differ by more than kTangentDeg somewhere along it (C0)
  kTangent,     // two faces, G1 or smoother (normals agree within kTangentDeg everywhere)
  kSeam,        // the same face on both sides (a closed surface's parameter seam)
  kDegenerate,  // no length (the pole of a sphere or the apex of a cone)
  kFree,        // one face only: a boundary of an open shell
};
inline constexpr int kEdgeKinds = 5;
// Returns "crease", "tangent", "seam", "degenerate" or "free".
const char* edgeKindName(EdgeKind k);

// Two faces whose normals agree within this angle all along their edge meet tangentially (G1):
// CAD kernels' own angular tolerance is ~1e-3 deg, sampled B-spline approximations of tangent
// blends stay well under 0.1 deg, and a modelled crease is degrees at the least.
inline constexpr double kTangentDeg = 0.5;

struct CadEdge {
  EdgeKind kind = EdgeKind::kCrease;
  double crease_deg = 0;        // largest angle between the faces' normals along the edge
  std::array<int, 2> vertices{{-1, -1}};  // B-Rep vertex ids at the start and the end
  // Unit directions leaving each end vertex along the edge (zero for degenerate edges).
  std::array<std::array<double, 3>, 2> out_tangent{};
  std::vector<int> points;      // the edge's polyline: output point ids, start to end
};

struct CadSummary {
  std::string format;           // "step", "iges", "brep"
  std::string file_unit;        // the unit the file states ("mm", "inch", ...; "" if none)
  std::string unit;             // the unit of the output coordinates, short ("mm", "in"; "" if none)
  double scale = 1;             // output coordinates = file coordinates * scale
  size_t solids = 0, shells = 0, faces = 0, edges = 0, vertices = 0;
  std::array<size_t, kEdgeKinds> edges_by_kind{};  // indexed by EdgeKind
  bool sewn = false;            // loose faces were sewn into a shell
  double deflection = 0;        // the absolute linear deflection used (output unit)
  double max_edge = 0;          // the absolute longest edge asked for (output unit; 0: none)
  double seconds_read = 0, seconds_mesh = 0;
};

struct CadMesh {
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<int, 3>> triangles;  // outward for a solid
  std::vector<int> triangle_face;   // B-Rep face id of each triangle (0-based)
  std::vector<int> point_vertex;    // B-Rep vertex id of each point, -1 if none
  std::vector<CadEdge> edges;       // indexed by B-Rep edge id (0-based)
  CadSummary summary;
};

// Returns the triangulated B-Rep of `path`. Throws MeshError naming the file when OpenCASCADE
// cannot read it, when it holds no faces, several solids or several separate shells, when a
// solid's shell is open, when an edge has more than two faces, or when the triangulation fails.
CadMesh readCad(const std::string& path, const CadOptions& options);

// The same from bytes in memory (`name` is used in messages; its extension picks the format).
CadMesh readCadBytes(const std::string& name, const std::string& bytes, const CadOptions& options);

}  // namespace isoquad::cad
