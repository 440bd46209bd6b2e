#pragma once
// Short labels (tick values) drawn into a picture with stb_easy_font's built-in bitmap
// font (ASCII, 5 x 7 pixel strokes), scaled by an integer factor. Longer text belongs in the
// HTML around the picture.
#include <string>

#include "report/image.h"

namespace isoquad::report {

enum class Align { Left, Centre, Right };

// Draws `text` with its top edge at y and x at its left edge, centre or right edge.
void drawText(Image& image, int x, int y, const std::string& text, Rgb colour, int scale = 2, Align align = Align::Left);
// The text's width and height in pixels at `scale`.
int textWidth(const std::string& text, int scale = 2);
int textHeight(int scale = 2);

}  // namespace isoquad::report
