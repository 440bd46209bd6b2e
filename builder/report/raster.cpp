#include "report/raster.h"

#include <algorithm>
#include <cmath>
#include <limits>


namespace isoquad::report {

Camera framePoints(const std::vector<P3>& points, const ViewAngles& view, int width, int height, double margin) {
  const double az = view.azimuth_deg * M_PI / 180, el = view.elevation_deg * M_PI / 180;
  const int u = std::clamp(view.up_axis, 0, 2);
  const P3 up_world = P3::Unit(u), a1 = P3::Unit((u + 1) % 3), a2 = P3::Unit((u + 2) % 3);
  const P3 to_eye = std::cos(el) * (std::cos(az) * a1 + std::sin(az) * a2) + std::sin(el) * up_world;
  Camera c;
  c.width = width, c.height = height;
  c.forward = -to_eye.normalized();
  c.right = c.forward.cross(up_world).normalized();
  c.up = c.right.cross(c.forward);
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (const P3& p : points) {
    const double x = p.dot(c.right), y = p.dot(c.up);
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  if (points.empty()) x0 = y0 = -1, x1 = y1 = 1;
  const double dx = std::max(x1 - x0, 1e-12), dy = std::max(y1 - y0, 1e-12);
  c.scale = std::min(width * (1 - 2 * margin) / dx, height * (1 - 2 * margin) / dy);
  c.centre = c.right * (0.5 * (x0 + x1)) + c.up * (0.5 * (y0 + y1));
  return c;
}

Raster::Raster(const Camera& camera, int supersample, Rgb background)
    : camera_(camera),
      ss_(std::max(1, supersample)),
      fine_(camera.width * ss_, camera.height * ss_, background),
      depth_(size_t(fine_.width) * size_t(fine_.height), std::numeric_limits<double>::infinity()) {}

P3 Raster::project(const P3& p) const {
  const P3 d = p - camera_.centre;
  return {(0.5 * camera_.width + camera_.scale * d.dot(camera_.right)) * ss_,
          (0.5 * camera_.height - camera_.scale * d.dot(camera_.up)) * ss_, d.dot(camera_.forward)};
}

// Pixel centres inside the projected triangle (either winding), nearer than what is there.
void Raster::fill(const P3& a, const P3& b, const P3& c, Rgb colour) {
  const P3 A = project(a), B = project(b), C = project(c);
  const double area = (B.x() - A.x()) * (C.y() - A.y()) - (B.y() - A.y()) * (C.x() - A.x());
  if (!(std::abs(area) > 0)) return;
  const int x0 = std::max(0, int(std::floor(std::min({A.x(), B.x(), C.x()}))));
  const int x1 = std::min(fine_.width - 1, int(std::ceil(std::max({A.x(), B.x(), C.x()}))));
  const int y0 = std::max(0, int(std::floor(std::min({A.y(), B.y(), C.y()}))));
  const int y1 = std::min(fine_.height - 1, int(std::ceil(std::max({A.y(), B.y(), C.y()}))));
  auto edge = [](const P3& p, const P3& q, double x, double y) {
    return (q.x() - p.x()) * (y - p.y()) - (q.y() - p.y()) * (x - p.x());
  };
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const double px = x + 0.5, py = y + 0.5;
      const double wa = edge(B, C, px, py) / area, wb = edge(C, A, px, py) / area, wc = edge(A, B, px, py) / area;
      if (wa < 0 || wb < 0 || wc < 0) continue;
      const double z = wa * A.z() + wb * B.z() + wc * C.z();
      double& d = depth_[size_t(y) * size_t(fine_.width) + size_t(x)];
      if (z >= d) continue;
      d = z;
      fine_.set(x, y, colour);
    }
}

void Raster::flatTriangle(const P3& a, const P3& b, const P3& c, Rgb colour) { fill(a, b, c, colour); }

Rgb Raster::lit(const P3& n, Rgb colour) const {
  const double len = n.norm();
  const P3 light = (-0.8 * camera_.forward + 0.55 * camera_.up - 0.35 * camera_.right).normalized();
  // Ambient plus Lambert: the ambient share keeps faces seen edge-on from going black.
  const double ambient = 0.32, k = ambient + (1 - ambient) * (len > 0 ? std::abs(n.dot(light)) / len : 0);
  return {uint8_t(colour[0] * k + 0.5), uint8_t(colour[1] * k + 0.5), uint8_t(colour[2] * k + 0.5)};
}

void Raster::shadedTriangle(const P3& a, const P3& b, const P3& c, Rgb colour) {
  fill(a, b, c, lit((b - a).cross(c - a), colour));
}

void Raster::shadedQuad(const P3& a, const P3& b, const P3& c, const P3& d, Rgb colour) {
  const Rgb shade = lit((c - a).cross(d - b), colour);
  fill(a, b, c, shade);
  fill(a, c, d, shade);
}

void Raster::line(const P3& a, const P3& b, Rgb colour, double width_px, double lift) {
  const P3 A = project(a), B = project(b);
  const double half = 0.5 * width_px * ss_;
  const int x0 = std::max(0, int(std::floor(std::min(A.x(), B.x()) - half)));
  const int x1 = std::min(fine_.width - 1, int(std::ceil(std::max(A.x(), B.x()) + half)));
  const int y0 = std::max(0, int(std::floor(std::min(A.y(), B.y()) - half)));
  const int y1 = std::min(fine_.height - 1, int(std::ceil(std::max(A.y(), B.y()) + half)));
  const double dx = B.x() - A.x(), dy = B.y() - A.y(), len2 = dx * dx + dy * dy;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const double px = x + 0.5 - A.x(), py = y + 0.5 - A.y();
      const double t = len2 > 0 ? std::clamp((px * dx + py * dy) / len2, 0.0, 1.0) : 0.0;
      const double ex = px - t * dx, ey = py - t * dy;
      if (ex * ex + ey * ey > half * half) continue;
      const double z = A.z() + t * (B.z() - A.z()) - lift;
      if (z > depth_[size_t(y) * size_t(fine_.width) + size_t(x)]) continue;
      fine_.set(x, y, colour);
    }
}

void Raster::dot(const P3& p, Rgb colour, double radius_px, double lift) {
  const P3 P = project(p);
  const double r = radius_px * ss_;
  const double z = P.z() - lift;
  for (int y = std::max(0, int(P.y() - r - 1)); y <= std::min(fine_.height - 1, int(P.y() + r + 1)); ++y)
    for (int x = std::max(0, int(P.x() - r - 1)); x <= std::min(fine_.width - 1, int(P.x() + r + 1)); ++x) {
      const double ex = x + 0.5 - P.x(), ey = y + 0.5 - P.y();
      if (ex * ex + ey * ey > r * r || z > depth_[size_t(y) * size_t(fine_.width) + size_t(x)]) continue;
      fine_.set(x, y, colour);
    }
}

Image Raster::image() const { return downsample(fine_, ss_); }

}  // namespace isoquad::report
