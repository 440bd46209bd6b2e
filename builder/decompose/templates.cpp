// Parsing the template JSON; the built-in set is templates/default.json, embedded at build
// time (CMake configure_file) so the file and the binary cannot drift apart.
#include "decompose/templates.h"
#include "decompose_default_templates.h"

#include <nlohmann/json.hpp>

namespace isoquad {

namespace {
const char* kDefault = generated::kDefaultTemplates;
}  // namespace

const char* builtinTemplatesJson() { return kDefault; }

Result<Templates> parseTemplates(const nlohmann::json& doc, const std::string& source) {
  using R = Result<Templates>;
  Templates t;
  t.source = source;
  auto fail = [&](const std::string& what) { return R::failure(source + ": " + what); };
  if (!doc.is_object() || doc.value("format", "") != "isoquad-templates")
    return fail("not an isoquad template file (\"format\": \"isoquad-templates\" missing)");
  if (doc.value("version", 0) != 1) return fail("unsupported version (this build reads version 1)");
  if (!doc.contains("templates") || !doc["templates"].is_array()) return fail("\"templates\" must be an array");
  bool pant = false, annulus = false, disk = false, corner_loop = false, loops = false;
  for (size_t i = 0; i < doc["templates"].size(); ++i) {
    const auto& e = doc["templates"][i];
    const std::string where = "templates[" + std::to_string(i) + "]";
    if (!e.is_object() || !e.contains("region") || !e.contains("scheme")) return fail(where + " needs \"region\" and \"scheme\"");
    const std::string region = e["region"].get<std::string>(), scheme = e["scheme"].get<std::string>();
    if (region == "pant") {
      const auto ps = parseScheme<PantScheme>(scheme);
      if (!ps || *ps == PantScheme::CornerGrid)
        return fail(where + ": pant scheme '" + scheme + "' is unknown (known: hub-ring, four-cuboid)");
      if (pant) return fail(where + ": a second template for \"pant\"");
      t.pant.scheme = *ps;
      if (e.contains("hub")) {
        t.pant.hub_rule.clear();
        for (const auto& h : e["hub"]) {
          std::string s = h.get<std::string>();
          const auto rule = parseScheme<HubRule>(s);
          if (!rule) return fail(where + ".hub: '" + s + "' is not config, sharp, shortest or longest");
          t.pant.hub_rule.push_back(*rule);
        }
        if (t.pant.hub_rule.empty()) return fail(where + ".hub is empty");
      }
      t.pant.ring_level = e.value("ring_level", 0.5);
      if (!(t.pant.ring_level > 0.05 && t.pant.ring_level < 0.95)) return fail(where + ".ring_level must lie in (0.05, 0.95)");
      t.pant.hub_square_level = e.value("hub_square_level", 0.25);
      if (!(t.pant.hub_square_level > 0.02 && t.pant.hub_square_level < 0.6))
        return fail(where + ".hub_square_level must lie in (0.02, 0.6)");
      const std::string square = e.value("hub_square", "auto");
      const auto hs = parseScheme<HubSquare>(square);
      if (!hs) return fail(where + ".hub_square '" + square + "' is unknown (known: " + knownSchemes<HubSquare>() + ")");
      t.pant.hub_square = *hs;
      const std::string construction = e.value("construction", "harmonic-lines");
      const auto cc = parseScheme<CuboidConstruction>(construction);
      if (!cc) return fail(where + ".construction '" + construction + "' is unknown (known: " + knownSchemes<CuboidConstruction>() + ")");
      t.pant.construction = *cc;
      const std::string corner_hub = e.value("corner_hub", "corner-grid");
      const auto ch = parseScheme<PantScheme>(corner_hub);
      if (!ch || *ch == PantScheme::HubRing)
        return fail(where + ".corner_hub '" + corner_hub + "' is unknown (known: corner-grid, four-cuboid)");
      t.pant.corner_hub = *ch;
      pant = true;
    } else if (region == "annulus") {
      if (scheme != "gradient-arcs") return fail(where + ": annulus scheme '" + scheme + "' is unknown (known: gradient-arcs)");
      t.annulus.corners_from = e.value("corners_from", "loop-with-nodes");
      if (t.annulus.corners_from != "loop-with-nodes") return fail(where + ".corners_from must be loop-with-nodes");
      annulus = true;
    } else if (region == "disk") {
      if (scheme != "corner-patch") return fail(where + ": disk scheme '" + scheme + "' is unknown (known: corner-patch)");
      if (disk) return fail(where + ": a second template for \"disk\"");
      t.disk.corners = e.value("corners", 4);
      if (t.disk.corners != 4) return fail(where + ".corners: " + std::to_string(t.disk.corners) + " (this build lays out 4-corner disks only)");
      disk = true;
    } else if (region == "corner-loop") {
      if (scheme != "corner-nodes") return fail(where + ": corner-loop scheme '" + scheme + "' is unknown (known: corner-nodes)");
      if (corner_loop) return fail(where + ": a second template for \"corner-loop\"");
      t.corner_loop.pant_leg_corners = e.value("pant_leg_corners", 4);
      if (t.corner_loop.pant_leg_corners != 4)
        return fail(where + ".pant_leg_corners: " + std::to_string(t.corner_loop.pant_leg_corners) +
                    " (the four-cuboid's branch square has 4 nodes)");
      corner_loop = true;
    } else if (region == "loops-n") {
      const auto ls = parseScheme<LoopsScheme>(scheme);
      if (!ls) return fail(where + ": loops-n scheme '" + scheme + "' is unknown (known: " + knownSchemes<LoopsScheme>() + ")");
      if (loops) return fail(where + ": a second template for \"loops-n\"");
      t.loops.scheme = *ls;
      const std::string fallback = e.value("fallback", std::string(*ls == LoopsScheme::Sectors ? "pants" : ""));
      if (fallback != "" && fallback != "pants") return fail(where + ".fallback must be \"pants\" or \"\"");
      t.loops.fallback = fallback.empty() ? std::nullopt : std::optional<LoopsScheme>(LoopsScheme::Pants);
      loops = true;
    } else {
      return fail(where + ": region class '" + region + "' has no scheme in this build (known: pant, annulus, disk, corner-loop, loops-n)");
    }
  }
  // disk, corner-loop and loops-n may be left out (files written before them): their defaults apply.
  if (!pant || !annulus) return fail("needs one template for \"pant\" and one for \"annulus\"");
  return R::success(std::move(t));
}

Templates builtinTemplates() {
  auto t = parseTemplates(nlohmann::json::parse(kDefault), "built-in templates");
  return t.value;  // tests/decompose parses the built-in file and fails on any error
}

}  // namespace isoquad
