// Charts and PNG files: bars where their values say, ticks, a PNG that decodes to the pixels.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include <stb/stb_image.h>

#include "report/chart.h"
#include "report/colour_map.h"
#include "report/text.h"

using namespace isoquad::report;

namespace {

// The height in pixels of the run of `c` in column x.
int columnRun(const Image& im, int x, Rgb c) {
  int n = 0;
  for (int y = 0; y < im.height; ++y) n += im.at(x, y) == c;
  return n;
}

int firstColumnWith(const Image& im, Rgb c, int from = 0) {
  for (int x = from; x < im.width; ++x)
    if (columnRun(im, x, c) > 0) return x;
  return -1;
}

}  // namespace

TEST(Chart, BarHeightsAreProportional) {
  Chart c;
  c.x_min = 0.5, c.x_max = 3.5, c.y_min = 0, c.y_max = 4;
  const Rgb a{200, 30, 30}, b{30, 30, 200};
  Series s;
  s.x = {1, 2, 3};
  s.y = {1, 4, 2};
  s.colours = {a, b, a};
  c.series.push_back(s);
  const Image im = drawChart(c);
  const int xa = firstColumnWith(im, a), xb = firstColumnWith(im, b);
  ASSERT_GT(xa, 0);
  ASSERT_GT(xb, xa);
  const int xa2 = firstColumnWith(im, a, xb);
  ASSERT_GT(xa2, xb);
  const int h1 = columnRun(im, xa + 3, a), h4 = columnRun(im, xb + 3, b), h2 = columnRun(im, xa2 + 3, a);
  EXPECT_NEAR(double(h4) / h1, 4.0, 0.15);
  EXPECT_NEAR(double(h2) / h1, 2.0, 0.1);
}

TEST(Chart, LogAxisAndLines) {
  Chart c;
  c.x_min = 0, c.x_max = 10, c.log_y = true;
  Series s;
  s.kind = Series::Kind::Line;
  for (int i = 0; i <= 10; ++i) s.x.push_back(i), s.y.push_back(std::pow(10.0, -i / 2.0));
  s.colour = {10, 150, 10};
  c.series.push_back(s);
  const Image im = drawChart(c);
  // The line falls from left to right: its first pixels near the left are higher up.
  auto topOfLine = [&](int x) {
    for (int y = 0; y < im.height; ++y) {
      const Rgb p = im.at(x, y);
      if (p[1] > 100 && p[0] < 80 && p[2] < 80) return y;
    }
    return -1;
  };
  const int left = topOfLine(im.width / 4), right = topOfLine(im.width * 3 / 4);
  ASSERT_GE(left, 0);
  ASSERT_GE(right, 0);
  EXPECT_LT(left, right);
}

TEST(Chart, HistogramAndTicks) {
  EXPECT_EQ(histogram({0.05, 0.15, 0.16, 0.95, 1.0, 2.0, -1.0, NAN}, 0, 1, 10),
            (std::vector<double>{2, 2, 0, 0, 0, 0, 0, 0, 0, 3}));
  const auto unit = niceTicks(0, 1, 5);
  ASSERT_EQ(unit.size(), 6u);
  for (size_t i = 0; i < unit.size(); ++i) EXPECT_NEAR(unit[i], 0.2 * double(i), 1e-12);
  const auto t = niceTicks(3, 97, 5);
  EXPECT_EQ(t.front(), 20);
  EXPECT_EQ(t.back(), 80);
}

TEST(Chart, TextLeavesInk) {
  Image im(80, 20);
  drawText(im, 2, 2, "0.25", {0, 0, 0});
  size_t ink = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) ink += im.at(x, y)[0] == 0;
  EXPECT_GT(ink, 30u);
  EXPECT_EQ(textWidth("0.25"), textWidth("9.99"));
}

TEST(Png, RoundTrip) {
  Image im(17, 9, {10, 20, 30});
  im.set(3, 4, {250, 0, 0});
  const auto path = (std::filesystem::temp_directory_path() / "isoquad_png_roundtrip.png").string();
  writePng(im, path);
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 3);
  ASSERT_NE(data, nullptr);
  EXPECT_EQ(w, 17);
  EXPECT_EQ(h, 9);
  EXPECT_EQ(std::vector<uint8_t>(data, data + w * h * 3), im.rgb);
  stbi_image_free(data);
  std::filesystem::remove(path);
  // Same pixels, same bytes.
  EXPECT_EQ(encodePng(im), encodePng(im));
}

TEST(ColourMap, EndsAndGradient) {
  EXPECT_EQ(colourAt(ColourMap::Viridis, 0), (Rgb{68, 1, 84}));
  EXPECT_EQ(colourAt(ColourMap::Viridis, 2), (Rgb{253, 231, 37}));
  EXPECT_EQ(colourAt(ColourMap::Quality, 0), (Rgb{110, 0, 25}));
  EXPECT_EQ(cssGradient(ColourMap::Viridis, 2), "linear-gradient(to right, #440154 0%, #fde725 100%)");
  EXPECT_EQ(colourAt(ColourMap::Quality, 0.3), (Rgb{215, 40, 35}));
}
