// isoquad eval: evaluate a ROM at parameter values into a GLB or OBJ, or write the whole ROM
// as a morph-target GLB. All the work is the runtime's (isoquad.h); this parses and reports.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "cli/args.h"
#include "cli/commands.h"
#include "isoquad.h"

namespace isoquad::cli {
namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Returns "NAME [UNIT] in [MIN, MAX]" for each parameter (no brackets without a unit), comma-separated.
std::string parameterNames(const iq_model* m) {
  std::string names;
  char range[80];
  for (size_t d = 0; d < iq_parameter_count(m); ++d) {
    iq_parameter_info info;
    iq_get_parameter(m, d, &info);
    std::snprintf(range, sizeof range, " in [%g, %g]", info.min, info.max);
    names += (d ? ", " : "") + std::string(info.name) + (*info.unit ? " [" + std::string(info.unit) + "]" : "") + range;
  }
  return names;
}

// Returns "NAME = VALUE UNIT, ..." of the point evaluated.
std::string parameterPoint(const iq_model* m, const std::vector<double>& params) {
  std::string point;
  char value[40];
  for (size_t d = 0; d < params.size(); ++d) {
    iq_parameter_info info;
    iq_get_parameter(m, d, &info);
    std::snprintf(value, sizeof value, " = %g", params[d]);
    point += (d ? ", " : "") + std::string(info.name) + value + (*info.unit ? " " + std::string(info.unit) : "");
  }
  return point;
}

// Applies NAME=VALUE settings onto the defaults; returns false with a message on a bad one.
bool applySettings(const iq_model* m, const std::vector<std::string>& settings, std::vector<double>& params,
                   std::string& error) {
  for (const std::string& s : settings) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      error = "--set '" + s + "': expected NAME=VALUE";
      return false;
    }
    const std::string name = s.substr(0, eq), value = s.substr(eq + 1);
    const long d = iq_find_parameter(m, name.c_str());
    if (d < 0) {
      error = "--set: the model has no parameter '" + name + "'; its parameters are " + parameterNames(m);
      return false;
    }
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || *end || errno == ERANGE || !std::isfinite(v)) {
      error = "--set " + name + ": '" + value + "' is not a finite number";
      return false;
    }
    params[size_t(d)] = v;
  }
  return true;
}

}  // namespace

int runEval(int argc, char** argv) {
  Args args("eval", "MODEL.iqrom [--set NAME=VALUE ...] -o OUT.glb|OUT.obj\n"
                    "       isoquad eval MODEL.iqrom --morph-targets [--animate NAME] -o FAMILY.glb",
            "Evaluate a ROM at parameter values (unset parameters take their defaults) and write the\n"
            "geometry as GLB (triangulated, with normals) or OBJ (quads and vertex order kept). With\n"
            "--morph-targets, write the whole ROM as one GLB: the design centre as base shape and a\n"
            "pair of targets per mode (mode1+, mode1-, ...) with weights in [0,1] over the parameter\n"
            "box, set for the given point. GLBs are +Y up in metres (glTF's frame) unless --frame model;\n"
            "OBJ keeps the model's coordinates (docs/gltf.md).");
  args.positional("MODEL.iqrom", "the ROM file");
  args.option("set", "NAME=VALUE", "a parameter value in the parameter's unit", std::nullopt, true);
  args.option("o", "FILE", "output file: .glb or .obj (.glb only with --morph-targets)");
  args.option("range", "POLICY", "parameters outside their range: clamp, extrapolate or error", "clamp");
  args.flag("morph-targets", "write the whole ROM as morph targets (GLB)");
  args.option("animate", "NAME", "with --morph-targets: add an animation sweeping this parameter");
  args.option("keyframes", "N", "animation keyframes", "33");
  args.option("frame", "FRAME", "GLB coordinates: gltf (+Y up, metres) or model (as stored)", "gltf");
  args.option("up", "AXIS", "the model's up axis, rotated to glTF's +Y: z or y", "z");
  args.option("metres-per-unit", "S", "scale to metres when the ROM's length unit is missing or wrong");
  std::string error;
  if (int code = args.parseOrExit(argc, argv); code >= 0) return code;
  const std::string out = args.get("o"), policy = args.get("range");
  const bool morph = args.has("morph-targets");
  auto usage = [](const std::string& msg) {
    std::fprintf(stderr, "isoquad eval: %s (see 'isoquad eval --help')\n", msg.c_str());
    return 2;
  };
  if (out.empty()) return usage("missing -o OUT.glb|OUT.obj");
  const bool obj = endsWith(out, ".obj");
  if (!obj && !endsWith(out, ".glb")) return usage("-o " + out + ": the output must end in .glb or .obj");
  if (morph && obj) return usage("--morph-targets writes a GLB, not " + out);
  if (args.has("animate") && !morph) return usage("--animate needs --morph-targets");
  iq_export_options options = {};
  if (policy == "clamp") options.range_policy = IQ_RANGE_CLAMP;
  else if (policy == "extrapolate") options.range_policy = IQ_RANGE_EXTRAPOLATE;
  else if (policy == "error") options.range_policy = IQ_RANGE_ERROR;
  else return usage("--range " + policy + ": expected clamp, extrapolate or error");
  long keyframes = 0;
  if (!args.getInt("keyframes", keyframes, error)) return usage(error);
  if (keyframes < 2 || keyframes > 100000) return usage("--keyframes must be in [2, 100000]");
  options.keyframes = unsigned(keyframes);
  const std::string frame = args.get("frame"), up = args.get("up");
  if (frame == "gltf") options.frame = IQ_FRAME_GLTF;
  else if (frame == "model") options.frame = IQ_FRAME_MODEL;
  else return usage("--frame " + frame + ": expected gltf or model");
  if (up == "z") options.model_up = IQ_UP_Z;
  else if (up == "y") options.model_up = IQ_UP_Y;
  else return usage("--up " + up + ": expected z or y");
  if (args.has("metres-per-unit")) {
    if (!args.getDouble("metres-per-unit", options.metres_per_unit, error)) return usage(error);
    if (!(options.metres_per_unit > 0) || !std::isfinite(options.metres_per_unit))
      return usage("--metres-per-unit must be a positive number");
    if (frame == "model") return usage("--metres-per-unit applies to --frame gltf only");
  }

  const std::string path = args.positionals()[0];
  iq_model* raw = nullptr;
  iq_error err;
  if (iq_open_file(path.c_str(), nullptr, &raw, &err) != IQ_OK) {
    std::fprintf(stderr, "isoquad eval: error: %s\n", err.message);
    return 1;
  }
  struct Closer {
    iq_model* m;
    ~Closer() { iq_close(m); }
  } model{raw};
  std::vector<double> params(iq_parameter_count(raw));
  iq_default_parameters(raw, params.data(), params.size());
  if (!applySettings(raw, args.getAll("set"), params, error)) return usage(error);
  if (args.has("animate")) {
    const long d = iq_find_parameter(raw, args.get("animate").c_str());
    if (d < 0)
      return usage("--animate: the model has no parameter '" + args.get("animate") + "'; its parameters are " +
                   parameterNames(raw));
    options.animate = 1;
    options.animate_parameter = size_t(d);
  }
  // Refuse a point outside the range (--range error) or one whose result is not finite, naming
  // the parameter; then report what the range policy did and the predicted uncertainty.
  iq_eval_options eo = {options.range_policy};
  if (iq_explain_eval(raw, params.data(), params.size(), &eo, &err) != IQ_OK) {
    std::fprintf(stderr, "isoquad eval: error: %s\n", err.message);
    return 1;
  }
  if (*err.message) std::fprintf(stderr, "isoquad eval: warning: %s\n", err.message);
  if (!obj && options.frame == IQ_FRAME_GLTF && !args.has("metres-per-unit") && iq_metres_per_length_unit(raw) == 0)
    std::fprintf(stderr,
                 "isoquad eval: warning: %s states %s length unit: the GLB is rotated to +Y up but not scaled to "
                 "metres (pass --metres-per-unit)\n",
                 path.c_str(), *iq_length_unit(raw) ? ("an unknown (" + std::string(iq_length_unit(raw)) + ")").c_str() : "no");
  std::printf("at %s\n", parameterPoint(raw, params).c_str());
  iq_uncertainty u;
  const std::string unit = *iq_length_unit(raw) ? iq_length_unit(raw) : "length units";
  if (iq_eval_uncertainty(raw, params.data(), params.size(), &eo, &u, nullptr) == IQ_OK)
    std::printf("predicted uncertainty: %g %s RMS (kriging %g, truncation %g)\n", u.total_rms,
                unit.c_str(), u.kriging_rms, u.truncation_rms);

  const iq_status s = morph ? iq_write_morph_glb_file(raw, params.data(), params.size(), &options, out.c_str())
      : obj ? iq_write_obj_file(raw, params.data(), params.size(), &options, out.c_str())
            : iq_write_glb_file(raw, params.data(), params.size(), &options, out.c_str());
  if (s != IQ_OK) {
    std::fprintf(stderr, "isoquad eval: error: %s: %s\n", out.c_str(), iq_status_message(s));
    return 1;
  }
  std::printf("wrote %s (%zu vertices, %zu quads%s)\n", out.c_str(), iq_vertex_count(raw), iq_quad_count(raw),
              morph ? ", morph targets" : "");
  return 0;
}

}  // namespace isoquad::cli
