#include "mesh/inspect_mesh.h"

#include <chrono>

#include "mesh/brep_features.h"
#include "mesh/mesh_error.h"
#include "util/atomic_file.h"

namespace isoquad {

MeshSummary inspectMesh(const std::string& path, const InspectOptions& options) {
  auto start = std::chrono::steady_clock::now();
  LoadedMesh loaded = loadMesh(path, options.load);
  MeshSummary s;
  s.path = path;
  s.read = loaded.read;
  s.triangulated_polygons = loaded.triangulated_polygons;
  s.checks = std::move(loaded.checks);
  s.repairs = loaded.repairs;
  if (loaded.mesh) {
    TriMesh& mesh = *loaded.mesh;
    s.analysed = true;
    s.topology = computeTopology(mesh, s.checks.orientable);
    if (const BrepTags* brep = brepTags(mesh)) {
      // CAD input: the B-Rep's edges decide (detectSharpFeatures), so there is no family
      // decision to serve as a reference; feature_reference stays null.
      s.features = detectSharpFeatures(mesh, options.features);
      for (const auto& e : brep->edges) s.brep_feature_edges += isBrepFeature(e, options.features);
    } else {
      FeatureDecision d = decideFeatures(mesh, options.features);
      s.features = std::move(d.graph);
      s.feature_reference = std::make_shared<const FeatureReference>(std::move(d.own));
    }
    for (auto& c : s.features.curves) c.vertices = {};
    if (options.curvature) s.curvature = computePrincipalCurvatures(mesh);
    if (!options.repaired_out.empty()) {
      OpenMesh::IO::Options opt;
      if (fileExtension(options.repaired_out) == "stl") opt += OpenMesh::IO::Options::Binary;
      bool written = false;
      try {
        AtomicFile file(options.repaired_out);  // the temporary keeps the extension OpenMesh picks the writer by
        written = OpenMesh::IO::write_mesh(mesh, file.temp(), opt, 17);
        if (written) file.commit();
      } catch (const std::runtime_error&) {
        written = false;
      }
      if (!written)
        throw MeshError(options.repaired_out, "cannot write the repaired mesh (unknown extension or unwritable)");
    }
  } else if (!options.repaired_out.empty()) {
    throw MeshError(path, "not written to " + options.repaired_out +
                              ": defects that --repair cannot fix remain (see the checks)");
  }
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

nlohmann::json toJson(const MeshSummary& s) {
  using nlohmann::json;
  json j;
  j["file"] = s.path;
  j["format"] = s.read.format;
  j["ok"] = s.ok();
  j["read"] = {{"file_vertices", s.read.file_vertices},
               {"merged_vertices", s.read.merged_vertices},
               {"unreferenced_vertices", s.read.unreferenced_vertices},
               {"triangulated_polygons", s.triangulated_polygons}};
  json issues = json::array();
  for (const auto& i : s.checks.issues)
    issues.push_back({{"code", i.code}, {"severity", i.error ? "error" : "warning"}, {"count", i.count},
                      {"example", i.example}, {"message", i.what}});
  j["checks"] = issues;
  if (s.read.cad) {
    const cad::CadSummary& c = *s.read.cad;
    json kinds = json::object();
    for (int k = 0; k < cad::kEdgeKinds; ++k) kinds[cad::edgeKindName(cad::EdgeKind(k))] = c.edges_by_kind[size_t(k)];
    j["brep"] = {{"faces", c.faces}, {"edges", c.edges}, {"edges_by_kind", kinds}, {"vertices", c.vertices},
                 {"solids", c.solids}, {"shells", c.shells}, {"sewn", c.sewn}, {"feature_edges", s.brep_feature_edges},
                 {"unit", c.unit}, {"file_unit", c.file_unit}, {"scale", c.scale}, {"deflection", c.deflection}, {"max_edge", c.max_edge},
                 {"seconds_read", c.seconds_read}, {"seconds_triangulate", c.seconds_mesh}};
  }
  j["repairs"] = {{"merged_vertices", s.repairs.merged_vertices},
                  {"degenerate_faces_removed", s.repairs.degenerate_faces},
                  {"duplicate_faces_removed", s.repairs.duplicate_faces},
                  {"faces_flipped", s.repairs.flipped_faces}};
  if (!s.analysed) {
    j["topology"] = nullptr;
    j["features"] = nullptr;
    j["curvature"] = nullptr;
    j["seconds"] = s.seconds;
    return j;
  }
  const Topology& t = s.topology;
  json loops = json::array();
  for (const auto& b : t.boundaries)
    loops.push_back({{"edges", b.edges}, {"length", b.length}, {"vertex", b.first_vertex}});
  j["topology"] = {{"vertices", t.vertices}, {"edges", t.edges}, {"faces", t.faces},
                   {"components", t.components}, {"euler", t.euler}, {"genus", t.genus},
                   {"orientable", t.orientable}, {"boundary_loops", loops}};
  const FeatureGraph& g = s.features;
  json degrees = json::object();
  for (const auto& [d, n] : g.corner_degrees) degrees[std::to_string(d)] = n;
  json curves = json::array();
  for (const auto& c : g.curves)
    curves.push_back({{"closed", c.closed}, {"boundary", c.boundary}, {"length", c.length}});
  j["features"] = {{"sharp_edges", g.sharp_edges}, {"boundary_edges", g.boundary_edges},
                   {"corners", g.corners.size()}, {"turn_corners", g.turn_corners},
                   {"corner_degrees", degrees}, {"curves", curves}, {"notes", g.notes},
                   {"dangling", g.dangling}, {"differences", g.differences}};
  const CurvatureSummary& k = s.curvature;
  j["curvature"] = {{"fitted", k.fitted}, {"failed", k.failed}, {"k1_min", k.k1_min}, {"k1_max", k.k1_max},
                    {"k2_min", k.k2_min}, {"k2_max", k.k2_max}, {"mean_abs_gaussian", k.mean_abs_gaussian}};
  j["seconds"] = s.seconds;
  return j;
}

}  // namespace isoquad
