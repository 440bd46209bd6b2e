#include "mesh/read_mesh.h"

#include <cctype>
#include <fstream>

#include "mesh/mesh_error.h"
#include "mesh/read_formats.h"
#include "mesh/soup_repair.h"

namespace isoquad {

std::string fileExtension(const std::string& path) {
  auto slash = path.find_last_of('/');
  auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  for (auto& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

namespace detail {
size_t fileSize(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw MeshError(path, "cannot open the file (missing or unreadable)");
  auto end = in.tellg();
  if (end < 0) throw MeshError(path, "cannot read the file (not a regular file?)");
  return size_t(end);
}
}  // namespace detail

PolygonSoup readMesh(const std::string& path, const ReadOptions& options, ReadReport& report) {
  const std::string ext = fileExtension(path);
  if (detail::fileSize(path) == 0) throw MeshError(path, "empty file");
  PolygonSoup soup;
  bool merge_exact = false;
  if (ext == "stl") {
    soup = detail::readStl(path, report.format);
    merge_exact = true;
  } else if (ext == "off") {
    soup = detail::readOff(path);
    report.format = ext;
  } else if (ext == "obj" || ext == "ply") {
    soup = detail::readWithOpenMesh(path, ext);
    report.format = ext;
  } else if (ext == "gltf" || ext == "glb") {
    soup = detail::readGltf(path, ext == "glb");
    report.format = ext;
    merge_exact = true;  // exporters split vertices at every normal/UV seam
  } else if (cad::isCadExtension(ext)) {
    cad::CadSummary summary;
    soup = detail::readCadSoup(path, options.cad, summary);
    report.format = summary.format;
    report.file_vertices = soup.points.size();
    report.cad = std::move(summary);
    return soup;  // welded exactly by the reader; merging would renumber the B-Rep tags
  } else {
    throw MeshError(path, "unknown mesh format '." + ext +
                              "' (expected .stl .obj .ply .off .gltf .glb .step .stp .iges .igs .brep)");
  }
  if (soup.faces.empty()) throw MeshError(path, "no faces in the file");
  report.file_vertices = soup.points.size();
  if (merge_exact) report.merged_vertices += mergeVertices(soup, 0.0);
  if (options.merge_tolerance > 0) report.merged_vertices += mergeVertices(soup, options.merge_tolerance);
  report.unreferenced_vertices = removeUnreferencedVertices(soup);
  return soup;
}

}  // namespace isoquad
