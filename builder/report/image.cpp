#include "report/image.h"

#include <algorithm>
#include <stdexcept>

#include "util/atomic_file.h"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb/stb_image_write.h>

namespace isoquad::report {

Image::Image(int w, int h, Rgb fill) : width(w), height(h), rgb(size_t(w) * size_t(h) * 3) {
  for (size_t i = 0; i < rgb.size(); i += 3) rgb[i] = fill[0], rgb[i + 1] = fill[1], rgb[i + 2] = fill[2];
}

Rgb Image::at(int x, int y) const {
  const size_t i = (size_t(y) * size_t(width) + size_t(x)) * 3;
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

void Image::set(int x, int y, Rgb c) {
  if (!inside(x, y)) return;
  const size_t i = (size_t(y) * size_t(width) + size_t(x)) * 3;
  rgb[i] = c[0], rgb[i + 1] = c[1], rgb[i + 2] = c[2];
}

void Image::blend(int x, int y, Rgb c, double alpha) {
  if (!inside(x, y) || !(alpha > 0)) return;
  alpha = std::min(alpha, 1.0);
  const size_t i = (size_t(y) * size_t(width) + size_t(x)) * 3;
  for (int k = 0; k < 3; ++k) rgb[i + k] = uint8_t(rgb[i + k] + alpha * (c[k] - rgb[i + k]) + 0.5);
}

void Image::fillRect(int x0, int y0, int x1, int y1, Rgb c) {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0), x1 = std::min(x1, width), y1 = std::min(y1, height);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) set(x, y, c);
}

Image downsample(const Image& in, int f) {
  if (f <= 1) return in;
  Image out(in.width / f, in.height / f);
  const int n = f * f;
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      int sum[3] = {0, 0, 0};
      for (int dy = 0; dy < f; ++dy)
        for (int dx = 0; dx < f; ++dx) {
          const Rgb c = in.at(x * f + dx, y * f + dy);
          for (int k = 0; k < 3; ++k) sum[k] += c[k];
        }
      out.set(x, y, {uint8_t((sum[0] + n / 2) / n), uint8_t((sum[1] + n / 2) / n), uint8_t((sum[2] + n / 2) / n)});
    }
  return out;
}

std::vector<uint8_t> encodePng(const Image& image) {
  if (image.width <= 0 || image.height <= 0) throw std::invalid_argument("encodePng: empty image");
  std::vector<uint8_t> bytes;
  auto append = [](void* context, void* data, int size) {
    auto* out = static_cast<std::vector<uint8_t>*>(context);
    out->insert(out->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
  };
  if (!stbi_write_png_to_func(append, &bytes, image.width, image.height, 3, image.rgb.data(), image.width * 3))
    throw std::runtime_error("encodePng: stb_image_write failed");
  return bytes;
}

void writePng(const Image& image, const std::string& path) {
  const std::vector<uint8_t> bytes = encodePng(image);
  writeFileAtomically(path, bytes.data(), bytes.size());
}

}  // namespace isoquad::report
