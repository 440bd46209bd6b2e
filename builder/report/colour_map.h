#pragma once
// Colour maps of the report's pictures, and the same maps as CSS gradients for the legends
// the HTML page draws beside them.
#include <string>

#include "report/image.h"

namespace isoquad::report {

enum class ColourMap {
  Viridis,  // sequential, perceptually uniform, readable in grey: counts, magnitudes
  Quality,  // scaled Jacobian: dark red (0) - red (0.3) - orange - yellow - pale (0.9) - pale blue (1)
};

// The colour of `t` in [0, 1] (clamped; NaN gives grey).
Rgb colourAt(ColourMap map, double t);
// Returns "linear-gradient(to right, ...)" sampling the map at `stops` evenly spaced points.
std::string cssGradient(ColourMap map, int stops = 9);
// Returns "#rrggbb".
std::string cssColour(Rgb c);

}  // namespace isoquad::report
