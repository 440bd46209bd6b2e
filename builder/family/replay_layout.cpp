// layout.json with the replay record.
#include "family/replay_layout.h"

#include <fstream>

#include <nlohmann/json.hpp>

#include "layout/layout_json.h"
#include "mesh/feature_decision.h"
#include "transport/transport_json.h"
#include "util/atomic_file.h"

namespace isoquad {

namespace {

// The template options as the template file format (so layout.json can be read back by parseTemplates).
nlohmann::json templatesJson(const Templates& t) {
  std::vector<std::string> hub;
  for (HubRule r : t.pant.hub_rule) hub.push_back(schemeName(r));
  return {{"format", "isoquad-templates"},
          {"version", 1},
          {"templates",
           {{{"region", "pant"}, {"scheme", schemeName(t.pant.scheme)}, {"hub", hub}, {"ring_level", t.pant.ring_level},
             {"hub_square", schemeName(t.pant.hub_square)},
             {"hub_square_level", t.pant.hub_square_level}, {"construction", schemeName(t.pant.construction)},
             {"corner_hub", schemeName(t.pant.corner_hub)}},
            {{"region", "annulus"}, {"scheme", "gradient-arcs"}, {"corners_from", t.annulus.corners_from}},
            {{"region", "disk"}, {"scheme", t.disk.scheme}, {"corners", t.disk.corners}},
            {{"region", "loops-n"}, {"scheme", schemeName(t.loops.scheme)}, {"fallback", t.loops.fallback ? schemeName(*t.loops.fallback) : ""}},
            {{"region", "corner-loop"}, {"scheme", t.corner_loop.scheme}, {"pant_leg_corners", t.corner_loop.pant_leg_corners}}}}};
}

}  // namespace

void prepareFamilyTransport(FamilyLayout& f, const TriMesh& mesh, const LayoutCurves& curves) {
  // The transport is built from the mesh and curves as layout.json keeps them, so that a build
  // and a later `isoquad mesh` from the file take the very same path.
  auto m = meshFromJson(meshToJson(mesh), "reference mesh");
  auto c = m ? curvesFromJson(m.value, curvesToJson(mesh, curves), "reference curves") : Result<LayoutCurves>::failure(m.error);
  if (!c) throw LayoutError(f.reference + ": " + c.error);
  c.value.record = curves.record;
  c.value.regions = curves.regions;
  auto ref = std::make_shared<TriMesh>(std::move(m.value));
  auto src = prepareTransport(*ref, c.value, f.options, f.map_strain, f.loop_turn);
  if (!src) {
    if (!curves.record.general_regions.empty())
      throw LayoutError(f.reference + ": the transport cannot map this layout (" + src.error +
                        "), and a layout of the general construction is not replayed");
    f.transfer = "replay";
    f.transfer_note = src.error;
    return;
  }
  f.transfer = "transport";
  f.reference_mesh = ref;
  f.reference_curves = std::make_shared<LayoutCurves>(std::move(c.value));
  f.transport = src.value;
}

void saveFamilyLayout(const FamilyLayout& f, const std::string& path) {
  nlohmann::json doc = layoutToJson(f.layout);
  nlohmann::json fam = {{"reference", f.reference},
                        {"edge_length", f.edge_length},
                        {"sharp_angle_deg", f.options.features.sharp_angle_deg},
                        {"corner_turn_deg", f.options.features.corner_turn_deg},
                        {"sharp_band_deg", f.options.features.sharp_band_deg},
                        {"dangling_min_length", f.options.features.dangling_min_length},
                        {"match_distance", f.options.features.match_distance},
                        {"templates", templatesJson(f.options.templates)},
                        {"decomposition", recordToJson(f.record)}};
  if (f.options.features.reference) fam["features"] = featureReferenceToJson(*f.options.features.reference);
  if (!f.feature_notes.empty()) fam["feature_notes"] = f.feature_notes;
  fam["construction"] = f.construction;
  if (!f.construction_note.empty()) fam["construction_note"] = f.construction_note;
  if (!f.candidates.empty()) fam["candidates"] = candidatesToJson(f.candidates);
  if (f.component.chosen()) fam["component"] = componentChoiceText(f.component);
  fam["transfer"] = f.transfer;
  if (!f.transfer_note.empty()) fam["transfer_note"] = f.transfer_note;
  if (f.transfer == "transport") fam["map_strain"] = f.map_strain, fam["loop_turn"] = f.loop_turn;
  if (f.transport)
    fam["transport"] = {{"version", 1}, {"mesh", meshToJson(*f.reference_mesh)},
                        {"curves", curvesToJson(*f.reference_mesh, *f.reference_curves)}};
  if (f.options.hub_near) fam["hub_near"] = {(*f.options.hub_near)[0], (*f.options.hub_near)[1], (*f.options.hub_near)[2]};
  doc["family"] = fam;
  const std::string text = doc.dump(1) + "\n";
  writeFileAtomically(path, text.data(), text.size());
}

FamilyLayout loadFamilyLayout(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw LayoutError(path + ": cannot open the layout file");
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw LayoutError(path + ": not valid JSON: " + e.what());
  }
  FamilyLayout f;
  f.layout = layoutFromJson(doc, path);
  if (!doc.contains("family") || !doc["family"].is_object())
    throw LayoutError(path + ": no \"family\" object: this layout was not made by 'isoquad layout' and cannot be replayed");
  const auto& fam = doc["family"];
  try {
    f.reference = fam.at("reference").get<std::string>();
    f.edge_length = fam.at("edge_length").get<double>();
    f.options.features.sharp_angle_deg = fam.at("sharp_angle_deg").get<double>();
    f.options.features.corner_turn_deg = fam.at("corner_turn_deg").get<double>();
    // A layout written before the family's feature decision was made per edge at the threshold,
    // with no curve dropped: a band of 0 and no length rule decide the same.
    const bool decided = fam.contains("sharp_band_deg");
    f.options.features.sharp_band_deg = decided ? fam.at("sharp_band_deg").get<double>() : 0.0;
    f.options.features.dangling_min_length = decided ? fam.at("dangling_min_length").get<double>() : 0.0;
    if (decided) f.options.features.match_distance = fam.at("match_distance").get<double>();
    if (fam.contains("features")) {
      auto ref = std::make_shared<FeatureReference>();
      std::string why;
      if (!featureReferenceFromJson(fam["features"], *ref, why)) throw LayoutError(path + ": family.features: " + why);
      f.options.features.reference = ref;
    }
    f.feature_notes = fam.value("feature_notes", std::vector<std::string>());
    f.construction = fam.value("construction", std::string("templates"));
    f.construction_note = fam.value("construction_note", std::string());
    if (fam.contains("component")) {
      std::string why;
      if (!parseComponentChoice(fam.at("component").get<std::string>(), f.component, why))
        throw LayoutError(path + ": family.component: " + why);
    }
    if (fam.contains("hub_near")) {
      auto h = fam["hub_near"];
      f.options.hub_near = Vec3(h.at(0).get<double>(), h.at(1).get<double>(), h.at(2).get<double>());
    }
  } catch (const std::exception& e) {
    throw LayoutError(path + ": family: " + e.what());
  }
  auto t = parseTemplates(fam.value("templates", nlohmann::json()), path + ": family.templates");
  if (!t) throw LayoutError(t.error);
  f.options.templates = t.value;
  auto cands = candidatesFromJson(fam.value("candidates", nlohmann::json()), path);
  if (!cands) throw LayoutError(cands.error);
  f.candidates = std::move(cands.value);
  auto r = recordFromJson(fam.value("decomposition", nlohmann::json()), path);
  if (!r) throw LayoutError(r.error);
  f.record = std::move(r.value);
  // Transfer: a file without it was written before the transport and is replayed as made.
  f.transfer = fam.value("transfer", std::string("replay"));
  f.transfer_note = fam.value("transfer_note", std::string());
  f.map_strain = fam.value("map_strain", std::string("l2"));  // files written before the option: plain ARAP
  if (!knownMapStrain(f.map_strain))
    throw LayoutError(path + ": family.map_strain is \"" + f.map_strain + "\" (known: l2, l1)");
  f.loop_turn = fam.value("loop_turn", std::string("position"));  // files written before the option: world directions
  if (!knownLoopTurn(f.loop_turn))
    throw LayoutError(path + ": family.loop_turn is \"" + f.loop_turn + "\" (known: position, shape)");
  if (f.transfer != "transport" && f.transfer != "replay")
    throw LayoutError(path + ": family.transfer is \"" + f.transfer + "\" (known: transport, replay)");
  if (f.transfer == "transport") {
    if (!fam.contains("transport") || !fam["transport"].is_object())
      throw LayoutError(path + ": family.transfer is transport but there is no family.transport object");
    const auto& t = fam["transport"];
    if (t.value("version", 0) != 1)
      throw LayoutError(path + ": family.transport has version " + std::to_string(t.value("version", 0)) + " (this build reads 1)");
    auto m = meshFromJson(t.value("mesh", nlohmann::json()), path + ": family.transport.mesh");
    if (!m) throw LayoutError(m.error);
    auto ref = std::make_shared<TriMesh>(std::move(m.value));
    auto c = curvesFromJson(*ref, t.value("curves", nlohmann::json()), path + ": family.transport.curves");
    if (!c) throw LayoutError(c.error);
    c.value.record = f.record;
    auto src = prepareTransport(*ref, c.value, f.options, f.map_strain, f.loop_turn);
    if (!src) throw LayoutError(path + ": the reference kept for the transport cannot be mapped: " + src.error);
    f.reference_mesh = ref;
    f.reference_curves = std::make_shared<LayoutCurves>(std::move(c.value));
    f.transport = src.value;
  }
  return f;
}

}  // namespace isoquad
