#pragma once
// Cuboid templates as data (docs/layout.md): for each feature-region class, which scheme
// makes its arcs and with which parameters. The built-in set is templates/default.json,
// compiled in; a family config may give its own file.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "decompose/schemes.h"
#include "util/result.h"

namespace isoquad {

// Pant: one loop is the hub (chosen by hub_rule), then one of two schemes.
// "hub-ring": g is harmonic, 0 and 1 on the other two loops; the iso-curve
// g = min + ring_level (max - min) of g over the hub (the ring) joins two hub points and splits
// the pant into two annuli; the hub gets four nodes: g's max, the ring's ends, g's min.
// "four-cuboid" (pant_four_cuboid.h): the paper's 4 cuboids per pant; a smooth hub's junction
// square is the iso-curve f3 = hub_square_level (f3: 0 on the hub, 1 on the other loops), or,
// with hub_square "curvature" (and "auto" where there is such a band, decided and recorded on
// the reference), the level of f3 where the pant's negative Gaussian curvature concentrates
// (decompose/curvature_level.h), found on every instance anew.
struct PantTemplate {
  PantScheme scheme = PantScheme::FourCuboid;  // templates/default.json decides; kept equal
  std::vector<HubRule> hub_rule{HubRule::Config, HubRule::Sharp, HubRule::Shortest};  // tried in order
  double ring_level = 0.5;
  HubSquare hub_square = HubSquare::Auto;  // FourCuboidOptions::hub_square
  double hub_square_level = 0.25;
  // four-cuboid: harmonic-lines or paper-maps (FourCuboidOptions::construction).
  CuboidConstruction construction = CuboidConstruction::HarmonicLines;
  // A pant whose hub is a corner loop (pant_corner_hub.h): "corner-grid" (a grid of rectangles
  // with an O-grid round each leg) or "four-cuboid".
  PantScheme corner_hub = PantScheme::CornerGrid;
};

// Annulus ("gradient-arcs"): from each node on the loop that has nodes, the steepest descent
// of the harmonic function (1 on that loop, 0 on the other) down to the other loop.
struct AnnulusTemplate {
  std::string corners_from = "loop-with-nodes";
};

// Disk region bounded by a corner loop (loops.h; a B-Rep face of a box): "corner-patch", one
// patch whose corners are the feature-graph corners on its rim, `corners` of them (this build
// lays out 4 only); its sides are the sharp curves between them.
struct DiskTemplate {
  std::string scheme = "corner-patch";
  int corners = 4;
};

// A region loop that is a corner loop: "corner-nodes", its corners are the loop's nodes and the
// sharp curves between them its (sharp) arcs. On a pant it is a leg, never the hub (the hub rule
// chooses among the other loops), with `pant_leg_corners` corners: the four-cuboid's branch
// square has 4 and the annulus template joins them to the corners one to one.
struct CornerLoopTemplate {
  std::string scheme = "corner-nodes";
  int pant_leg_corners = 4;
};

// A genus-0 region with n >= 4 loops ("loops-n"): "sectors" (loops_sectors.h: radials from the
// inner loop, the second longest, to the outer, the longest, between the holes; each sector an
// annulus round its hole) or "pants" (pants decomposition, then every pant four-cuboid). When
// the scheme does not apply on the reference, `fallback` ("pants" or "" for none) is used.
struct LoopsTemplate {
  LoopsScheme scheme = LoopsScheme::Sectors;
  std::optional<LoopsScheme> fallback = LoopsScheme::Pants;  // none: no fallback
};

struct Templates {
  PantTemplate pant;
  LoopsTemplate loops;
  AnnulusTemplate annulus;
  DiskTemplate disk;
  CornerLoopTemplate corner_loop;
  std::string source = "built-in";
};

// Returns the templates a JSON document describes; error naming `source` and the field.
Result<Templates> parseTemplates(const nlohmann::json& doc, const std::string& source);
// Returns the built-in templates (templates/default.json).
Templates builtinTemplates();
// Returns the text of templates/default.json.
const char* builtinTemplatesJson();

}  // namespace isoquad
