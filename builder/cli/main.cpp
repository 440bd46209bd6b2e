// isoquad: the builder's command line. Dispatches to one subcommand; see commands.h.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "cli/args.h"
#include "cli/commands.h"
#include "util/interrupt.h"

namespace {

struct Command {
  const char* name;
  int (*run)(int, char**);
  const char* summary;
};

const Command kCommands[] = {
    {"inspect", isoquad::cli::runInspect, "check meshes or a family: topology, sharp features, curvature"},
    {"design", isoquad::cli::runDesign, "sampling designs for a parameter space (star, smolyak, lhs)"},
    {"layout", isoquad::cli::runLayout, "compute the quad layout on a reference mesh"},
    {"mesh", isoquad::cli::runMesh, "mesh one instance with a layout into isotopological quads"},
    {"rom", isoquad::cli::runRom, "build a reduced order model from isotopological quad meshes"},
    {"build", isoquad::cli::runBuild, "the whole family: layout, quads for every instance, ROM"},
    {"plan", isoquad::cli::runPlan, "Slurm job files: layout, a mesh job array, the ROM (as build)"},
    {"report", isoquad::cli::runReport, "an HTML page with pictures of a build: layout, quality, ROM errors"},
    {"info", isoquad::cli::runInfo, "describe a ROM file"},
    {"eval", isoquad::cli::runEval, "evaluate a ROM at parameter values to GLB or OBJ"},
    {"view", isoquad::cli::runView, "write a web viewer of a ROM: a slider per parameter (docs/viewer.md)"},
};

void usage(FILE* out) {
  std::fprintf(out,
               "isoquad %s: isotopological quad meshes and reduced order models of shape families\n\n"
               "usage: isoquad <command> [options]\n       isoquad <command> --help\n\ncommands:\n",
               ISOQUAD_VERSION_STRING);
  for (const auto& c : kCommands) std::fprintf(out, "  %-8s %s\n", c.name, c.summary);
  std::fprintf(out, "\n  --version  print the version\n  --help     show this help\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    usage(stderr);
    return 2;
  }
  const char* name = argv[1];
  if (!std::strcmp(name, "--help") || !std::strcmp(name, "-h") || !std::strcmp(name, "help")) {
    usage(stdout);
    return 0;
  }
  if (!std::strcmp(name, "--version")) {
    std::printf("isoquad %s\n", ISOQUAD_VERSION_STRING);
    return 0;
  }
  // A signal removes the temporaries of files being written (util/atomic_file.h); `build`
  // turns it into a clean stop between instances.
  isoquad::installInterruptHandler();
  for (const auto& c : kCommands) {
    if (std::strcmp(name, c.name)) continue;
    try {
      return c.run(argc - 2, argv + 2);
    } catch (const std::exception& e) {
      // Library code reports bad input with exceptions that name the file and instance;
      // anything reaching here is still reported, never a crash.
      std::fprintf(stderr, "isoquad %s: error: %s\n", name, e.what());
      return 1;
    }
  }
  std::vector<std::string> names = {"--help", "--version"};
  for (const auto& c : kCommands) names.push_back(c.name);
  const std::string near = isoquad::cli::nearestName(name, names);
  std::fprintf(stderr, "isoquad: unknown command '%s'%s\n\n", name,
               near.empty() ? "" : ("; did you mean '" + near + "'?").c_str());
  usage(stderr);
  return 2;
}
