#include "design/design_metrics.h"

#include <cmath>
#include <limits>

namespace isoquad::design {

double minPairwiseDistance(const Design& design) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < design.size(); ++i)
    for (size_t j = i + 1; j < design.size(); ++j) {
      double s = 0;
      for (size_t a = 0; a < design[i].size(); ++a) {
        double t = design[i][a] - design[j][a];
        s += t * t;
      }
      best = std::min(best, s);
    }
  return std::sqrt(best);
}

}  // namespace isoquad::design
