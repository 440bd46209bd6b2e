#include "report/mesh_view.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace isoquad::report {
namespace {

P3 toP3(const std::array<double, 3>& p) { return {p[0], p[1], p[2]}; }

double meshDiagonal(const QuadMesh& m) {
  if (m.positions.empty()) return 1;
  P3 lo = toP3(m.positions[0]), hi = lo;
  for (const auto& p : m.positions) lo = lo.cwiseMin(toP3(p)), hi = hi.cwiseMax(toP3(p));
  return std::max((hi - lo).norm(), 1e-12);
}

const Rgb kSurface{205, 207, 212}, kGrey{170, 170, 170};

void shadeMesh(Raster& r, const QuadMesh& m, const std::vector<Rgb>& colours) {
  for (size_t q = 0; q < m.quads.size(); ++q) {
    const auto& f = m.quads[q];
    r.shadedQuad(toP3(m.positions[f[0]]), toP3(m.positions[f[1]]), toP3(m.positions[f[2]]), toP3(m.positions[f[3]]),
                 q < colours.size() ? colours[q] : kGrey);
  }
  for (const auto& t : m.triangles)
    r.shadedTriangle(toP3(m.positions[t[0]]), toP3(m.positions[t[1]]), toP3(m.positions[t[2]]), kGrey);
}

}  // namespace

Camera frameMesh(const QuadMesh& mesh, int width, int height, const ViewAngles& view) {
  std::vector<P3> points;
  points.reserve(mesh.positions.size());
  for (const auto& p : mesh.positions) points.push_back(toP3(p));
  return framePoints(points, view, width, height);
}

Camera frameCloseUp(const QuadMesh& mesh, size_t q, double radius, int width, int height, const ViewAngles& view) {
  const auto& f = mesh.quads.at(q);
  P3 c[4];
  for (int k = 0; k < 4; ++k) c[k] = toP3(mesh.positions[f[k]]);
  const P3 centre = 0.25 * (c[0] + c[1] + c[2] + c[3]);
  P3 normal = (c[2] - c[0]).cross(c[3] - c[1]);
  normal = normal.norm() > 0 ? P3(normal.normalized()) : P3::Unit(view.up_axis);
  // Tilted a little toward the overview's viewer, so the close-up keeps its sense of up.
  const P3 overview = -framePoints({centre}, view, width, height).forward;
  P3 to_eye = (normal + 0.35 * overview).normalized();
  if (to_eye.dot(normal) <= 0) to_eye = normal;
  Camera cam;
  cam.width = width, cam.height = height;
  cam.forward = -to_eye;
  P3 up = P3::Unit(view.up_axis);
  if (std::abs(up.dot(cam.forward)) > 0.95) up = P3::Unit((view.up_axis + 1) % 3);
  cam.right = cam.forward.cross(up).normalized();
  cam.up = cam.right.cross(cam.forward);
  cam.centre = centre;
  cam.scale = 0.5 * std::min(width, height) / radius;
  return cam;
}

std::vector<size_t> quadsNear(const QuadMesh& mesh, size_t q, double radius) {
  const auto& f = mesh.quads.at(q);
  P3 centre = P3::Zero();
  for (int k = 0; k < 4; ++k) centre += 0.25 * toP3(mesh.positions[f[k]]);
  std::vector<size_t> out;
  for (size_t i = 0; i < mesh.quads.size(); ++i)
    for (uint32_t v : mesh.quads[i])
      if ((toP3(mesh.positions[v]) - centre).norm() <= radius) {
        out.push_back(i);
        break;
      }
  return out;
}

double medianEdgeLength(const QuadMesh& mesh) {
  std::vector<double> lengths;
  for (const auto& f : mesh.quads)
    for (int k = 0; k < 4; ++k) lengths.push_back((toP3(mesh.positions[f[k]]) - toP3(mesh.positions[f[(k + 1) % 4]])).norm());
  if (lengths.empty()) return 0;
  std::nth_element(lengths.begin(), lengths.begin() + long(lengths.size() / 2), lengths.end());
  return lengths[lengths.size() / 2];
}

Image drawQuadMesh(const QuadMesh& mesh, const std::vector<Rgb>& colours, const Camera& camera, long highlight, Rgb edge) {
  Raster r(camera);
  shadeMesh(r, mesh, colours);
  // Edge width from the quads' median size on screen: lines stay a fraction of the quads, so
  // a fine mesh is not painted over by its own edges.
  const double median_px = medianEdgeLength(mesh) * camera.scale;
  if (median_px < 2) return r.image();
  const double width = std::clamp(median_px / 9, 0.3, 1.0);
  // Lifted by a small fraction of the part: enough to clear its own faces at grazing angles,
  // too little to show edges through a wall.
  const double lift = 2e-3 * meshDiagonal(mesh);
  std::unordered_set<uint64_t> drawn;  // each edge once, whichever face lists it
  auto edgeLine = [&](uint32_t a, uint32_t b) {
    if (drawn.insert(uint64_t(std::min(a, b)) << 32 | std::max(a, b)).second)
      r.line(toP3(mesh.positions[a]), toP3(mesh.positions[b]), edge, width, lift);
  };
  for (const auto& f : mesh.quads)
    for (int k = 0; k < 4; ++k) edgeLine(f[k], f[(k + 1) % 4]);
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) edgeLine(t[k], t[(k + 1) % 3]);
  if (highlight >= 0 && size_t(highlight) < mesh.quads.size()) {
    const auto& f = mesh.quads[size_t(highlight)];
    for (int k = 0; k < 4; ++k)
      r.line(toP3(mesh.positions[f[k]]), toP3(mesh.positions[f[(k + 1) % 4]]), {0, 0, 0}, std::max(2.0, 3 * width), lift);
  }
  return r.image();
}

Image drawLayout(const QuadMesh& surface, const QuadLayout& layout, const std::vector<Rgb>& colours,
                 const Camera& camera) {
  Raster r(camera);
  shadeMesh(r, surface, std::vector<Rgb>(surface.quads.size(), kSurface));
  // Arcs lie on the input triangulation, the surface drawn is its quad mesh: lift them by the
  // few tenths of a percent the two may differ.
  const double lift = 6e-3 * meshDiagonal(surface);
  for (int pass = 0; pass < 2; ++pass)
    for (size_t a = 0; a < layout.arcs.size(); ++a) {
      const auto& pl = layout.arcs[a].polyline;
      const Rgb c = pass == 0 ? Rgb{25, 25, 30} : (a < colours.size() ? colours[a] : kGrey);
      for (size_t i = 1; i < pl.size(); ++i)
        r.line({pl[i - 1][0], pl[i - 1][1], pl[i - 1][2]}, {pl[i][0], pl[i][1], pl[i][2]}, c, pass == 0 ? 6.5 : 4.0, lift);
    }
  for (const auto& n : layout.nodes) {
    const P3 p{n.position[0], n.position[1], n.position[2]};
    r.dot(p, {20, 20, 20}, n.irregular ? 5.5 : 3.5, lift);
    r.dot(p, n.irregular ? Rgb{255, 255, 255} : Rgb{20, 20, 20}, n.irregular ? 3.0 : 2.0, lift);
  }
  return r.image();
}

}  // namespace isoquad::report
