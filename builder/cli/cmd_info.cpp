// isoquad info: describe a ROM file (parameters, sizes, modes, error estimates, provenance)
// as a table or --json. Reads through the runtime, so it shows exactly what eval will accept.
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/args.h"
#include "cli/commands.h"
#include "isoquad.h"
#include "isoquad_rom_generated.h"

namespace isoquad::cli {
namespace {

const char* kernelName(fb::KernelKind k) { return fb::EnumNameKernelKind(k); }
const char* trendName(fb::TrendKind t) { return fb::EnumNameTrendKind(t); }
std::string str(const flatbuffers::String* s) { return s ? s->str() : std::string(); }

nlohmann::json describe(const iq_model* m, const std::string& path) {
  size_t size = 0;
  const fb::Model* f = fb::GetModel(iq_model_bytes(m, &size));
  nlohmann::json j;
  j["file"] = path;
  j["bytes"] = size + IQ_TRAILER_SIZE;  // the file: FlatBuffer + integrity trailer
  j["integrity"] = "CRC-32C verified";
  j["format"] = {{"major", f->format_major()}, {"minor", f->format_minor()}};
  j["length_unit"] = iq_length_unit(m);
  j["parameters"] = nlohmann::json::array();
  for (size_t d = 0; d < iq_parameter_count(m); ++d) {
    iq_parameter_info p;
    iq_get_parameter(m, d, &p);
    j["parameters"].push_back({{"name", p.name}, {"unit", p.unit}, {"min", p.min}, {"max", p.max},
                               {"default", p.default_value}, {"period", p.period}});
  }
  j["vertices"] = iq_vertex_count(m);
  j["quads"] = iq_quad_count(m);
  j["triangles"] = iq_triangle_count(m);
  j["modes"] = iq_mode_count(m);
  j["snapshots"] = iq_snapshot_count(m);
  j["quantized"] = iq_is_quantized(m) != 0;
  const fb::Interpolation* in = f->interpolation();
  j["interpolation"] = in->kind() == fb::InterpolationKind::Kriging ? "kriging" : "rbf";
  j["variance"] = iq_has_variance(m) != 0;
  nlohmann::json modes = nlohmann::json::array();
  for (size_t k = 0; k < in->modes()->size(); ++k) {
    const fb::Interpolant* mi = in->modes()->Get((flatbuffers::uoffset_t)k);
    nlohmann::json mj = {{"kernel", kernelName(mi->kernel())}, {"trend", trendName(mi->trend())},
                         {"loo_rms", mi->loo_rms()}};
    if (k < f->singular_values()->size()) mj["singular_value"] = f->singular_values()->Get((flatbuffers::uoffset_t)k);
    std::vector<double> ls(mi->length_scales()->begin(), mi->length_scales()->end());
    mj["length_scales"] = ls;
    modes.push_back(mj);
  }
  j["mode_models"] = modes;
  if (const fb::ErrorEstimates* e = f->errors()) {
    j["errors"] = {{"loo_rms_length", e->loo_rms_length()}, {"loo_max_length", e->loo_max_length()},
                   {"truncation_rms", e->truncation_rms()}, {"captured_energy", e->captured_energy()},
                   {"bbox_diagonal", e->bbox_diagonal()}};
  }
  if (const fb::Provenance* p = f->provenance()) {
    nlohmann::json inputs = nlohmann::json::array();
    if (p->inputs())
      for (const fb::InputHash* h : *p->inputs()) inputs.push_back({{"path", str(h->path())}, {"sha256", str(h->sha256())}});
    j["provenance"] = {{"builder_version", str(p->builder_version())}, {"created_utc", str(p->created_utc())},
                       {"command_line", str(p->command_line())}, {"family", str(p->family())},
                       {"inputs", inputs}};
  }
  return j;
}

void printTable(const nlohmann::json& j) {
  const std::string unit = j["length_unit"].get<std::string>();
  std::printf("%s: isoquad ROM format %d.%d, %zu bytes, %s\n", j["file"].get<std::string>().c_str(),
              j["format"]["major"].get<int>(), j["format"]["minor"].get<int>(), j["bytes"].get<size_t>(),
              j["integrity"].get<std::string>().c_str());
  std::printf("parameters: %zu\n", j["parameters"].size());
  for (const auto& p : j["parameters"]) {
    std::printf("  %-16s [%s]  min %g  max %g  default %g", p["name"].get<std::string>().c_str(),
                p["unit"].get<std::string>().c_str(), p["min"].get<double>(), p["max"].get<double>(),
                p["default"].get<double>());
    if (p["period"].get<double>() > 0) std::printf("  cyclic, period %g", p["period"].get<double>());
    std::printf("\n");
  }
  std::printf("mesh: %zu vertices, %zu quads, %zu triangles\n", j["vertices"].get<size_t>(),
              j["quads"].get<size_t>(), j["triangles"].get<size_t>());
  std::printf("modes: %zu (%s) from %zu snapshots; %s interpolation, variance %s\n", j["modes"].get<size_t>(),
              j["quantized"].get<bool>() ? "16-bit quantized" : "float32", j["snapshots"].get<size_t>(),
              j["interpolation"].get<std::string>().c_str(), j["variance"].get<bool>() ? "stored" : "not stored");
  size_t k = 0;
  for (const auto& mj : j["mode_models"]) {
    std::printf("  mode %2zu: %s, %s trend, singular value %g, LOO RMS %g %s\n", ++k,
                mj["kernel"].get<std::string>().c_str(), mj["trend"].get<std::string>().c_str(),
                mj.value("singular_value", 0.0), mj["loo_rms"].get<double>(), unit.c_str());
  }
  if (j.contains("errors")) {
    const auto& e = j["errors"];
    std::printf("errors: LOO RMS %g %s, LOO max %g %s, truncation RMS %g %s, captured energy %.6f, "
                "mean-shape diagonal %g %s\n",
                e["loo_rms_length"].get<double>(), unit.c_str(), e["loo_max_length"].get<double>(), unit.c_str(),
                e["truncation_rms"].get<double>(), unit.c_str(), e["captured_energy"].get<double>(),
                e["bbox_diagonal"].get<double>(), unit.c_str());
  }
  if (j.contains("provenance")) {
    const auto& p = j["provenance"];
    std::printf("provenance: family '%s', built by %s at %s\n  command: %s\n",
                p["family"].get<std::string>().c_str(), p["builder_version"].get<std::string>().c_str(),
                p["created_utc"].get<std::string>().c_str(), p["command_line"].get<std::string>().c_str());
    for (const auto& in : p["inputs"])
      std::printf("  input %s sha256 %s\n", in["path"].get<std::string>().c_str(), in["sha256"].get<std::string>().c_str());
  }
}

}  // namespace

int runInfo(int argc, char** argv) {
  Args args("info", "MODEL.iqrom [--json]",
            "Describe a ROM file: parameters, sizes, modes, error estimates, provenance. The file is\n"
            "fully verified first (the same checks as the runtime's iq_open_file).");
  args.positional("MODEL.iqrom", "the ROM file");
  args.flag("json", "print JSON instead of a table");
  if (int code = args.parseOrExit(argc, argv); code >= 0) return code;
  const std::string path = args.positionals()[0];
  iq_model* m = nullptr;
  iq_error err;
  if (iq_open_file(path.c_str(), nullptr, &m, &err) != IQ_OK) {
    std::fprintf(stderr, "isoquad info: error: %s\n", err.message);
    return 1;
  }
  nlohmann::json j = describe(m, path);
  iq_close(m);
  if (args.has("json"))
    std::printf("%s\n", j.dump(2).c_str());
  else
    printTable(j);
  return 0;
}

}  // namespace isoquad::cli
