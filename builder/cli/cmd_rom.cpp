// isoquad rom: POD + kriging (or RBF) from a params.csv of isotopological quad meshes.
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/args.h"
#include "cli/commands.h"
#include "rom/param_table.h"
#include "rom/provenance.h"
#include "rom/rom_build.h"
#include "rom/rom_file.h"
#include "rom/validation.h"
#include "family/family_check.h"
#include "family/quads_folder.h"

namespace isoquad::cli {
namespace {

using namespace isoquad::rom;

const char* kernelName(Kernel k) {
  switch (k) {
    case Kernel::SquaredExponential: return "se";
    case Kernel::Matern52: return "matern52";
    case Kernel::ThinPlateSpline: return "tps";
    case Kernel::Multiquadric: return "mq";
  }
  return "?";
}

std::string jsonString(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\', o += c;
    else if (static_cast<unsigned char>(c) < 0x20) { char b[8]; std::snprintf(b, sizeof b, "\\u%04x", c); o += b; }
    else o += c;
  }
  return o + "\"";
}

std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

std::string numArray(const Eigen::VectorXd& v) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? "," : "") + num(v(i));
  return s + "]";
}

// Parses the options into RomOptions; false + error on a bad command line.
bool romOptions(const Args& a, RomOptions& o, std::string& error) {
  if (a.has("modes") && a.has("energy")) return error = "give --modes or --energy, not both", false;
  if (a.has("modes")) {
    long k = 0;
    if (!a.getInt("modes", k, error)) return false;
    if (k < 1) return error = "--modes must be >= 1", false;
    o.truncation.modes = int(k);
  }
  if (a.has("energy")) {
    if (!a.getDouble("energy", o.truncation.energy, error)) return false;
    if (!(o.truncation.energy > 0 && o.truncation.energy <= 1)) return error = "--energy must be in (0, 1]", false;
  }
  const std::string interp = a.get("interp");
  if (interp == "kriging") o.interpolation = InterpolationKind::Kriging;
  else if (interp == "rbf") o.interpolation = InterpolationKind::Rbf;
  else return error = "--interp must be kriging or rbf (got '" + interp + "')", false;
  const bool kriging = o.interpolation == InterpolationKind::Kriging;
  std::string kernel = a.has("kernel") ? a.get("kernel") : kriging ? "se" : "tps";
  Kernel k;
  if (kernel == "se") k = Kernel::SquaredExponential;
  else if (kernel == "matern52") k = Kernel::Matern52;
  else if (kernel == "tps") k = Kernel::ThinPlateSpline;
  else if (kernel == "mq") k = Kernel::Multiquadric;
  else return error = "--kernel must be se, matern52, tps or mq (got '" + kernel + "')", false;
  if (kriging && (k == Kernel::ThinPlateSpline || k == Kernel::Multiquadric))
    return error = "--kernel " + kernel + " is an RBF kernel: use --interp rbf, or se / matern52", false;
  if (!kriging && (k == Kernel::SquaredExponential || k == Kernel::Matern52))
    return error = "--kernel " + kernel + " is a kriging kernel: use tps or mq with --interp rbf", false;
  for (const std::string& p : a.getAll("periodic")) {
    auto eq = p.find('=');
    char* end = nullptr;
    const double period = eq == std::string::npos ? 0 : std::strtod(p.c_str() + eq + 1, &end);
    if (eq == std::string::npos || eq == 0 || end == p.c_str() + eq + 1 || *end || !(period > 0))
      return error = "--periodic wants NAME=PERIOD with PERIOD > 0 (got '" + p + "')", false;
    o.periods[p.substr(0, eq)] = period;
  }
  // A linear trend breaks periodicity, so periodic parameters default to a constant trend.
  std::string trend = a.has("trend") ? a.get("trend") : o.periods.empty() ? "linear" : "constant";
  Trend t;
  if (trend == "none") t = Trend::None;
  else if (trend == "constant") t = Trend::Constant;
  else if (trend == "linear") t = Trend::Linear;
  else return error = "--trend must be none, constant or linear (got '" + trend + "')", false;
  if (k == Kernel::ThinPlateSpline && t != Trend::Linear)
    return error = "the thin-plate spline needs --trend linear", false;
  if (!o.periods.empty() && t == Trend::Linear)
    return error = "--trend linear is not periodic: use --trend constant with --periodic", false;
  if (kriging) o.kriging.kernel = k, o.kriging.trend = t;
  else o.rbf.kernel = k, o.rbf.trend = t;
  const std::string nugget = a.get("nugget");
  if (nugget == "auto") {
    o.kriging.estimate_nugget = true;
  } else {
    if (!a.getDouble("nugget", o.kriging.nugget, error)) return false;
    if (!(o.kriging.nugget >= 0)) return error = "--nugget must be >= 0 or auto", false;
  }
  const std::string likelihood = a.get("likelihood");
  if (likelihood != "reml" && likelihood != "ml")
    return error = "--likelihood must be reml or ml (got '" + likelihood + "')", false;
  o.kriging.reml = likelihood == "reml";
  long starts = 0, threads = 0;
  if (!a.getInt("starts", starts, error) || !a.getInt("threads", threads, error)) return false;
  if (starts < 1) return error = "--starts must be >= 1", false;
  if (threads < 0) return error = "--threads must be >= 0", false;
  o.kriging.starts = int(starts);
  o.threads = int(threads);
  const std::string sharing = a.get("hyperparameters");
  if (sharing == "auto") o.sharing = HyperparameterSharing::Auto;
  else if (sharing == "shared") o.sharing = HyperparameterSharing::Shared;
  else if (sharing == "per-mode") o.sharing = HyperparameterSharing::PerMode;
  else return error = "--hyperparameters must be auto, shared or per-mode (got '" + sharing + "')", false;
  const std::string pod = a.get("pod");
  if (pod == "gram") o.pod = PodMethod::Gram;
  else if (pod == "svd") o.pod = PodMethod::Svd;
  else return error = "--pod must be gram or svd (got '" + pod + "')", false;
  o.length_unit = a.get("unit");
  return true;
}

std::string baseName(const std::string& p) {
  auto s = p.find_last_of('/');
  std::string b = s == std::string::npos ? p : p.substr(s + 1);
  auto dot = b.find_last_of('.');
  return dot == std::string::npos ? b : b.substr(0, dot);
}

void printSummary(const Rom& rom, const std::string& out, double seconds, const ValidationResult* v) {
  const auto& e = rom.errors;
  const std::string u = rom.length_unit.empty() ? "" : " " + rom.length_unit;
  const double diag = e.bbox_diagonal > 0 ? e.bbox_diagonal : 1;
  std::printf("isoquad rom: %zu snapshots x %zu vertices, %zu parameters -> %s (%.2f s)\n",
              size_t(rom.training.points.rows()), rom.vertexCount(), rom.parameters.size(), out.c_str(), seconds);
  std::printf("interpolation: %s, kernel %s, bbox diagonal %.6g%s\n",
              rom.kind == InterpolationKind::Kriging ? "kriging" : "rbf",
              kernelName(rom.interpolants.at(0).kernel), e.bbox_diagonal, u.c_str());
  std::printf("\n mode  singular value  energy %%   cum %%   LOO rms coeff  length scales\n");
  const double total = rom.singular_values.squaredNorm();
  double cum = 0;
  for (int k = 0; k < rom.modeCount(); ++k) {
    const double s = rom.singular_values(k), en = total > 0 ? s * s / total : 0;
    cum += en;
    std::string ls;
    for (Eigen::Index d = 0; d < rom.interpolants[size_t(k)].length_scales.size(); ++d)
      ls += (d ? " " : "") + num(rom.interpolants[size_t(k)].length_scales(d));
    std::printf(" %4d  %14.6g  %8.4f  %7.4f  %13.6g  %s\n", k + 1, s, 100 * en, 100 * cum,
                rom.interpolants[size_t(k)].loo_rms, ls.c_str());
  }
  std::printf("\ncaptured energy %.8f; truncation RMS %.6g%s (%.3g%% of diag)\n", e.captured_energy,
              e.truncation_rms, u.c_str(), 100 * e.truncation_rms / diag);
  std::printf("leave-one-out vertex error: RMS %.6g%s (%.3g%% of diag), max %.6g%s (%.3g%% of diag)\n",
              e.loo_rms_length, u.c_str(), 100 * e.loo_rms_length / diag, e.loo_max_length, u.c_str(),
              100 * e.loo_max_length / diag);
  std::printf("projection RMS vs modes:");
  for (Eigen::Index k = 0; k < e.projection_rms.size(); ++k) std::printf(" %ld:%.3g", long(k), e.projection_rms(k));
  std::printf("\n");
  if (v) {
    std::printf("validation on %zu held-out instances: RMS %.6g%s (%.3g%% of diag), max %.6g%s (%.3g%% of diag)%s\n",
                v->rms.size(), v->rms_all, u.c_str(), 100 * v->rms_all / diag, v->max_all, u.c_str(),
                100 * v->max_all / diag,
                v->extrapolated ? (", " + std::to_string(v->extrapolated) + " outside the training ranges").c_str() : "");
    for (size_t i = 0; i < v->rms.size(); ++i)
      std::printf("  %-40s RMS %.6g max %.6g\n", v->meshes[i].c_str(), v->rms[i], v->max[i]);
  }
}

void printJson(const Rom& rom, const std::string& out, double seconds, const ValidationResult* v) {
  const auto& e = rom.errors;
  std::string s = "{\"output\":" + jsonString(out) + ",\"seconds\":" + num(seconds) +
                  ",\"snapshots\":" + std::to_string(rom.training.points.rows()) +
                  ",\"vertices\":" + std::to_string(rom.vertexCount()) + ",\"parameters\":[";
  for (size_t d = 0; d < rom.parameters.size(); ++d) {
    const auto& p = rom.parameters[d];
    s += std::string(d ? "," : "") + "{\"name\":" + jsonString(p.name) + ",\"min\":" + num(p.min) +
         ",\"max\":" + num(p.max) + ",\"period\":" + num(p.period) + "}";
  }
  s += "],\"interpolation\":\"" + std::string(rom.kind == InterpolationKind::Kriging ? "kriging" : "rbf") +
       "\",\"kernel\":\"" + kernelName(rom.interpolants.at(0).kernel) + "\",\"modes\":[";
  for (int k = 0; k < rom.modeCount(); ++k) {
    const auto& m = rom.interpolants[size_t(k)];
    s += std::string(k ? "," : "") + "{\"singular_value\":" + num(rom.singular_values(k)) +
         ",\"loo_rms\":" + num(m.loo_rms) + ",\"length_scales\":" + numArray(m.length_scales) +
         ",\"nugget\":" + num(m.nugget) + ",\"sigma2\":" + num(m.sigma2) + "}";
  }
  s += "],\"singular_values\":" + numArray(rom.singular_values) + ",\"captured_energy\":" + num(e.captured_energy) +
       ",\"truncation_rms\":" + num(e.truncation_rms) + ",\"projection_rms\":" + numArray(e.projection_rms) +
       ",\"loo_rms_length\":" + num(e.loo_rms_length) + ",\"loo_max_length\":" + num(e.loo_max_length) +
       ",\"bbox_diagonal\":" + num(e.bbox_diagonal) + ",\"length_unit\":" + jsonString(rom.length_unit);
  if (v) {
    s += ",\"validation\":{\"count\":" + std::to_string(v->rms.size()) + ",\"rms\":" + num(v->rms_all) +
         ",\"max\":" + num(v->max_all) + ",\"extrapolated\":" + std::to_string(v->extrapolated) + ",\"instances\":[";
    for (size_t i = 0; i < v->rms.size(); ++i)
      s += std::string(i ? "," : "") + "{\"mesh\":" + jsonString(v->meshes[i]) + ",\"rms\":" + num(v->rms[i]) +
           ",\"max\":" + num(v->max[i]) + "}";
    s += "]}";
  }
  std::printf("%s}\n", s.c_str());
}

// The first pass before any snapshot is read: the table's parameters and files (every problem
// listed), and, for a build's quads folder, that the table and meshes are exactly that build's.
void checkInputs(const std::string& csv, bool allow_failed, Progress& progress) {
  const FamilyTable t = readParamsCsv(csv);
  InputCheckOptions checks;
  checks.output_stems = false;  // nothing is written per mesh
  checks.read_meshes = false;   // the snapshots are read (and compared) next anyway
  std::vector<std::string> problems = checkFamilyInputs(t, checks, progress);
  if (auto manifest = readQuadsManifest(std::filesystem::path(csv).parent_path().string());
      manifest && manifest->table == std::filesystem::path(csv).filename().string()) {
    auto more = checkQuadsTable(t, *manifest, allow_failed);
    if (allow_failed && !manifest->failed.empty())
      std::fprintf(stderr, "isoquad rom: warning: %zu instances failed in the build and are left out (--allow-failed)\n",
                   manifest->failed.size());
    problems.insert(problems.end(), more.begin(), more.end());
  }
  throwInputProblems(csv, problems);
}

}  // namespace

int runRom(int argc, char** argv) {
  Args a("rom", "params.csv -o model.iqrom [options]",
         "Builds a reduced order model (POD + kriging or RBF per mode) from isotopological quad meshes\n"
         "(OBJ/PLY, identical connectivity) listed in params.csv (header mesh,<p1>,...; paths relative\n"
         "to the CSV). Reports singular values, leave-one-out and projection errors.");
  a.positional("params.csv", "the family table of the snapshots");
  a.option("o", "FILE", "output ROM file (.iqrom)");
  a.option("modes", "K", "keep K POD modes (default: by --energy)");
  a.option("energy", "E", "keep the fewest modes capturing this energy fraction (default 0.9999)");
  a.option("interp", "KIND", "kriging | rbf", std::string("kriging"));
  a.option("kernel", "NAME", "kriging: se | matern52 (default se); rbf: tps | mq (default tps)");
  a.option("trend", "KIND", "none | constant | linear (default linear; constant with --periodic)");
  a.option("nugget", "V", "kriging nugget relative to the process variance, or 'auto' to estimate it",
           std::string("1e-10"));
  a.option("periodic", "NAME=PERIOD", "parameter NAME is cyclic with PERIOD (parameter units); repeatable",
           std::nullopt, true);
  a.option("likelihood", "KIND", "kriging hyperparameters by reml (restricted) or ml (plain) likelihood",
           std::string("reml"));
  a.option("starts", "N", "multi-start L-BFGS runs per mode", std::string("6"));
  a.option("hyperparameters", "HOW",
           "kriging: per-mode (each mode its own likelihood), shared (one joint likelihood, one\n"
           "factorisation for all modes) or auto (shared above 100 instances; docs/rom.md)", std::string("auto"));
  a.option("pod", "METHOD", "gram (method of snapshots) | svd (BDCSVD)", std::string("gram"));
  a.option("threads", "N", "mode fits in parallel (0: all cores)", std::string("0"));
  a.option("unit", "NAME", "length unit stored in the file, e.g. mm", std::string(""));
  a.option("validate", "CSV", "evaluate at the held-out instances of this table and report vertex errors");
  a.flag("allow-failed", "fit a build's quads folder even though some of its instances failed (they are missing)");
  a.flag("quantize16", "store the modes as 16-bit integers with a scale per mode (half the mode bytes; see formats/README.md)");
  a.flag("json", "print the summary as JSON on stdout (progress as JSON lines on stderr)");
  a.flag("quiet", "no progress output");
  std::string error;
  if (int code = a.parseOrExit(argc, argv); code >= 0) return code;
  RomOptions options;
  if (!a.has("o") || a.get("o").empty()) error = "missing -o model.iqrom";
  if (error.empty()) romOptions(a, options, error);
  if (!error.empty()) {
    std::fprintf(stderr, "isoquad rom: %s (see 'isoquad rom --help')\n", error.c_str());
    return 2;
  }
  const std::string csv = a.positionals().at(0), out = a.get("o");
  Progress progress = Progress::fromFlags(a.has("quiet"), a.has("json"));
  try {
    ParamTable table = readParamTable(csv);
    checkInputs(csv, a.has("allow-failed"), progress);
    std::string command = "isoquad rom";
    for (int i = 0; i < argc; ++i) command += std::string(" ") + argv[i];
    std::vector<std::string> inputs{csv};
    inputs.insert(inputs.end(), table.meshes.begin(), table.meshes.end());
    Snapshots snapshots = readSnapshots(table.meshes, progress);
    progress.report("provenance", 0, 0, "sha256 of " + std::to_string(inputs.size()) + " files");
    Provenance provenance = makeProvenance(command, baseName(csv), inputs);
    options.units = parameterUnits(table);
    Rom rom = buildRom(std::move(snapshots), table.names, table.values, options, progress);
    rom.provenance = std::move(provenance);
    if (options.truncation.modes > rom.modeCount())
      std::fprintf(stderr, "isoquad rom: warning: %d modes asked, the snapshots have %d numerically non-zero ones\n",
                   options.truncation.modes, rom.modeCount());
    ValidationResult validation;
    const bool validate = a.has("validate");
    if (validate) validation = validateRom(rom, readParamTable(a.get("validate")), progress);
    RomFileOptions file_options;
    file_options.quantize_modes = a.has("quantize16");
    writeRomFile(rom, out, file_options);
    progress.done("rom", out);
    if (a.has("json")) printJson(rom, out, progress.elapsedSeconds(), validate ? &validation : nullptr);
    else printSummary(rom, out, progress.elapsedSeconds(), validate ? &validation : nullptr);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "isoquad rom: error: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace isoquad::cli
