#pragma once
// Plain charts for the report: bars, lines and dots on linear or logarithmic axes, with grid
// lines and tick values drawn in the picture (text.h); titles and axis names are the HTML's.
#include <cmath>
#include <string>
#include <vector>

#include "report/image.h"

namespace isoquad::report {

struct Series {
  enum class Kind { Bars, Line, Dots };
  Kind kind = Kind::Bars;
  std::vector<double> x, y;  // bars: x is the bar centre; NaN values are left out
  Rgb colour{70, 110, 170};
  double bar_width = 1;      // bars, in x units
  std::vector<Rgb> colours;  // bars or dots: one colour per value (overrides `colour`)
};

struct Chart {
  int width = 560, height = 280;
  double x_min = 0, x_max = 1;
  double y_min = NAN, y_max = NAN;  // NaN: from the data (0 at the bottom on a linear axis)
  bool log_y = false;               // values <= 0 are left out
  bool integer_x = false;           // ticks on whole numbers only (mode or instance numbers)
  std::vector<Series> series;       // drawn in order
  std::vector<double> y_lines;      // dashed horizontal reference lines (e.g. a target)
};

// Returns the chart drawn (white background, grey grid, dark axes, tick values).
Image drawChart(const Chart& chart);

// Returns the counts of `values` in `bins` equal bins over [lo, hi] (values outside are
// counted in the end bins; NaN left out).
std::vector<double> histogram(const std::vector<double>& values, double lo, double hi, int bins);

// Returns about `count` round tick values (1, 2 or 5 times a power of ten apart) covering
// [lo, hi].
std::vector<double> niceTicks(double lo, double hi, int count);

}  // namespace isoquad::report
