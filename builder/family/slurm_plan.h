#pragma once
// Job files that spread a family build over a Slurm cluster: `isoquad layout` once on the
// design centre, `isoquad mesh` per instance as a job array, `isoquad rom` once every mesh
// task has succeeded. The same steps, files and defaults as `isoquad build`, so the cluster
// gives the same quads and the same ROM (provenance aside).
#include <optional>
#include <string>
#include <vector>

namespace isoquad {

struct SlurmPlanOptions {
  std::string isoquad;                    // the isoquad executable as the nodes see it
  std::string quads_out;                  // the quads folder (build's --quads-out)
  std::string rom_out;                    // the ROM file (build's -o)
  std::string config;                     // family config JSON ("" = none)
  std::optional<double> edge_length;      // build's --edge-length
  std::string transfer = "replay";        // build's --transfer
  std::string map_strain = "l2";          // build's --map-strain (transport)
  std::string loop_turn = "position";     // build's --loop-turn (transport)
  std::string layout = "templates";       // build's --layout (which construction lays out the reference)
  std::string param = "patch-maps";       // build's --param (passed to the mesh tasks)
  std::string unit;                       // length unit stored in the ROM
  bool distance = true;                   // false: --no-distance on the mesh tasks
  std::vector<std::string> sbatch_lines;  // extra "#SBATCH <line>" in every job, e.g. --partition=p
};

struct SlurmPlan {
  std::string job_dir;    // <quads_out>/slurm: layout.sbatch, mesh.sbatch, rom.sbatch, submit.sh
  std::string reference;  // the design-centre mesh (params.csv cell)
  size_t instances = 0;   // array tasks
};

// Writes the job files under <quads_out>/slurm, the log folder, and <quads_out>/params.csv
// (the quads table `isoquad rom` reads); all paths in them are absolute. Throws
// std::runtime_error (InputError for the CSV) naming the file on a bad table, a mesh that is
// not there (with its CSV line), or a path a job line cannot carry.
SlurmPlan writeSlurmPlan(const std::string& params_csv, const SlurmPlanOptions& options);

}  // namespace isoquad
