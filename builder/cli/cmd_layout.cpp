// isoquad layout: the family's quad layout chosen on the reference mesh, written as layout.json.
#include <cstdio>
#include <exception>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/args.h"
#include "cli/cad_options.h"
#include "cli/commands.h"
#include "cli/feature_notes.h"
#include "family/build_config.h"
#include "family/build_instance.h"
#include "layout/arc_counts.h"
#include "layout/layout_export.h"
#include "mesh/mesh_error.h"
#include "util/progress.h"

namespace isoquad::cli {

int runLayout(int argc, char** argv) {
  Args a("layout", "REF_MESH -o layout.json [--config family.json] [--edge-length H | --faces N]",
         "Chooses the quad layout of a family on its reference mesh: feature regions from the sharp\n"
         "curves, a template per region class, feature points, arcs on the surface, patches, and the\n"
         "per-arc subdivision counts for a target edge length. 'isoquad mesh --layout' replays it.");
  a.positional("REF_MESH", "the reference instance (STL, OBJ, PLY, OFF, glTF, or STEP, IGES, BREP)");
  a.option("o", "FILE", "output layout JSON");
  a.option("config", "FILE", "family config JSON (docs/layout.md): overrides of the automatic choices");
  a.option("edge-length", "H", "target quad edge length (default: 1% of the bounding-box diagonal)");
  a.option("faces", "N", "target quad count instead of an edge length");
  a.option("lines-out", "FILE", "also write the layout as lines: .obj, .gltf or .glb");
  a.option("layout", "HOW", "which construction lays out the reference: templates (the default), general (any genus-0\n"
           "feature regions, docs/layout.md \"General construction\"; needs --transfer transport) or auto (the templates and\n"
           "the general construction for the whole mesh, each meshed, the better kept: docs/layout.md \"Candidate layouts\")", std::string("templates"));
  a.option("transfer", "HOW", "how instances get the layout: replay (the layout rules re-run on each instance with the\n"
           "reference's choices, the default) or transport (the reference's layout carried by region-wise maps;\n"
           "docs/layout.md, \"Transport\")", std::string("replay"));
  a.option("map-strain", "NORM", "transport: how the region maps measure strain: l2 (plain ARAP, the default) or l1 (keeps\n"
           "what does not change in place where another part stretches, can bend arcs; docs/layout.md, \"Transport\")",
           std::string("l2"));
  a.option("loop-turn", "HOW", "transport: how a loop without corners turns: position (its points keep their world\n"
           "directions, the default) or shape (it turns where its shape tells, an elliptic or lobed loop, and a disk bounded\n"
           "by it turns section by section: a twisting part; docs/layout.md, \"Transport\")", std::string("position"));
  addCadOptions(a, "CAD input: convert coordinates to mm, m or in (default: the file's unit)");
  a.option("component", "WHICH", "of a mesh with several connected components (a multi-solid, an assembly), mesh this one:\n"
           "largest or N (the N-th largest by area; default: refuse such meshes, naming the components)");
  a.flag("json", "print the summary as JSON on stdout (progress as JSON lines on stderr)");
  a.flag("quiet", "no progress output");
  std::string error;
  if (int code = a.parseOrExit(argc, argv); code >= 0) return code;
  ReadOptions read;
  if (a.get("o").empty()) error = "missing -o layout.json";
  else readCadOptions(a, read.cad, error);
  double h = 0;
  long faces = 0;
  if (error.empty() && a.has("edge-length") && a.has("faces")) error = "give --edge-length or --faces, not both";
  if (error.empty() && a.has("edge-length") && (!a.getDouble("edge-length", h, error) || !(h > 0)))
    error = error.empty() ? "--edge-length must be > 0" : error;
  if (error.empty() && a.has("faces") && (!a.getInt("faces", faces, error) || faces < 1))
    error = error.empty() ? "--faces must be >= 1" : error;
  if (error.empty() && a.get("transfer") != "transport" && a.get("transfer") != "replay")
    error = "--transfer must be transport or replay";
  if (error.empty() && !knownMapStrain(a.get("map-strain"))) error = "--map-strain must be l2 or l1";
  if (error.empty() && !knownLoopTurn(a.get("loop-turn"))) error = "--loop-turn must be position or shape";
  if (error.empty() && a.get("layout") != "templates" && a.get("layout") != "general" && a.get("layout") != "auto")
    error = "--layout must be templates, general or auto";
  ComponentChoice component;
  if (error.empty() && a.has("component")) parseComponentChoice(a.get("component"), component, error);
  if (!error.empty()) {
    std::fprintf(stderr, "isoquad layout: %s (see 'isoquad layout --help')\n", error.c_str());
    return 2;
  }
  const std::string ref = a.positionals().at(0), out = a.get("o");
  Progress progress = Progress::fromFlags(a.has("quiet"), a.has("json"));
  try {
    LayoutRequest request = a.has("config") ? readBuildConfig(a.get("config")) : LayoutRequest{};
    if (a.has("edge-length")) request.edge_length = h, request.faces.reset();
    if (a.has("faces")) request.faces = size_t(faces), request.edge_length.reset();
    request.transfer = a.get("transfer");
    request.map_strain = a.get("map-strain");
    request.loop_turn = a.get("loop-turn");
    if (a.has("layout")) request.layout = a.get("layout");
    if (a.has("component")) request.component = component;
    progress.report("read", 0, 0, ref);
    TriMesh mesh = readInstanceMesh(ref, request.component, read);
    progress.report("layout", 0, 0, ref);
    std::vector<std::string> regions;
    FamilyLayout f = layoutReference(mesh, request, ref, &regions);
    saveFamilyLayout(f, out);
    if (a.has("lines-out")) writeLayoutLines(f.layout, a.get("lines-out"));
    progress.done("layout", out);
    std::vector<int> counts;
    for (auto& arc : f.layout.arcs) counts.push_back(arc.count);
    size_t irregular = 0;
    for (auto& n : f.layout.nodes) irregular += n.irregular;
    const size_t quads = quadCount(f.layout, counts);
    const size_t chords = computeChords(f.layout).arcs.size();
    if (a.has("json")) {
      nlohmann::json j = {{"output", out},          {"reference", ref},
                          {"regions", regions},      {"feature_notes", f.feature_notes},
                          {"nodes", f.layout.nodes.size()},
                          {"irregular_nodes", irregular}, {"arcs", f.layout.arcs.size()},
                          {"patches", f.layout.patches.size()}, {"chords", chords},
                          {"edge_length", f.edge_length}, {"quads", quads},
                          {"transfer", f.transfer}, {"transfer_note", f.transfer_note},
                          {"construction", f.construction}, {"construction_note", f.construction_note},
                          {"candidates", candidatesToJson(f.candidates)},
                          {"seconds", progress.elapsedSeconds()}};
      std::printf("%s\n", j.dump().c_str());
    } else {
      std::printf("isoquad layout: %s -> %s (%.2f s)\n", ref.c_str(), out.c_str(), progress.elapsedSeconds());
      for (auto& r : regions) std::printf("  %s\n", r.c_str());
      printFeatureNotes(f.feature_notes);
      std::printf("  laid out by the %s%s%s\n", f.construction == "general" ? "general construction" : "templates",
                  f.construction_note.empty() ? "" : " (", f.construction_note.empty() ? "" : (f.construction_note + ")").c_str());
      for (auto& line : candidateLines(f.candidates)) std::printf("  %s\n", line.c_str());
      std::printf("  instances get the layout by %s%s%s\n", f.transfer.c_str(), f.transfer_note.empty() ? "" : ": ", f.transfer_note.c_str());
      std::printf("layout: %zu nodes (%zu irregular), %zu arcs, %zu patches, %zu chords\n", f.layout.nodes.size(),
                  irregular, f.layout.arcs.size(), f.layout.patches.size(), chords);
      std::printf("counts for edge length %.6g: %zu quads\n", f.edge_length, quads);
    }
  } catch (const MeshError& e) {
    std::fprintf(stderr, "isoquad layout: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "isoquad layout: error: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace isoquad::cli
