// isoquad report: one HTML page with pictures of a build (builder/report).
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include "cli/args.h"
#include "cli/commands.h"
#include "report/report_data.h"
#include "report/report_page.h"
#include "util/progress.h"

namespace isoquad::cli {

int runReport(int argc, char** argv) {
  Args a("report", "QUADS_DIR -o OUT_DIR [--rom model.iqrom] [--validate held_out.csv]",
         "Writes OUT_DIR/report.html and its PNG pictures from what a build left: the layout on the\n"
         "reference (arcs coloured by their count), the quad meshes of the reference and of the worst\n"
         "instance coloured by scaled Jacobian, histograms of scaled Jacobian and angle deviation, a\n"
         "table of every instance's quality and distance, and with --rom the singular values, captured\n"
         "energy, leave-one-out errors per mode and, with --validate, the errors at held-out instances;\n"
         "the build's timings and memory. Pictures are drawn by the builder itself (no display).");
  a.positional("QUADS_DIR", "the --quads-out folder of 'isoquad build' (manifest.json, params.csv, OBJs, layout.json)");
  a.option("o", "OUT_DIR", "folder for report.html and its pictures (created)");
  a.option("rom", "FILE", "the ROM built from QUADS_DIR/params.csv");
  a.option("validate", "CSV", "params.csv of held-out quad meshes (OBJ/PLY) to evaluate the ROM at");
  a.flag("quiet", "no summary line");
  if (int code = a.parseOrExit(argc, argv); code >= 0) return code;
  if (a.get("o").empty()) {
    std::fprintf(stderr, "isoquad report: missing -o OUT_DIR (see 'isoquad report --help')\n");
    return 2;
  }
  try {
    Progress clock;
    report::ReportInputs in;
    in.quads_dir = a.positionals().at(0);
    in.rom = a.get("rom");
    in.validate = a.get("validate");
    report::ReportData data = report::gatherReportData(in);
    report::PageExtras extras;
    extras.command = "isoquad report";
    for (int i = 0; i < argc; ++i) extras.command += std::string(" ") + argv[i];
    auto pictures = report::writeReportPage(data, a.get("o"), extras);
    if (!a.has("quiet"))
      std::printf("isoquad report: %zu instances, %zu pictures -> %s (%.1f s)\n", data.rows.size(), pictures.size(),
                  (std::filesystem::path(a.get("o")) / "report.html").string().c_str(), clock.elapsedSeconds());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "isoquad report: error: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace isoquad::cli
