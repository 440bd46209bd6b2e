// isoquad design: a sampling design of the parameter space in SPEC.csv, written as a CSV
// with one column per parameter, plus its minimum pairwise distance for comparison.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "cli/args.h"
#include "cli/commands.h"
#include "design/design_csv.h"
#include "design/design_metrics.h"
#include "design/latin_hypercube.h"
#include "design/parameter_spec.h"
#include "design/smolyak_grid.h"
#include "design/star_design.h"
#include "util/atomic_file.h"

namespace isoquad::cli {
namespace {

int badCommandLine(const std::string& message) {
  std::fprintf(stderr, "isoquad design: %s\n", message.c_str());
  return 2;
}

}  // namespace

int runDesign(int argc, char** argv) {
  Args args("design", "SPEC.csv --method star|smolyak|lhs [options] -o design.csv",
            "Writes a sampling design of the parameter space in SPEC.csv (header name,min,max[,unit],\n"
            "one row per parameter) as a CSV: header = parameter names, one row per point.\n"
            "Methods:\n"
            "  star     the centre plus 4 levels along each axis, 1+4d points (37 for d=9); the\n"
            "           levels are min, mid-low, mid-high, max (normalised 0, 0.25, 0.75, 1), the\n"
            "           other parameters at the centre.\n"
            "  smolyak  Smolyak sparse grid on nested Clenshaw-Curtis points, --level L\n"
            "           (level 1: 2d+1 points, level 2: 2d^2+2d+1; d=2: 1, 5, 13, 29 for L=0..3).\n"
            "  lhs      maximin Latin hypercube of --points N: a seeded random LHS improved by\n"
            "           simulated annealing of column swaps on the Morris-Mitchell phi_50\n"
            "           criterion; the same seed gives the same design.\n"
            "Prints the minimum pairwise distance in normalised [0,1]^d (to stderr when the\n"
            "design goes to stdout).");
  args.positional("SPEC.csv", "parameter spec: name,min,max[,unit]");
  args.option("method", "METHOD", "star, smolyak or lhs");
  args.option("level", "L", "Smolyak level", std::string("2"));
  args.option("points", "N", "number of LHS points");
  args.option("seed", "S", "LHS random seed", std::string("1"));
  args.option("iterations", "K", "LHS annealing swaps (0: 200*N*d, at least 20000)", std::string("0"));
  args.option("compare-random", "K", "also print the median minimum distance of K random LHS of the same size");
  args.option("o", "FILE", "output CSV ('-' for stdout)", std::string("-"));
  std::string error;
  if (!args.parse(argc, argv, error)) return badCommandLine(error);
  if (args.helpRequested()) {
    std::fputs(args.help().c_str(), stdout);
    return 0;
  }
  const std::string method = args.get("method");
  if (method.empty()) return badCommandLine("--method is required (star, smolyak or lhs)");
  if (method != "star" && method != "smolyak" && method != "lhs")
    return badCommandLine("unknown --method '" + method + "' (star, smolyak or lhs)");
  if (method != "lhs" && (args.getAll("points").size() || args.getAll("compare-random").size()))
    return badCommandLine("--points and --compare-random apply to --method lhs only");

  std::vector<design::Parameter> params;
  try {
    params = design::readParameterSpec(args.positionals()[0]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "isoquad design: %s\n", e.what());
    return 1;
  }
  const int dims = static_cast<int>(params.size());

  design::Design d;
  long compare = 0;
  if (method == "star") {
    d = design::starDesign(dims);
  } else if (method == "smolyak") {
    long level = 0;
    if (!args.getInt("level", level, error)) return badCommandLine(error);
    if (level < 0 || level > 12) return badCommandLine("--level must be in [0, 12]");
    if (design::smolyakGridSize(dims, static_cast<int>(level)) > 10'000'000)
      return badCommandLine("--level " + std::to_string(level) + " gives more than 10 million points for " +
                            std::to_string(dims) + " parameters");
    d = design::smolyakGrid(dims, static_cast<int>(level));
  } else {
    long n = 0, seed = 0, iterations = 0;
    if (args.getAll("points").empty()) return badCommandLine("--method lhs needs --points N");
    if (!args.getInt("points", n, error) || !args.getInt("seed", seed, error) ||
        !args.getInt("iterations", iterations, error))
      return badCommandLine(error);
    if (n < 2 || n > 100000) return badCommandLine("--points must be in [2, 100000]");
    if (iterations < 0) return badCommandLine("--iterations must be >= 0");
    if (args.getAll("compare-random").size()) {
      if (!args.getInt("compare-random", compare, error)) return badCommandLine(error);
      if (compare < 1 || compare > 100000) return badCommandLine("--compare-random must be in [1, 100000]");
    }
    design::MaximinOptions opt;
    opt.iterations = iterations;
    d = design::maximinLatinHypercube(static_cast<int>(n), dims, static_cast<uint64_t>(seed), opt);
  }

  const std::string out_path = args.get("o");
  const bool to_stdout = out_path == "-";
  if (to_stdout) {
    design::writeDesignCsv(std::cout, d, params);
    std::cout.flush();
  } else {
    try {
      AtomicFile file(out_path);
      std::ofstream out(file.temp());
      if (out) design::writeDesignCsv(out, d, params);
      out.close();
      if (!out) throw std::runtime_error(out_path + ": write failed");
      file.commit();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "isoquad design: cannot write %s (%s)\n", out_path.c_str(), e.what());
      return 1;
    }
  }
  FILE* info = to_stdout ? stderr : stdout;
  std::fprintf(info, "%s design: %zu points, %d parameters\n", method.c_str(), d.size(), dims);
  std::fprintf(info, "min pairwise distance (normalised [0,1]^%d): %.6f\n", dims,
               design::minPairwiseDistance(d));
  if (compare > 0) {
    // A seed stream apart from the design's so the baseline is not the design's start.
    double median = design::medianRandomLhsMinDistance(static_cast<int>(d.size()), dims,
                                                       static_cast<int>(compare), 0x9e3779b97f4a7c15ULL);
    std::fprintf(info, "median min pairwise distance of %ld random LHS: %.6f\n", compare, median);
  }
  return 0;
}

}  // namespace isoquad::cli
