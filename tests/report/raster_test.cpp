// The report's rasteriser on scenes whose pixels are known: coverage, depth order, lines
// hidden behind faces, framing.
#include <gtest/gtest.h>

#include "report/raster.h"

using namespace isoquad::report;

namespace {

// A camera looking down -z at the unit square [0, w] x [0, h] (one unit = one pixel).
Camera topDown(int w, int h) {
  Camera c;
  c.width = w, c.height = h;
  c.right = {1, 0, 0}, c.up = {0, 1, 0}, c.forward = {0, 0, -1};
  c.centre = {0.5 * w, 0.5 * h, 0};
  c.scale = 1;
  return c;
}

size_t countColour(const Image& im, Rgb c) {
  size_t n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) n += im.at(x, y) == c;
  return n;
}

}  // namespace

TEST(Raster, TriangleCoversItsArea) {
  // Right triangle with legs of 40 pixels: 800 pixels of area; at 1x supersampling the pixel
  // centres inside number 800 within the pixels its two legs and hypotenuse cut.
  Raster r(topDown(64, 64), 1);
  const Rgb red{255, 0, 0};
  r.flatTriangle({10, 10, 0}, {50, 10, 0}, {10, 50, 0}, red);
  const Image im = r.image();
  const size_t n = countColour(im, red);
  EXPECT_NEAR(double(n), 800.0, 45.0);
  // Inside and outside points (image y grows downwards: world y = 10 is image row 54).
  EXPECT_EQ(im.at(15, 64 - 15), red);
  EXPECT_EQ(im.at(45, 64 - 45), (Rgb{255, 255, 255}));  // beyond the hypotenuse
  EXPECT_EQ(im.at(5, 64 - 5), (Rgb{255, 255, 255}));
}

TEST(Raster, NearerTriangleWinsWhateverTheOrder) {
  const Rgb near{0, 0, 255}, far{0, 255, 0};
  for (int order = 0; order < 2; ++order) {
    Raster r(topDown(32, 32), 2);
    // forward is -z: larger z is nearer the viewer.
    auto drawNear = [&] { r.flatTriangle({0, 0, 1}, {32, 0, 1}, {0, 32, 1}, near); };
    auto drawFar = [&] { r.flatTriangle({0, 0, -1}, {32, 0, -1}, {0, 32, -1}, far); };
    if (order == 0) drawNear(), drawFar();
    else drawFar(), drawNear();
    const Image im = r.image();
    EXPECT_EQ(im.at(5, 26), near) << "order " << order;
    EXPECT_EQ(countColour(im, far), 0u) << "order " << order;
  }
}

TEST(Raster, LinesHideBehindFacesAndShowOnThem) {
  Raster r(topDown(40, 40), 1);
  r.flatTriangle({0, 0, 0}, {40, 0, 0}, {0, 40, 0}, {200, 200, 200});
  const Rgb on{255, 0, 0}, behind{0, 0, 255};
  r.line({2, 5, 0}, {20, 5, 0}, on, 1.0, 0.01);        // on the face: drawn (lifted)
  r.line({2, 12, -5}, {20, 12, -5}, behind, 1.0, 0.01);  // under the face: hidden
  const Image im = r.image();
  EXPECT_GE(countColour(im, on), 15u);
  EXPECT_EQ(countColour(im, behind), 0u);
}

TEST(Raster, ShadingFollowsTheLight) {
  // A face turned to the light is brighter than one seen edge-on.
  Raster r(topDown(40, 20), 1);
  r.shadedTriangle({0, 0, 0}, {20, 0, 0}, {0, 20, 0}, {200, 200, 200});        // faces the viewer
  r.shadedTriangle({20, 0, 0}, {40, 0, 0}, {20, 20, 40}, {200, 200, 200});     // steep
  const Image im = r.image();
  EXPECT_GT(im.at(3, 17)[0], im.at(23, 17)[0]);
}

TEST(Raster, FramingShowsEveryPoint) {
  std::vector<P3> box;
  for (int i = 0; i < 8; ++i) box.push_back({i & 1 ? 100.0 : 0.0, i & 2 ? 20.0 : 0.0, i & 4 ? 50.0 : 0.0});
  const Camera c = framePoints(box, ViewAngles{}, 300, 200, 0.05);
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (const P3& p : box) {
    const P3 d = p - c.centre;
    const double x = 150 + c.scale * d.dot(c.right), y = 100 - c.scale * d.dot(c.up);
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  EXPECT_GE(x0, 15 - 1e-9);
  EXPECT_LE(x1, 285 + 1e-9);
  EXPECT_GE(y0, 10 - 1e-9);
  EXPECT_LE(y1, 190 + 1e-9);
  // One direction is filled up to the margin.
  EXPECT_TRUE(std::abs(x1 - x0 - 270) < 1e-6 || std::abs(y1 - y0 - 180) < 1e-6);
  // The up axis (z) points up on screen.
  EXPECT_GT(c.up.z(), 0.5);
}
