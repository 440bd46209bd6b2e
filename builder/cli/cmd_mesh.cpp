// isoquad mesh: one instance meshed with a family's layout (independent of the others, so a
// cluster job array can mesh a family).
#include <cstdio>
#include <exception>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/args.h"
#include "cli/cad_options.h"
#include "cli/commands.h"
#include "family/build_instance.h"
#include "family/build_report.h"
#include "layout/layout_export.h"
#include "quads/quad_mesh_io.h"
#include "util/progress.h"

namespace isoquad::cli {

int runMesh(int argc, char** argv) {
  Args a("mesh", "MESH --layout layout.json -o quads.obj [--report-json]",
         "Meshes one instance of a family with the family's layout: the reference's layout is\n"
         "replayed on this mesh (same feature points, same arcs, same counts), so the quad mesh has\n"
         "the family's connectivity. Fails, naming the mesh, when its layout graph differs.");
  a.positional("MESH", "the instance (STL, OBJ, PLY, OFF, glTF, or STEP, IGES, BREP)");
  a.option("layout", "FILE", "the family's layout.json (from 'isoquad layout' or 'isoquad build')");
  a.option("o", "FILE", "output quad mesh (.obj or .ply)");
  a.option("lines-out", "FILE", "also write this instance's layout as lines: .obj, .gltf or .glb (written also when\n"
           "meshing fails after the layout is embedded, e.g. on folded quads)");
  a.option("param", "HOW", "how the patches are mapped: patch-maps (one map per patch, the default), global (one\n"
           "seamless parameterization of the whole instance; docs/layout.md, \"Global parameterization\"), global-refined\n"
           "(the same on triangles refined round the cones), global-opt\n"
           "(the same after moving nodes and free arcs where a relaxed one puts them; \"Layout embedding optimization\") or\n"
           "carried (the reference's quads carried by the transport's map; a layout made with --transfer transport)",
           std::string("patch-maps"));
  a.flag("report-json", "print the quality report as JSON on stdout");
  a.flag("no-distance", "skip the two-sided distance to the input");
  addCadOptions(a, "CAD input: convert coordinates to mm, m or in (default: the file's unit)");
  a.flag("json", "progress as JSON lines on stderr");
  a.flag("quiet", "no progress output");
  std::string error;
  if (int code = a.parseOrExit(argc, argv); code >= 0) return code;
  ReadOptions read;
  if (a.get("layout").empty()) error = "missing --layout layout.json";
  else if (a.get("o").empty()) error = "missing -o quads.obj";
  else if (!knownParam(a.get("param"))) error = "--param must be patch-maps, global, global-refined, global-opt or carried";
  else readCadOptions(a, read.cad, error);
  if (!error.empty()) {
    std::fprintf(stderr, "isoquad mesh: %s (see 'isoquad mesh --help')\n", error.c_str());
    return 2;
  }
  const std::string path = a.positionals().at(0), out = a.get("o");
  Progress progress = Progress::fromFlags(a.has("quiet"), a.has("json"));
  try {
    FamilyLayout family = loadFamilyLayout(a.get("layout"));
    family.param = a.get("param");
    progress.report("read", 0, 0, path);
    TriMesh mesh = readInstanceMesh(path, family.component, read);  // the component the layout was made on
    progress.report("mesh", 0, 0, path);
    QuadLayout embedded;
    auto writeLines = [&] {
      if (a.has("lines-out") && !embedded.nodes.empty()) writeLayoutLines(embedded, a.get("lines-out"));
    };
    InstanceQuads q;
    try {
      q = meshInstance(mesh, family, path, !a.has("no-distance"), &embedded);
    } catch (const LayoutError&) {
      writeLines();
      throw;
    }
    writeLines();
    writeQuadMesh(out, q.quads);
    progress.done("mesh", out);
    if (a.has("report-json")) {
      std::printf("%s\n", qualityJson(q).dump().c_str());
    } else {
      std::printf("isoquad mesh: %s -> %s\n%s\n%s\n", path.c_str(), out.c_str(), qualityTableHeader().c_str(),
                  qualityTableRow(q).c_str());
      if (globalParam(q.param))
        std::printf("global parameterization: %zu cones, %zu folded triangles, %zu coordinates pinned to the patch maps, %.3g s\n",
                    q.param_cones, q.param_folds, q.param_pinned, q.param_seconds);
      if (q.param == "global-opt")
        std::printf("embedding optimization: %d iterations kept, %zu node moves, energy %.4g -> %.4g, %.3g s%s%s\n",
                    q.embedding.iterations, q.embedding.moves, q.embedding.initial_energy, q.embedding.final_energy,
                    q.embedding.seconds, q.embedding.history.empty() || q.embedding.history.back().note.empty() ? "" : "; stopped: ",
                    q.embedding.history.empty() ? "" : q.embedding.history.back().note.c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "isoquad mesh: error: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace isoquad::cli
