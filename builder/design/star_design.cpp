#include "design/star_design.h"

#include <stdexcept>

namespace isoquad::design {

const std::vector<double>& starLevels() {
  static const std::vector<double> levels{0.0, 0.25, 0.75, 1.0};
  return levels;
}

Design starDesign(int dims) {
  if (dims < 1) throw std::invalid_argument("star design needs at least one parameter");
  Design d;
  d.push_back(Point(dims, 0.5));
  for (int axis = 0; axis < dims; ++axis)
    for (double level : starLevels()) {
      Point p(dims, 0.5);
      p[axis] = level;
      d.push_back(p);
    }
  return d;
}

}  // namespace isoquad::design
