#pragma once
// The layout schemes a template names, as enums parsed once (templates/*.json, family
// configs, layout.json) and written back as the same strings, so older files still load.
// Every enum has one name table (schemes.cpp); nothing else compares scheme strings.
#include <optional>
#include <string>

namespace isoquad {

// How a pant region is laid out (templates.h PantTemplate).
enum class PantScheme { HubRing, FourCuboid, CornerGrid, Count };
// How a genus-0 region with n >= 4 loops is laid out (templates.h LoopsTemplate).
enum class LoopsScheme { Sectors, Pants, Count };
// How a pant's hub loop is chosen; the rules are tried in the template's order.
enum class HubRule { Config, Sharp, Shortest, Longest, Count };
// Where a smooth hub's junction square lies (FourCuboidOptions::hub_square).
enum class HubSquare { Auto, Curvature, Level, Count };
// How the four-cuboid's edges are traced (FourCuboidOptions::construction).
enum class CuboidConstruction { HarmonicLines, PaperMaps, Count };

// The recorded name of each value ("four-cuboid", "sectors", "shortest", ...).
const char* schemeName(PantScheme s);
const char* schemeName(LoopsScheme s);
const char* schemeName(HubRule s);
const char* schemeName(HubSquare s);
const char* schemeName(CuboidConstruction s);

// Returns the value named `name`, or none; `known` lists the names ("a, b, c") for a message.
template <class E>
std::optional<E> parseScheme(const std::string& name) {
  for (int i = 0; i < int(E::Count); ++i)
    if (name == schemeName(E(i))) return E(i);
  return std::nullopt;
}
template <class E>
std::string knownSchemes() {
  std::string s;
  for (int i = 0; i < int(E::Count); ++i) s += (i ? ", " : "") + std::string(schemeName(E(i)));
  return s;
}

}  // namespace isoquad
