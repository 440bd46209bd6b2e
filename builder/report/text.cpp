#include "report/text.h"

#include <cmath>
#include <cstring>
#include <vector>

#include <stb/stb_easy_font.h>

namespace isoquad::report {

int textWidth(const std::string& text, int scale) {
  std::vector<char> s(text.begin(), text.end());
  s.push_back('\0');
  return stb_easy_font_width(s.data()) * scale;
}

int textHeight(int scale) { return 7 * scale; }

void drawText(Image& image, int x, int y, const std::string& text, Rgb colour, int scale, Align align) {
  if (align == Align::Centre) x -= textWidth(text, scale) / 2;
  else if (align == Align::Right) x -= textWidth(text, scale);
  std::vector<char> s(text.begin(), text.end());
  s.push_back('\0');
  // stb_easy_font writes 4 vertices of 16 bytes per stroke quad; ~270 bytes per character.
  std::vector<char> buffer(300 * (text.size() + 1));
  const int quads = stb_easy_font_print(0, 0, s.data(), nullptr, buffer.data(), int(buffer.size()));
  for (int q = 0; q < quads; ++q) {
    float x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    for (int v = 0; v < 4; ++v) {
      float p[2];
      std::memcpy(p, buffer.data() + 16 * (4 * q + v), sizeof p);
      x0 = std::min(x0, p[0]), x1 = std::max(x1, p[0]), y0 = std::min(y0, p[1]), y1 = std::max(y1, p[1]);
    }
    image.fillRect(x + int(std::lround(x0 * scale)), y + int(std::lround(y0 * scale)), x + int(std::lround(x1 * scale)),
                   y + int(std::lround(y1 * scale)), colour);
  }
}

}  // namespace isoquad::report
