// The triangle size each B-Rep face is remeshed to: the longest edge asked for, shortened where
// the face bends so that neighbouring triangles' normals turn by at most the angular deflection
// and a chord strays from the surface by at most the linear deflection (the two bounds BRepMesh
// works to, kept by the remeshed triangles too), the way gmsh sizes from curvature.
#include <algorithm>
#include <cmath>

#include <BRepAdaptor_Surface.hxx>
#include <BRepLProp_SLProps.hxx>
#include <BRep_Tool.hxx>
#include <Poly_Triangulation.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>

#include "mesh/cad/brep_shape.h"

namespace isoquad::cad::detail {
namespace {

// Returns the largest principal curvature (1 / length) of `f` sampled at its triangulation's
// nodes (0 for a plane, or when the triangulation has no (u, v)).
double largestCurvature(const TopoDS_Face& f) {
  BRepAdaptor_Surface surface(f);
  if (surface.GetType() == GeomAbs_Plane) return 0;
  TopLoc_Location loc;
  const Handle(Poly_Triangulation)& tri = BRep_Tool::Triangulation(f, loc);
  if (tri.IsNull() || !tri->HasUVNodes()) return 0;
  // Curvature is read off the surface's second derivatives; the tolerance only decides when the
  // normal is undefined (a pole), where the node is skipped.
  BRepLProp_SLProps props(surface, 2, Precision::Confusion());
  double k = 0;
  for (int n = 1; n <= tri->NbNodes(); ++n) {
    const gp_Pnt2d uv = tri->UVNode(n);
    props.SetParameters(uv.X(), uv.Y());
    if (!props.IsCurvatureDefined()) continue;
    const double kn = std::max(std::abs(props.MaxCurvature()), std::abs(props.MinCurvature()));
    if (std::isfinite(kn)) k = std::max(k, kn);
  }
  return k;
}

// No face is remeshed finer than this fraction of the longest edge: near a cone's apex or a
// B-spline's pinch the curvature grows without bound, and a tenth keeps the triangle count
// within a hundred times the uniform one (gmsh's MeshSizeMin / MeshSizeMax plays this part).
constexpr double kSmallestFraction = 0.1;

// Two faces that share an edge get sizes within this ratio: the triangles along their edge then
// have sides within 1.5x of each other (a coarse face beside a fine fillet would otherwise meet
// the fillet's edge points with slivers). Simplification: the grading is face to face, not
// within a face (gmsh grows the size smoothly away from a fine boundary instead).
constexpr double kNeighbourRatio = 1.5;

// Sizes are rounded down to steps of this ratio below the longest edge: a face is never coarser
// than its own size, and the remeshing (one pass over the whole mesh per distinct size) makes at
// most log(1 / kSmallestFraction) / log(kSizeStep) = 11 passes, however many faces bend.
constexpr double kSizeStep = 1.25;

}  // namespace

std::vector<double> faceSizes(const BrepIndex& index, double max_edge, double deflection, double angle_rad) {
  std::vector<double> size(size_t(index.faces.Extent()), max_edge);
  if (!(max_edge > 0)) return size;
  for (int i = 1; i <= index.faces.Extent(); ++i) {
    const double k = largestCurvature(TopoDS::Face(index.faces(i)));
    if (!(k > 0)) continue;
    const double r = 1 / k;
    // An edge of length h on a circle of radius r turns the normal by h / r and its chord lies
    // h^2 / (8 r) from the arc.
    const double h = std::min({max_edge, angle_rad * r, std::sqrt(8 * r * deflection)});
    size[size_t(i - 1)] = std::max(h, kSmallestFraction * max_edge);
  }
  // Shrink each face towards its finer neighbours until no pair is further apart than the ratio
  // (each pass settles at least one more face, so it ends within the face count).
  for (bool changed = true; changed;) {
    changed = false;
    for (int i = 1; i <= index.edges.Extent(); ++i) {
      const auto& faces = index.edge_faces.FindFromIndex(i);
      for (const auto& a : faces)
        for (const auto& b : faces) {
          double& ha = size[size_t(index.faces.FindIndex(a) - 1)];
          const double hb = size[size_t(index.faces.FindIndex(b) - 1)];
          if (ha > kNeighbourRatio * hb) ha = kNeighbourRatio * hb, changed = true;
        }
    }
  }
  for (double& h : size) h = max_edge * std::pow(kSizeStep, -std::ceil(std::log(max_edge / h) / std::log(kSizeStep) - 1e-9));
  return size;
}

std::vector<double> edgeSizes(const BrepIndex& index, const std::vector<double>& face_size) {
  std::vector<double> size(size_t(index.edges.Extent()), 0);
  for (int i = 1; i <= index.edges.Extent(); ++i) {
    double h = 0;
    for (const auto& f : index.edge_faces.FindFromKey(index.edges(i))) {
      const double hf = face_size[size_t(index.faces.FindIndex(f) - 1)];
      h = h > 0 ? std::min(h, hf) : hf;
    }
    size[size_t(i - 1)] = h;
  }
  return size;
}

}  // namespace isoquad::cad::detail
