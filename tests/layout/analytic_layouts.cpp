#include "analytic_layouts.h"

#include <cmath>

namespace isoquad::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

int findOrAddNode(QuadLayout& l, const Vec3& p) {
  for (size_t n = 0; n < l.nodes.size(); ++n)
    if ((l.nodes[n].position - p).norm() < 1e-9) return static_cast<int>(n);
  LayoutNode node;
  node.position = p;
  l.nodes.push_back(node);
  return static_cast<int>(l.nodes.size()) - 1;
}

}  // namespace

AnalyticLayout layoutFromMaps(std::vector<AnalyticMap> maps, int samples) {
  AnalyticLayout out;
  QuadLayout& l = out.layout;
  // Side k runs from corner k to corner k+1 of the unit square.
  const double uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (size_t p = 0; p < maps.size(); ++p) {
    LayoutPatch patch;
    patch.id = static_cast<int>(p);
    for (int k = 0; k < 4; ++k) {
      const double* a = uv[k];
      const double* b = uv[(k + 1) % 4];
      std::vector<Vec3> poly;
      for (int s = 0; s < samples; ++s) {
        double t = double(s) / (samples - 1);
        poly.push_back(maps[p](a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])));
      }
      int from = findOrAddNode(l, poly.front()), to = findOrAddNode(l, poly.back());
      const Vec3 mid = poly[samples / 2];
      int arc = -1;
      bool forward = true;
      for (size_t e = 0; e < l.arcs.size() && arc < 0; ++e) {
        const LayoutArc& c = l.arcs[e];
        if ((c.polyline[c.polyline.size() / 2] - mid).norm() > 1e-9) continue;
        if (c.from == from && c.to == to) arc = static_cast<int>(e);
        if (c.from == to && c.to == from) arc = static_cast<int>(e), forward = false;
      }
      if (arc < 0) {
        LayoutArc c;
        c.from = from;
        c.to = to;
        poly.front() = l.nodes[from].position;
        poly.back() = l.nodes[to].position;
        c.polyline = std::move(poly);
        l.arcs.push_back(std::move(c));
        arc = static_cast<int>(l.arcs.size()) - 1;
      }
      patch.sides[k] = {arc, forward};
    }
    l.patches.push_back(patch);
  }
  annotateLayout(l);
  out.maps = std::move(maps);
  return out;
}

AnalyticLayout cubeLayout() {
  // Origin and two edge vectors per face, a x b pointing outward.
  struct Face {
    Vec3 o, a, b;
  };
  const Face faces[6] = {
      {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}}, {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
      {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}}, {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}},
      {{0, 0, 0}, {0, 0, 1}, {0, 1, 0}}, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  std::vector<AnalyticMap> maps;
  for (const Face& f : faces) maps.push_back([f](double u, double v) { return f.o + f.a * u + f.b * v; });
  return layoutFromMaps(std::move(maps));
}

AnalyticLayout sphereLayout() {
  AnalyticLayout cube = cubeLayout();
  std::vector<AnalyticMap> maps;
  for (const AnalyticMap& f : cube.maps)
    maps.push_back([f](double u, double v) {
      // Equiangular: uniform in angle along the cube's edges, so the sides come out
      // parameterized by arc length as extractQuads expects.
      auto s = [](double t) { return 0.5 + 0.5 * std::tan((t - 0.5) * kPi / 2); };
      Vec3 p = f(s(u), s(v)) - Vec3(0.5, 0.5, 0.5);
      return p / p.norm();
    });
  return layoutFromMaps(std::move(maps));
}

AnalyticLayout cylinderLayout() {
  std::vector<AnalyticMap> maps;
  for (int k = 0; k < 4; ++k)
    maps.push_back([k](double u, double v) {
      double a = (k + u) * kPi / 2;
      return Vec3(std::cos(a), std::sin(a), 2.0 * v);
    });
  return layoutFromMaps(std::move(maps));
}

AnalyticLayout torusLayout() {
  std::vector<AnalyticMap> maps;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i)
      maps.push_back([i, j](double u, double v) {
        const double R = 1.0, r = 0.35;
        double a = (i + u) * kPi, b = (j + v) * kPi;
        return Vec3((R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a),
                    r * std::sin(b));
      });
  return layoutFromMaps(std::move(maps));
}

AnalyticLayout diskLayout() {
  const double h = 0.4;  // half side of the centre square
  std::vector<AnalyticMap> maps;
  maps.push_back([h](double u, double v) { return Vec3(-h + 2 * h * u, -h + 2 * h * v, 0); });
  for (int k = 0; k < 4; ++k)
    maps.push_back([h, k](double u, double v) {
      // Bottom: the circle from -45 to +45 degrees (turned by k quarters); top: the centre
      // square's side walked the other way, so the patch stays counter-clockwise.
      const double turn = k * kPi / 2, a = turn - kPi / 4 + u * kPi / 2;
      const Vec3 circle(std::cos(a), std::sin(a), 0);
      const double c = std::cos(turn), s = std::sin(turn), y = -h + 2 * h * u;
      const Vec3 inner(c * h - s * y, s * h + c * y, 0);
      return circle * (1 - v) + inner * v;
    });
  return layoutFromMaps(std::move(maps));
}

AnalyticLayout squareLayout() {
  return layoutFromMaps({[](double u, double v) { return Vec3(u, v, 0); }});
}

}  // namespace isoquad::test
