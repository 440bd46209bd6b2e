#include "families.h"

#include <cmath>

namespace isoquad::test {

std::vector<uint32_t> Tube::quads() const {
  std::vector<uint32_t> q;
  for (size_t l = 0; l + 1 < rows; ++l)
    for (size_t j = 0; j < around; ++j) {
      uint32_t a = (uint32_t)(l * around + j), b = (uint32_t)(l * around + (j + 1) % around);
      q.insert(q.end(), {a, b, b + (uint32_t)around, a + (uint32_t)around});
    }
  return q;
}

namespace {
std::vector<double> tube(const Tube& t, double radius, double height, double twist) {
  std::vector<double> p;
  for (size_t l = 0; l < t.rows; ++l) {
    double u = (double)l / (double)(t.rows - 1);
    for (size_t j = 0; j < t.around; ++j) {
      double a = 2 * M_PI * (double)j / (double)t.around + twist * u;
      p.insert(p.end(), {radius * std::cos(a), radius * std::sin(a), height * u});
    }
  }
  return p;
}
}  // namespace

std::vector<double> cylinder(const Tube& t, double radius, double height) {
  return tube(t, radius, height, 0);
}

std::vector<double> twisted(const Tube& t, double radius, double twist) {
  return tube(t, radius, 2, twist);
}

std::vector<ParamDef> cylinderParams() {
  return {{"radius", "mm", 1, 2, 1.5, 0}, {"height", "mm", 1, 3, 2, 0}};
}

std::vector<ParamDef> twistParams() {
  return {{"radius", "mm", 1, 2, 1.5, 0}, {"twist", "rad", 0, 1.5, 0.5, 0}};
}

std::vector<std::vector<double>> gridPoints(const std::vector<ParamDef>& params, size_t per_dim) {
  std::vector<std::vector<double>> out(1);
  for (const auto& d : params) {
    std::vector<std::vector<double>> next;
    for (const auto& p : out)
      for (size_t i = 0; i < per_dim; ++i) {
        auto q = p;
        q.push_back(d.min + (d.max - d.min) * (double)i / (double)(per_dim - 1));
        next.push_back(q);
      }
    out = next;
  }
  return out;
}

RomParts cylinderRom(const FitOptions& o, const Tube& t) {
  auto params = cylinderParams();
  RomParts p = fitRom(params, t.quads(), t.vertexCount(), gridPoints(params, 3),
                      [&](const std::vector<double>& v) { return cylinder(t, v[0], v[1]); }, o);
  p.family = "cylinder";
  return p;
}

RomParts twistRom(const FitOptions& o, const Tube& t, size_t per_dim) {
  auto params = twistParams();
  RomParts p = fitRom(params, t.quads(), t.vertexCount(), gridPoints(params, per_dim),
                      [&](const std::vector<double>& v) { return twisted(t, v[0], v[1]); }, o);
  p.family = "twisted cylinder";
  return p;
}

}  // namespace isoquad::test
