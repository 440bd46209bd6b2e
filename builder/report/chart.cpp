#include "report/chart.h"

#include <algorithm>
#include <cstdio>

#include "report/text.h"

namespace isoquad::report {
namespace {

const Rgb kAxis{60, 60, 60}, kGrid{225, 225, 225}, kLabel{70, 70, 70};

// An anti-aliased segment: opacity falls off over the last pixel of its half width.
void stroke(Image& im, double x0, double y0, double x1, double y1, double width, Rgb c) {
  const double half = 0.5 * width;
  const double dx = x1 - x0, dy = y1 - y0, len2 = dx * dx + dy * dy;
  for (int y = int(std::floor(std::min(y0, y1) - half - 1)); y <= int(std::ceil(std::max(y0, y1) + half + 1)); ++y)
    for (int x = int(std::floor(std::min(x0, x1) - half - 1)); x <= int(std::ceil(std::max(x0, x1) + half + 1)); ++x) {
      const double px = x + 0.5 - x0, py = y + 0.5 - y0;
      const double t = len2 > 0 ? std::clamp((px * dx + py * dy) / len2, 0.0, 1.0) : 0.0;
      const double d = std::hypot(px - t * dx, py - t * dy);
      im.blend(x, y, c, half + 0.5 - d);
    }
}

void disc(Image& im, double cx, double cy, double r, Rgb c) {
  for (int y = int(cy - r - 1); y <= int(cy + r + 1); ++y)
    for (int x = int(cx - r - 1); x <= int(cx + r + 1); ++x)
      im.blend(x, y, c, r + 0.5 - std::hypot(x + 0.5 - cx, y + 0.5 - cy));
}

std::string tickLabel(double v) {
  char b[32];
  const double a = std::abs(v);
  if (a == 0) return "0";
  if (a >= 1e5 || a < 1e-3) {
    std::snprintf(b, sizeof b, "%.0e", v);
    std::string s = b;  // "1e-05" -> "1e-5"
    auto e = s.find('e');
    std::string mant = s.substr(0, e), exp = s.substr(e + 1);
    const bool neg = exp[0] == '-';
    exp = exp.substr(exp[0] == '-' || exp[0] == '+' ? 1 : 0);
    exp.erase(0, std::min(exp.find_first_not_of('0'), exp.size() - 1));
    return mant + "e" + (neg ? "-" : "") + exp;
  }
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

}  // namespace

std::vector<double> niceTicks(double lo, double hi, int count) {
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / std::max(1, count);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  double step = p;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) { step = m * p; break; }
  std::vector<double> t;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step) t.push_back(std::abs(v) < 1e-12 * step ? 0 : v);
  return t;
}

std::vector<double> histogram(const std::vector<double>& values, double lo, double hi, int bins) {
  std::vector<double> h(size_t(std::max(1, bins)), 0.0);
  for (double v : values) {
    if (std::isnan(v)) continue;
    const double f = hi > lo ? (v - lo) / (hi - lo) : 0.0;
    h[size_t(std::clamp(int(std::floor(f * bins)), 0, bins - 1))] += 1;
  }
  return h;
}

Image drawChart(const Chart& c) {
  Image im(c.width, c.height);
  // The y range from the data unless given.
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& s : c.series)
    for (double v : s.y)
      if (std::isfinite(v) && (!c.log_y || v > 0)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!std::isfinite(lo)) lo = c.log_y ? 1 : 0, hi = 1;
  std::vector<double> ticks;
  double y0, y1;
  if (c.log_y) {
    y0 = std::isnan(c.y_min) ? std::floor(std::log10(lo)) : std::log10(c.y_min);
    y1 = std::isnan(c.y_max) ? std::ceil(std::log10(hi)) : std::log10(c.y_max);
    if (!(y1 > y0)) y1 = y0 + 1;
    const int every = int(std::ceil((y1 - y0) / 6));
    for (double e = std::ceil(y0); e <= y1 + 1e-9; e += every) ticks.push_back(std::pow(10.0, e));
  } else {
    y0 = std::isnan(c.y_min) ? std::min(0.0, lo) : c.y_min;
    y1 = std::isnan(c.y_max) ? hi : c.y_max;
    if (!(y1 > y0)) y1 = y0 + 1;
    ticks = niceTicks(y0, y1, 5);
    if (std::isnan(c.y_max) && ticks.size() > 1 && ticks.back() < hi) ticks.push_back(ticks.back() + (ticks[1] - ticks[0]));
    if (std::isnan(c.y_max)) y1 = std::max(y1, ticks.back());
  }
  int label_w = 0;
  for (double t : ticks) label_w = std::max(label_w, textWidth(tickLabel(t)));
  const int L = label_w + 14, R = c.width - 14, T = 10, B = c.height - textHeight() - 12;
  const double xspan = c.x_max > c.x_min ? c.x_max - c.x_min : 1;
  auto X = [&](double x) { return L + (x - c.x_min) / xspan * (R - L); };
  auto Y = [&](double y) {
    const double f = c.log_y ? std::log10(std::max(y, 1e-300)) : y;
    return B - (f - y0) / (y1 - y0) * (B - T);
  };
  for (double t : ticks) {
    const int y = int(std::lround(Y(t)));
    im.fillRect(L, y, R, y + 1, kGrid);
    drawText(im, L - 6, y - textHeight() / 2, tickLabel(t), kLabel, 2, Align::Right);
  }
  std::vector<double> xt = niceTicks(c.x_min, c.x_max, 6);
  if (c.integer_x) {
    const double step = xt.size() > 1 ? std::max(1.0, std::round(xt[1] - xt[0])) : 1.0;
    xt.clear();
    for (double v = std::ceil(c.x_min / step) * step; v <= c.x_max + 1e-9; v += step) xt.push_back(v);
  }
  for (double t : xt) {
    const int x = int(std::lround(X(t)));
    im.fillRect(x, B, x + 1, B + 5, kAxis);
    drawText(im, x, B + 8, tickLabel(t), kLabel, 2, Align::Centre);
  }
  const double base = c.log_y ? std::pow(10.0, y0) : std::clamp(0.0, y0, y1);
  for (const auto& s : c.series) {
    auto colour = [&](size_t i) { return i < s.colours.size() ? s.colours[i] : s.colour; };
    auto usable = [&](size_t i) { return i < s.x.size() && std::isfinite(s.y[i]) && (!c.log_y || s.y[i] > 0); };
    if (s.kind == Series::Kind::Bars) {
      for (size_t i = 0; i < s.y.size(); ++i) {
        if (!usable(i)) continue;
        double xa = X(s.x[i] - 0.5 * s.bar_width), xb = X(s.x[i] + 0.5 * s.bar_width);
        if (xb - xa >= 4) xa += 1, xb -= 1;  // a pixel of air between wide bars
        const double ya = Y(std::clamp(s.y[i], c.log_y ? std::pow(10.0, y0) : y0, c.log_y ? std::pow(10.0, y1) : y1));
        const double yb = Y(base);
        im.fillRect(int(std::lround(xa)), int(std::lround(std::min(ya, yb))), std::max(int(std::lround(xb)), int(std::lround(xa)) + 1),
                    int(std::lround(std::max(ya, yb))), colour(i));
      }
    } else if (s.kind == Series::Kind::Line) {
      for (size_t i = 1; i < s.y.size(); ++i)
        if (usable(i - 1) && usable(i)) stroke(im, X(s.x[i - 1]), Y(s.y[i - 1]), X(s.x[i]), Y(s.y[i]), 2.2, s.colour);
    } else {
      for (size_t i = 0; i < s.y.size(); ++i)
        if (usable(i)) disc(im, X(s.x[i]), Y(s.y[i]), 3.2, colour(i));
    }
  }
  for (double r : c.y_lines)
    for (int x = L; x < R; x += 8) im.fillRect(x, int(std::lround(Y(r))), x + 4, int(std::lround(Y(r))) + 2, {200, 40, 40});
  im.fillRect(L, T, L + 1, B + 1, kAxis);
  im.fillRect(L, B, R, B + 1, kAxis);
  return im;
}

}  // namespace isoquad::report
