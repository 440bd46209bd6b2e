#include "design/design_csv.h"

#include <cstdio>
#include <stdexcept>

#include "util/parameter_header.h"

namespace isoquad::design {

Point scaleToRanges(const Point& unit_point, const std::vector<Parameter>& params) {
  if (unit_point.size() != params.size())
    throw std::invalid_argument("design point and parameter spec differ in dimension");
  Point p(params.size());
  for (size_t a = 0; a < params.size(); ++a)
    p[a] = params[a].min + unit_point[a] * (params[a].max - params[a].min);
  return p;
}

void writeDesignCsv(std::ostream& out, const Design& design, const std::vector<Parameter>& params) {
  for (size_t a = 0; a < params.size(); ++a) out << (a ? "," : "") << parameterHeader(params[a].name, params[a].unit);
  out << "\n";
  char buf[64];
  for (const auto& u : design) {
    Point p = scaleToRanges(u, params);
    for (size_t a = 0; a < p.size(); ++a) {
      std::snprintf(buf, sizeof buf, "%.8g", p[a]);
      out << (a ? "," : "") << buf;
    }
    out << "\n";
  }
}

}  // namespace isoquad::design
