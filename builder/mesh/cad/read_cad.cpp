// readCad: load, pick the surface, classify the edges, triangulate, weld and remesh, convert units.
#include "mesh/cad/read_cad.h"

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>

#include <BRepBndLib.hxx>
#include <Bnd_Box.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>

#include "mesh/cad/brep_shape.h"
#include "mesh/mesh_error.h"

namespace isoquad::cad {

bool isCadExtension(const std::string& ext) {
  return ext == "step" || ext == "stp" || ext == "iges" || ext == "igs" || ext == "brep";
}

const char* edgeKindName(EdgeKind k) {
  switch (k) {
    case EdgeKind::kCrease: return "crease";
    case EdgeKind::kTangent: return "tangent";
    case EdgeKind::kSeam: return "seam";
    case EdgeKind::kDegenerate: return "degenerate";
    case EdgeKind::kFree: return "free";
  }
  return "?";
}

namespace detail {
BrepIndex::BrepIndex(const TopoDS_Shape& surface) {
  TopExp::MapShapes(surface, TopAbs_FACE, faces);
  TopExp::MapShapes(surface, TopAbs_EDGE, edges);
  TopExp::MapShapes(surface, TopAbs_VERTEX, vertices);
  TopExp::MapShapesAndUniqueAncestors(surface, TopAbs_EDGE, TopAbs_FACE, edge_faces);
}
}  // namespace detail

namespace {

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// Output unit and the scale from the shape's coordinates to it.
void chooseUnit(const std::string& name, const detail::LoadedShape& s, const CadOptions& options, CadSummary& sum) {
  sum.file_unit = s.file_unit;
  if (options.unit.empty()) {
    sum.unit = s.file_unit_mm > 0 ? detail::unitName(s.file_unit_mm) : "";
    if (sum.unit.empty() && s.file_unit_mm > 0) sum.unit = s.file_unit;
    sum.scale = s.file_unit_mm > 0 ? s.reader_unit_mm / s.file_unit_mm : 1;
    return;
  }
  const double target = detail::millimetresPer(options.unit);
  if (options.unit != "mm" && options.unit != "m" && options.unit != "in")
    throw MeshError(name, "unknown --unit '" + options.unit + "' (mm, m or in)");
  if (s.file_unit_mm <= 0)
    throw MeshError(name, "--unit " + options.unit + ": the file states no length unit" +
                              (s.file_unit.empty() ? "" : " isoquad knows ('" + s.file_unit + "')") + " to convert from");
  sum.unit = options.unit;
  sum.scale = s.reader_unit_mm / target;
}

}  // namespace

CadMesh readCadBytes(const std::string& name, const std::string& bytes, const CadOptions& options) {
  if (!(options.deflection > 0) || !(options.angle_deg > 0) || !(options.max_edge >= 0))
    throw MeshError(name, "the triangulation's deflection and angle must be > 0, its longest edge >= 0");
  CadMesh out;
  CadSummary& sum = out.summary;
  auto t0 = std::chrono::steady_clock::now();
  detail::LoadedShape loaded = detail::loadShape(name, bytes);
  sum.format = loaded.format;
  chooseUnit(name, loaded, options, sum);
  try {
    TopoDS_Shape surface = detail::pickSurface(name, loaded.shape, sum);
    detail::BrepIndex index(surface);
    sum.edges = size_t(index.edges.Extent());
    sum.vertices = size_t(index.vertices.Extent());
    detail::classifyEdges(name, index, out);
    for (const CadEdge& e : out.edges) ++sum.edges_by_kind[size_t(e.kind)];
    sum.seconds_read = seconds(t0);
    auto t1 = std::chrono::steady_clock::now();
    Bnd_Box box;
    BRepBndLib::Add(surface, box);
    const double diag = std::sqrt(box.SquareExtent());
    if (!(diag > 0)) throw MeshError(name, "the B-Rep has an empty bounding box");
    const double deflection = options.deflection * diag, max_edge = options.max_edge * diag;
    const double angle = options.angle_deg * M_PI / 180.0;
    detail::meshFaces(name, surface, deflection, angle);
    const std::vector<double> size = detail::faceSizes(index, max_edge, deflection, angle);
    const std::vector<double> edge_size = detail::edgeSizes(index, size);
    detail::weldTriangulation(name, index, edge_size, out);
    if (max_edge > 0)
      detail::remeshFaces(name, size, detail::faceProjector(index, size), detail::edgeProjector(index, edge_size), out);
    sum.deflection = deflection * sum.scale;
    sum.max_edge = max_edge * sum.scale;
    sum.seconds_mesh = seconds(t1);
  } catch (const Standard_Failure& e) {
    throw MeshError(name, std::string("OpenCASCADE failed on the B-Rep: ") + e.GetMessageString());
  }
  if (out.triangles.empty()) throw MeshError(name, "the triangulation has no triangles");
  if (sum.scale != 1)
    for (auto& p : out.points)
      for (double& x : p) x *= sum.scale;
  return out;
}

CadMesh readCad(const std::string& path, const CadOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MeshError(path, "cannot open the file (missing or unreadable)");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return readCadBytes(path, bytes.str(), options);
}

}  // namespace isoquad::cad
