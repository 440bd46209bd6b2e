#include "report/colour_map.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace isoquad::report {
namespace {

struct Stop {
  double t;
  Rgb c;
};

// Viridis (matplotlib's default map) at equal spacing.
const Stop kViridis[] = {{0.0 / 9, {68, 1, 84}},    {1.0 / 9, {72, 40, 120}},   {2.0 / 9, {62, 74, 137}},
                         {3.0 / 9, {49, 104, 142}}, {4.0 / 9, {38, 130, 142}},  {5.0 / 9, {31, 158, 137}},
                         {6.0 / 9, {53, 183, 121}}, {7.0 / 9, {109, 205, 89}},  {8.0 / 9, {180, 222, 44}},
                         {9.0 / 9, {253, 231, 37}}};
// Quality: the good end pale so the few bad elements stand out in saturated orange and red.
// The stops sit where the scaled Jacobian changes meaning: under 0.3 a corner is sharper than
// 17 degrees, above 0.9 the quad is within 25 degrees of square.
const Stop kQuality[] = {{0.0, {110, 0, 25}},    {0.3, {215, 40, 35}},   {0.55, {245, 135, 55}},
                         {0.75, {253, 220, 130}}, {0.9, {232, 238, 222}}, {1.0, {214, 226, 240}}};

template <size_t N>
Rgb interpolate(const Stop (&stops)[N], double t) {
  t = std::clamp(t, 0.0, 1.0);
  size_t i = 0;
  while (i + 2 < N && t > stops[i + 1].t) ++i;
  const double f = (t - stops[i].t) / (stops[i + 1].t - stops[i].t);
  Rgb c;
  for (int k = 0; k < 3; ++k) c[k] = uint8_t(std::lround(stops[i].c[k] + f * (stops[i + 1].c[k] - stops[i].c[k])));
  return c;
}

}  // namespace

Rgb colourAt(ColourMap map, double t) {
  if (std::isnan(t)) return {150, 150, 150};
  return map == ColourMap::Viridis ? interpolate(kViridis, t) : interpolate(kQuality, t);
}

std::string cssColour(Rgb c) {
  char b[8];
  std::snprintf(b, sizeof b, "#%02x%02x%02x", c[0], c[1], c[2]);
  return b;
}

std::string cssGradient(ColourMap map, int stops) {
  std::string s = "linear-gradient(to right";
  for (int i = 0; i < stops; ++i) {
    const double t = double(i) / double(std::max(1, stops - 1));
    char at[16];
    std::snprintf(at, sizeof at, " %.4g%%", 100 * t);
    s += ", " + cssColour(colourAt(map, t)) + at;
  }
  return s + ")";
}

}  // namespace isoquad::report
