#include "mesh/load_mesh.h"

#include "mesh/brep_tags.h"
#include "mesh/mesh_error.h"
#include "mesh/soup_repair.h"

namespace isoquad {
namespace {

TriMesh buildTriMesh(const std::string& path, const PolygonSoup& soup) {
  TriMesh mesh;
  mesh.reserve(soup.points.size(), soup.points.size() + soup.faces.size(), soup.faces.size());
  for (const auto& p : soup.points) mesh.add_vertex(p);
  std::vector<TriMesh::VertexHandle> vs;
  omerr().disable();  // OpenMesh prints its own complaint; ours below names the face
  for (size_t f = 0; f < soup.faces.size(); ++f) {
    vs.clear();
    for (int v : soup.faces[f]) vs.push_back(TriMesh::VertexHandle(v));
    if (!mesh.add_face(vs).is_valid()) {
      omerr().enable();
      throw MeshError(path, "face " + std::to_string(f) +
                                " cannot join the half-edge mesh (non-manifold configuration)");
    }
  }
  omerr().enable();
  return mesh;
}

}  // namespace

std::vector<std::string> RepairLog::lines() const {
  std::vector<std::string> out;
  auto add = [&](size_t n, const char* what) {
    if (n) out.push_back(std::string(what) + " " + std::to_string(n));
  };
  add(merged_vertices, "merged duplicate vertices:");
  add(degenerate_faces, "removed faces repeating a vertex:");
  add(duplicate_faces, "removed duplicate faces:");
  add(flipped_faces, "flipped faces to a consistent orientation:");
  return out;
}

LoadedMesh loadMesh(const std::string& path, const LoadOptions& options) {
  LoadedMesh out;
  out.path = path;
  PolygonSoup soup = readMesh(path, options.read, out.read);
  size_t polygons = 0;
  for (const auto& f : soup.faces) polygons += f.size() != 3;
  if (polygons && options.strict) {
    out.checks.issues.push_back({"non_triangle", true, polygons, "", std::to_string(polygons) +
                                 " non-triangle faces (refused: --strict)"});
    return out;
  }
  out.triangulated_polygons = triangulatePolygons(soup);
  if (options.repair && soup.brep) {
    out.checks.issues.push_back({"repair_skipped", false, 1, "",
                                 "--repair not applied: CAD input is welded along its B-Rep edges by the reader"});
  } else if (options.repair) {
    out.repairs.merged_vertices = mergeVertices(soup, 0.0);
    out.repairs.degenerate_faces = removeIndexDegenerateFaces(soup);
    out.repairs.duplicate_faces = removeDuplicateFaces(soup);
    bool orientable = true;
    out.repairs.flipped_faces = orientConsistently(soup, orientable);
    removeUnreferencedVertices(soup);
  }
  const bool merged_by_reader = out.read.format.rfind("stl", 0) == 0 || out.read.format == "gltf" ||
                                out.read.format == "glb";
  std::vector<CheckIssue> reader_notes = std::move(out.checks.issues);
  out.checks = checkSoup(soup, !merged_by_reader);
  out.checks.issues.insert(out.checks.issues.begin(), reader_notes.begin(), reader_notes.end());
  if (out.triangulated_polygons)
    out.checks.issues.push_back({"non_triangle", false, out.triangulated_polygons, "",
                                 std::to_string(out.triangulated_polygons) +
                                     " non-triangle faces triangulated (fan; use --strict to refuse)"});
  if (!out.checks.buildable()) return out;
  out.mesh = buildTriMesh(path, soup);
  std::shared_ptr<const BrepTags> brep = soup.brep;
  if (options.component.chosen()) {
    std::vector<int> comp;
    const auto ranked = rankedComponents(*out.mesh, comp);
    if (ranked.size() > 1 || options.component.rank > 1) {
      if (size_t(options.component.rank) > ranked.size())
        throw MeshError(path, "--component " + componentChoiceText(options.component) + ": the mesh has " +
                                  std::to_string(ranked.size()) + " connected components: " + describeComponents(ranked));
      const ComponentInfo& keep = ranked[size_t(options.component.rank - 1)];
      std::vector<int> new_vertex;
      out.mesh = extractComponent(*out.mesh, comp, keep.id, &new_vertex);
      if (brep) brep = brepTagsOfComponent(*brep, comp, keep.id, new_vertex);
      out.checks.issues.push_back({"component_chosen", false, ranked.size(), "",
                                   "component " + std::to_string(options.component.rank) + " of " +
                                       std::to_string(ranked.size()) + " kept (--component " +
                                       componentChoiceText(options.component) + "), the others dropped: " +
                                       describeComponents(ranked)});
    }
  }
  if (brep) attachBrepTags(*out.mesh, brep, path);
  // CGAL's intersection tests assume non-degenerate triangles: with zero-area faces present
  // (already an error) the check is skipped rather than run on its precondition's wrong side.
  const bool degenerate = out.checks.find("zero_area") != nullptr;
  if (degenerate && options.self_intersections)
    out.checks.issues.push_back({"self_intersections_skipped", false, 1, "",
                                 "self-intersection check skipped (zero-area faces present)"});
  checkMesh(*out.mesh, out.checks, options.self_intersections && !degenerate);
  return out;
}

}  // namespace isoquad
