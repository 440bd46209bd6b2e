// isoquad plan: the job files of `isoquad build` for a Slurm cluster (builder/family/slurm_plan.h).
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <exception>
#include <string>

#include "cli/args.h"
#include "cli/commands.h"
#include "family/replay_layout.h"
#include "family/slurm_plan.h"

namespace isoquad::cli {
namespace {

// The running executable, the default for the jobs (a cluster's shared file system).
std::string selfPath(const char* argv0) {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  return n > 0 ? std::string(buf, size_t(n)) : std::string(argv0);
}

}  // namespace

int runPlan(int argc, char** argv) {
  Args a("plan", "params.csv -o model.iqrom --quads-out DIR [--sbatch LINE]...",
         "Writes Slurm job files that build a family as 'isoquad build' does, spread over a cluster:\n"
         "DIR/slurm/layout.sbatch (the layout on the design centre), mesh.sbatch (a job array, one\n"
         "'isoquad mesh' per params.csv row), rom.sbatch ('isoquad rom DIR/params.csv'), and submit.sh\n"
         "that submits the three with afterok dependencies. The ROM equals build's (provenance aside).");
  a.positional("params.csv", "the family table (header mesh,<p1>,...; paths relative to the CSV)");
  a.option("o", "FILE", "output ROM file (.iqrom)");
  a.option("quads-out", "DIR", "folder for the quad meshes, layout.json and the job files (DIR/slurm)");
  a.option("config", "FILE", "family config JSON (docs/layout.md)");
  a.option("edge-length", "H", "target quad edge length (default: 1% of the reference's bounding-box diagonal)");
  a.option("transfer", "HOW", "replay | transport, as for 'isoquad build'", std::string("replay"));
  a.option("map-strain", "NORM", "l2 | l1, as for 'isoquad build'", std::string("l2"));
  a.option("loop-turn", "HOW", "position | shape, as for 'isoquad build'", std::string("position"));
  a.option("layout", "HOW", "templates | general | auto, as for 'isoquad build'", std::string("templates"));
  a.option("param", "HOW", "patch-maps | global | global-refined | global-opt | carried, as for 'isoquad build'", std::string("patch-maps"));
  a.option("unit", "NAME", "length unit stored in the ROM, e.g. mm", std::string(""));
  a.option("isoquad", "PATH", "the isoquad executable as the nodes see it (default: this one)");
  a.option("sbatch", "LINE", "an extra '#SBATCH LINE' for every job, e.g. --partition=long; repeatable",
           std::nullopt, true);
  a.flag("no-distance", "skip the two-sided distance in each mesh task's report");
  a.flag("quiet", "print only the path of submit.sh");
  std::string error;
  if (int code = a.parseOrExit(argc, argv); code >= 0) return code;
  SlurmPlanOptions o;
  double h = 0;
  if (a.get("o").empty()) error = "missing -o model.iqrom";
  else if (a.get("quads-out").empty()) error = "missing --quads-out DIR";
  else if (a.has("edge-length") && (!a.getDouble("edge-length", h, error) || !(h > 0)))
    error = error.empty() ? "--edge-length must be > 0" : error;
  if (error.empty() && a.get("transfer") != "transport" && a.get("transfer") != "replay")
    error = "--transfer must be transport or replay";
  if (error.empty() && !knownMapStrain(a.get("map-strain"))) error = "--map-strain must be l2 or l1";
  if (error.empty() && !knownLoopTurn(a.get("loop-turn"))) error = "--loop-turn must be position or shape";
  if (error.empty() && a.get("layout") != "templates" && a.get("layout") != "general" && a.get("layout") != "auto")
    error = "--layout must be templates, general or auto";
  if (error.empty() && !knownParam(a.get("param")))
    error = "--param must be patch-maps, global, global-refined, global-opt or carried";
  if (!error.empty()) {
    std::fprintf(stderr, "isoquad plan: %s (see 'isoquad plan --help')\n", error.c_str());
    return 2;
  }
  o.isoquad = a.has("isoquad") ? a.get("isoquad") : selfPath(argv[0]);
  o.quads_out = a.get("quads-out");
  o.rom_out = a.get("o");
  o.config = a.get("config");
  if (a.has("edge-length")) o.edge_length = h;
  o.transfer = a.get("transfer");
  o.map_strain = a.get("map-strain");
  o.loop_turn = a.get("loop-turn");
  o.layout = a.get("layout");
  o.param = a.get("param");
  o.unit = a.get("unit");
  o.distance = !a.has("no-distance");
  o.sbatch_lines = a.getAll("sbatch");
  try {
    const SlurmPlan plan = writeSlurmPlan(a.positionals().at(0), o);
    if (a.has("quiet")) {
      std::printf("%s/submit.sh\n", plan.job_dir.c_str());
    } else {
      std::printf("isoquad plan: %zu instances, layout on %s (design centre)\n", plan.instances, plan.reference.c_str());
      std::printf("job files in %s: layout.sbatch, mesh.sbatch (array 0-%zu), rom.sbatch\n", plan.job_dir.c_str(),
                  plan.instances - 1);
      std::printf("submit with: %s/submit.sh [sbatch options]\n", plan.job_dir.c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "isoquad plan: error: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace isoquad::cli
