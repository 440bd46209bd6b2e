#include "family/slurm_plan.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "family/build_family.h"
#include "util/params_csv.h"

namespace isoquad {
namespace fs = std::filesystem;
namespace {

// Single-quoted for bash: every character literal, ' written as '\''.
std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string absolute(const std::string& p) { return fs::absolute(fs::path(p)).lexically_normal().string(); }

void checkJobPath(const std::string& p) {
  if (p.find_first_of("\t\n\r") != std::string::npos)
    throw std::runtime_error("'" + p + "': a path with a tab or a newline cannot go into a job file");
}

void writeFile(const fs::path& path, const std::string& text, bool executable) {
  {
    std::ofstream out(path, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error(path.string() + ": cannot write");
  }
  if (executable)
    fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec, fs::perm_options::add);
}

std::string header(const std::string& name, const std::string& log, const SlurmPlanOptions& o,
                   const std::string& extra = "") {
  std::string s = "#!/bin/bash\n#SBATCH --job-name=" + name + "\n#SBATCH --ntasks=1\n#SBATCH --output=" + log + "\n" + extra;
  for (const std::string& line : o.sbatch_lines) s += "#SBATCH " + line + "\n";
  return s + "set -euo pipefail\n";
}

}  // namespace

SlurmPlan writeSlurmPlan(const std::string& params_csv, const SlurmPlanOptions& o) {
  const FamilyTable table = readParamsCsv(params_csv);
  if (table.instances.size() < 2)
    throw std::runtime_error(params_csv + ": a family needs at least 2 instances, got " +
                             std::to_string(table.instances.size()));
  const std::string dir = absolute(o.quads_out), jobs = (fs::path(dir) / "slurm").string();
  const std::string logs = (fs::path(jobs) / "logs").string(), layout = (fs::path(dir) / "layout.json").string();
  const std::string exe = absolute(o.isoquad), rom = absolute(o.rom_out);
  // #SBATCH lines split at blanks: the log path (under the quads folder) must have none.
  if (logs.find_first_of(" \t\n\r") != std::string::npos)
    throw std::runtime_error("'" + dir + "': the quads folder of a Slurm plan cannot have blanks in its path "
                             "(#SBATCH --output lines cannot carry them)");
  fs::create_directories(logs);
  SlurmPlan plan;
  plan.job_dir = jobs;
  plan.instances = table.instances.size();
  const FamilyInstance& ref = table.instances[designCentre(table)];
  plan.reference = ref.mesh_cell;

  // Step 1: the layout on the design centre, as `isoquad build` chooses it.
  std::string layout_cmd = "exec " + quote(exe) + " layout " + quote(absolute(ref.mesh)) + " -o " + quote(layout);
  if (!o.config.empty()) layout_cmd += " --config " + quote(absolute(o.config));
  if (o.edge_length) {
    char h[32];
    std::snprintf(h, sizeof h, "%.17g", *o.edge_length);
    layout_cmd += std::string(" --edge-length ") + h;
  }
  layout_cmd += " --transfer " + quote(o.transfer) + " --map-strain " + quote(o.map_strain) + " --loop-turn " + quote(o.loop_turn) + " --layout " + quote(o.layout) +
                " --quiet\n";
  writeFile(fs::path(jobs) / "layout.sbatch", header("isoquad-layout", logs + "/layout.log", o) + layout_cmd, true);

  // Step 2: one array task per params.csv row, its input and output on line task+1 of instances.tsv.
  std::string tsv;
  std::vector<std::string> objs;
  for (const FamilyInstance& in : table.instances) {
    const std::string mesh = absolute(in.mesh), obj = quadsPath(dir, in);
    // Found now, not hours later on a node.
    if (!fs::is_regular_file(mesh))
      throw std::runtime_error(params_csv + " line " + std::to_string(in.row) + ": mesh '" + in.mesh_cell +
                               "' not found (" + mesh + ")");
    checkJobPath(mesh);
    checkJobPath(obj);
    tsv += mesh + "\t" + obj + "\n";
    objs.push_back(obj);
  }
  const std::string tsv_path = (fs::path(jobs) / "instances.tsv").string();
  writeFile(tsv_path, tsv, false);
  const std::string array = "#SBATCH --array=0-" + std::to_string(table.instances.size() - 1) + "\n#SBATCH --cpus-per-task=1\n";
  writeFile(fs::path(jobs) / "mesh.sbatch",
            header("isoquad-mesh", logs + "/mesh_%a.log", o, array) +
                "IFS=$'\\t' read -r mesh out < <(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" " + quote(tsv_path) + ")\n" +
                "exec " + quote(exe) + " mesh \"$mesh\" --layout " + quote(layout) + " -o \"$out\"" +
                (o.param == "patch-maps" ? "" : " --param " + quote(o.param)) + (o.distance ? "" : " --no-distance") + " --quiet\n",
            true);

  // Step 3: the ROM from the quads table, with `isoquad build`'s ROM options (the defaults).
  writeQuadsTable(table, objs, dir);
  writeFile(fs::path(jobs) / "rom.sbatch",
            header("isoquad-rom", logs + "/rom.log", o) + "exec " + quote(exe) + " rom " +
                quote((fs::path(dir) / "params.csv").string()) + " -o " + quote(rom) +
                (o.unit.empty() ? "" : " --unit " + quote(o.unit)) + " --quiet\n",
            true);

  // submit.sh chains the three with afterok dependencies (an array's afterok waits for all tasks).
  auto job = [&](const char* f) { return quote((fs::path(jobs) / f).string()); };
  writeFile(fs::path(jobs) / "submit.sh",
            "#!/bin/bash\n# Submits the family build: layout, the mesh array after it, the ROM after every mesh task.\n"
            "# Prints the three job ids. Extra arguments go to every sbatch call (e.g. --partition=p).\n"
            "set -euo pipefail\n"
            "layout=$(sbatch --parsable \"$@\" " + job("layout.sbatch") + ")\n"
            "mesh=$(sbatch --parsable \"$@\" --dependency=afterok:${layout%%;*} " + job("mesh.sbatch") + ")\n"
            "rom=$(sbatch --parsable \"$@\" --dependency=afterok:${mesh%%;*} " + job("rom.sbatch") + ")\n"
            "echo \"$layout $mesh $rom\"\n",
            true);
  return plan;
}

}  // namespace isoquad
