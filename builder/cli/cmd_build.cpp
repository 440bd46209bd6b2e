// isoquad build: the whole family: layout on the design centre, every instance meshed in
// parallel threads, quality table, then the ROM (builder/rom) from the in-memory quads.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/args.h"
#include "cli/cad_options.h"
#include "cli/commands.h"
#include "cli/feature_notes.h"
#include "family/build_config.h"
#include "family/build_family.h"
#include "family/build_report.h"
#include "report/report_data.h"
#include "report/report_page.h"
#include "rom/param_table.h"
#include "rom/provenance.h"
#include "rom/rom_build.h"
#include "rom/rom_file.h"
#include "rom/snapshots.h"
#include "util/interrupt.h"
#include "util/resource_usage.h"

namespace isoquad::cli {

int runBuild(int argc, char** argv) {
  Args a("build", "params.csv -o model.iqrom --quads-out DIR [--threads T]",
         "Builds a family end to end: the quad layout on the design centre (the row nearest the\n"
         "centre of the parameter box), isotopological quads for every instance (parallel threads;\n"
         "DIR gets <mesh stem>.obj per instance, the family's layout.json, a params.csv of the\n"
         "quad files for 'isoquad rom', build_report.json and manifest.json; DIR is replaced as a whole when the\n"
         "meshing ends, so it must be new, empty or an earlier build's), a quality table,\n"
         "then the ROM (POD + kriging, default options of 'isoquad rom'). The table and every mesh\n"
         "are checked first (all problems listed, nothing meshed); SIGINT/SIGTERM stop it cleanly.");
  a.positional("params.csv", "the family table (header mesh,<p1>,...; paths relative to the CSV)");
  a.option("o", "FILE", "output ROM file (.iqrom)");
  a.option("quads-out", "DIR", "folder for the quad meshes and layout.json");
  a.option("threads", "T", "instances meshed in parallel (0: all cores)", std::string("0"));
  a.option("config", "FILE", "family config JSON (docs/layout.md)");
  a.option("edge-length", "H", "target quad edge length (default: 1% of the reference's bounding-box diagonal)");
  addCadOptions(a, "length unit stored in the ROM, e.g. mm (default: CAD input's own unit); mm, m or in also\n"
                "convert CAD input (STEP, IGES) to that unit");
  a.flag("no-distance", "skip the two-sided distance in the quality table");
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
  a.option("param", "HOW", "how each instance's patches are mapped: patch-maps (one map per patch onto its\n"
           "rectangle, the default), global (one seamless parameterization of the whole instance; docs/layout.md,\n"
           "\"Global parameterization\"), global-refined (the same on triangles refined round the cones), global-opt (the\n"
           "same after layout embedding optimization) or carried (the\n"
           "reference's quads carried by the transport's map; needs --transfer transport; docs/layout.md, \"Quads carried\n"
           "by the map\")", std::string("patch-maps"));
  a.option("report", "DIR", "also write DIR/report.html with pictures of the build (as 'isoquad report', plus the\n"
           "ROM fit's time and every instance's leave-one-out error)");
  a.option("component", "WHICH", "of a mesh with several connected components (a multi-solid, an assembly), mesh this one:\n"
           "largest or N (the N-th largest by area; default: refuse such meshes, naming the components)");
  a.flag("json", "print the summary as JSON on stdout (progress as JSON lines on stderr)");
  a.flag("quiet", "no progress output");
  std::string error;
  if (int code = a.parseOrExit(argc, argv); code >= 0) return code;
  long threads = 0;
  double h = 0;
  if (a.get("o").empty()) error = "missing -o model.iqrom";
  else if (a.get("quads-out").empty()) error = "missing --quads-out DIR";
  else if (!a.getInt("threads", threads, error) || threads < 0) error = error.empty() ? "--threads must be >= 0" : error;
  else if (a.has("edge-length") && (!a.getDouble("edge-length", h, error) || !(h > 0)))
    error = error.empty() ? "--edge-length must be > 0" : error;
  if (error.empty() && a.get("transfer") != "transport" && a.get("transfer") != "replay")
    error = "--transfer must be transport or replay";
  if (error.empty() && !knownMapStrain(a.get("map-strain"))) error = "--map-strain must be l2 or l1";
  if (error.empty() && !knownLoopTurn(a.get("loop-turn"))) error = "--loop-turn must be position or shape";
  if (error.empty() && !knownParam(a.get("param")))
    error = "--param must be patch-maps, global, global-refined, global-opt or carried";
  if (error.empty() && a.get("layout") != "templates" && a.get("layout") != "general" && a.get("layout") != "auto")
    error = "--layout must be templates, general or auto";
  ReadOptions read;
  if (error.empty()) readCadOptions(a, read.cad, error, /*unit_is_label=*/true);
  ComponentChoice component;
  if (error.empty() && a.has("component")) parseComponentChoice(a.get("component"), component, error);
  if (!error.empty()) {
    std::fprintf(stderr, "isoquad build: %s (see 'isoquad build --help')\n", error.c_str());
    return 2;
  }
  const std::string csv = a.positionals().at(0), out = a.get("o");
  Progress progress = Progress::fromFlags(a.has("quiet"), a.has("json"));
  CooperativeInterrupts cooperative;  // SIGINT/SIGTERM: stop between instances, clean up, say what is left
  try {
    BuildOptions o;
    if (a.has("config")) o.layout = readBuildConfig(a.get("config"));
    if (a.has("edge-length")) o.layout.edge_length = h, o.layout.faces.reset();
    o.layout.transfer = a.get("transfer");
    o.layout.map_strain = a.get("map-strain");
    o.layout.loop_turn = a.get("loop-turn");
    if (a.has("layout")) o.layout.layout = a.get("layout");
    o.layout.param = a.get("param");
    if (a.has("component")) o.layout.component = component;
    o.threads = int(threads);
    o.quads_out = a.get("quads-out");
    o.distance = !a.has("no-distance");
    o.read = read;
    FamilyBuild b = buildFamilyQuads(csv, o, progress);
    const bool json = a.has("json");
    nlohmann::json report = nlohmann::json::array();
    if (!json) {
      std::printf("isoquad build: %s, reference %s (design centre)\n", csv.c_str(),
                  b.table.instances[b.reference].mesh_cell.c_str());
      for (auto& r : b.regions) std::printf("  %s\n", r.c_str());
      printFeatureNotes(b.layout.feature_notes);
      std::printf("laid out by the %s%s%s\n", b.layout.construction == "general" ? "general construction" : "templates",
                  b.layout.construction_note.empty() ? "" : " (", b.layout.construction_note.empty() ? "" : (b.layout.construction_note + ")").c_str());
      for (auto& line : candidateLines(b.layout.candidates)) std::printf("  %s\n", line.c_str());
      std::printf("instances get the layout by %s%s%s\n", b.layout.transfer.c_str(), b.layout.transfer_note.empty() ? "" : " (transport: ",
                  b.layout.transfer_note.empty() ? "" : (b.layout.transfer_note + ")").c_str());
      std::printf("layout: %zu nodes, %zu arcs, %zu patches, edge length %.6g\n\n%s\n", b.layout.layout.nodes.size(),
                  b.layout.layout.arcs.size(), b.layout.layout.patches.size(), b.layout.edge_length,
                  qualityTableHeader().c_str());
    }
    size_t failed = 0;
    for (auto& in : b.instances) {
      if (!in.error.empty()) {
        ++failed;
        std::fprintf(stderr, "isoquad build: error: %s\n", in.error.c_str());
        report.push_back({{"mesh", in.mesh}, {"error", in.error}});
        continue;
      }
      if (json) report.push_back(qualityJson(in.quads));
      else std::printf("%s\n", qualityTableRow(in.quads).c_str());
    }
    if (b.connectivity) {
      std::fprintf(stderr, "isoquad build: error: connectivity differs across the family: %s\n", b.connectivity->c_str());
      return 1;
    }
    if (failed) {
      std::fprintf(stderr, "isoquad build: %zu of %zu instances failed; no ROM written (%s/manifest.json names them; "
                   "'isoquad rom' refuses %s/params.csv without --allow-failed)\n",
                   failed, b.instances.size(), o.quads_out.c_str(), o.quads_out.c_str());
      return 1;
    }
    // The ROM from the quads in memory, with params.csv's parameter values.
    const double rom_start = progress.elapsedSeconds();
    rom::ParamTable table = rom::readParamTable(csv);
    rom::Snapshots snaps = rom::collectSnapshots(
        b.instances.size(), [&](size_t i) { return b.instances[i].quads.quads; },
        [&](size_t i) { return b.instances[i].mesh; }, progress);
    for (auto& in : b.instances) in.quads.quads = QuadMesh{};  // the snapshot matrix holds the coordinates now
    std::string command = "isoquad build";
    for (int i = 0; i < argc; ++i) command += std::string(" ") + argv[i];
    std::vector<std::string> inputs{csv};
    inputs.insert(inputs.end(), table.meshes.begin(), table.meshes.end());
    rom::Provenance provenance = rom::makeProvenance(command, meshStem(csv), inputs);
    rom::RomOptions ro;
    ro.length_unit = a.has("unit") ? a.get("unit") : b.unit;
    ro.units = rom::parameterUnits(table);
    rom::Rom model = rom::buildRom(std::move(snaps), table.names, table.values, ro, progress);
    model.provenance = std::move(provenance);
    const std::string rom_note = "the quads folder " + o.quads_out + " is complete (this build), " + out +
                                 " was not written (an earlier file there is unchanged)";
    if (interruptRequested())
      throw Interrupted("interrupted (" + signalName(interruptSignal()) + ") while fitting the ROM; " + rom_note);
    try {
      rom::writeRomFile(model, out);
    } catch (const Interrupted&) {
      throw Interrupted("interrupted (" + signalName(interruptSignal()) + ") while writing the ROM; " + rom_note);
    }
    progress.done("build", out);
    if (a.has("report")) {
      report::ReportInputs ri;
      ri.quads_dir = o.quads_out;
      ri.rom = out;
      ri.loo_rms.assign(model.errors.loo_rms_per_instance.data(),
                        model.errors.loo_rms_per_instance.data() + model.errors.loo_rms_per_instance.size());
      ri.loo_max.assign(model.errors.loo_max_per_instance.data(),
                        model.errors.loo_max_per_instance.data() + model.errors.loo_max_per_instance.size());
      report::PageExtras extras;
      extras.stages.push_back({"rom", progress.elapsedSeconds() - rom_start});
      extras.total_seconds = progress.elapsedSeconds();
      extras.peak_memory_bytes = peakResidentBytes();
      extras.command = command;
      report::writeReportPage(report::gatherReportData(ri), a.get("report"), extras);
      progress.done("report", a.get("report") + "/report.html");
    }
    const double diag = model.errors.bbox_diagonal > 0 ? model.errors.bbox_diagonal : 1;
    if (json) {
      nlohmann::json j = {{"output", out},
                          {"quads_out", o.quads_out},
                          {"reference", b.table.instances[b.reference].mesh_cell},
                          {"regions", b.regions},
                          {"feature_notes", b.layout.feature_notes},
                          {"transfer", b.layout.transfer}, {"construction", b.layout.construction},
                          {"transfer_note", b.layout.transfer_note},
                          {"instances", report},
                          {"modes", model.modeCount()},
                          {"loo_rms_rel", model.errors.loo_rms_length / diag},
                          {"seconds", progress.elapsedSeconds()}};
      std::printf("%s\n", j.dump().c_str());
    } else {
      std::printf("\nidentical connectivity across %zu instances; ROM: %d modes, leave-one-out RMS %.3g%% of diag -> %s (%.1f s)\n",
                  b.instances.size(), model.modeCount(), 100 * model.errors.loo_rms_length / diag, out.c_str(),
                  progress.elapsedSeconds());
    }
  } catch (const Interrupted& e) {
    std::fprintf(stderr, "isoquad build: %s\n", e.what());
    return 128 + interruptSignal();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "isoquad build: error: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace isoquad::cli
