#pragma once
// An 8-bit RGB picture in memory and its PNG file. The report's pictures are drawn into an
// Image (raster.h, chart.h) and written with stb_image_write: no display, no Python, and the
// same pixels on every machine, so tests can assert on them.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace isoquad::report {

using Rgb = std::array<uint8_t, 3>;

struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // row-major, top row first, 3 bytes per pixel

  Image() = default;
  Image(int w, int h, Rgb fill = {255, 255, 255});
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  Rgb at(int x, int y) const;
  void set(int x, int y, Rgb c);
  // Mixes `c` over the pixel with opacity `alpha` in [0, 1]; outside pixels are ignored.
  void blend(int x, int y, Rgb c, double alpha);
  // Fills the pixels of [x0, x1) x [y0, y1), clipped to the picture.
  void fillRect(int x0, int y0, int x1, int y1, Rgb c);
};

// Returns `image` shrunk by the integer `factor`, each pixel the mean of a factor x factor
// block (the supersampling that smooths the rasteriser's edges).
Image downsample(const Image& image, int factor);

// Returns the PNG encoding of `image`.
std::vector<uint8_t> encodePng(const Image& image);
// Writes `image` as a PNG file (complete or absent, util/atomic_file.h); throws
// std::runtime_error naming `path` when it cannot be written.
void writePng(const Image& image, const std::string& path);

}  // namespace isoquad::report
