#pragma once
// The isoquad subcommands. Each lives in cmd_<name>.cpp and is thin: parse the command line
// (cli/args.h), call the library, print a table or --json. Returns the process exit code:
// 0 success, 1 bad input data (file, instance, mesh), 2 bad command line.
namespace isoquad::cli {

int runInspect(int argc, char** argv);  // mesh checks, topology, sharp features
int runDesign(int argc, char** argv);   // sampling designs (star, Smolyak, LHS)
int runRom(int argc, char** argv);      // POD + kriging from isotopological quad meshes
int runInfo(int argc, char** argv);     // describe a ROM file
int runEval(int argc, char** argv);     // evaluate a ROM to GLB / OBJ
int runLayout(int argc, char** argv);   // quad layout on a reference mesh
int runMesh(int argc, char** argv);     // one instance's quads from a layout
int runBuild(int argc, char** argv);    // the whole family: layout, meshes, ROM
int runPlan(int argc, char** argv);     // Slurm job files for a family build
int runReport(int argc, char** argv);   // HTML page with pictures of a build
int runView(int argc, char** argv);     // web viewer folder of a ROM

}  // namespace isoquad::cli
