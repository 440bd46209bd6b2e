#pragma once
// A small software rasteriser for the report's pictures: an orthographic camera framed on the
// points it must show, z-buffered triangles with flat Lambert shading, and depth-tested lines
// and dots drawn over them (mesh edges, layout arcs, nodes). Rendered at `supersample` times
// the picture size and averaged down, so edges are smooth; the pixels depend only on the input.
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "report/image.h"

namespace isoquad::report {

using P3 = Eigen::Vector3d;

// An orthographic view: screen x along `right`, screen y along -`up`, depth along `forward`
// (away from the viewer); world point `centre` lands in the middle of the picture and one
// length unit spans `scale` pixels.
struct Camera {
  P3 right{1, 0, 0}, up{0, 1, 0}, forward{0, 0, -1}, centre{0, 0, 0};
  double scale = 1;
  int width = 640, height = 480;
};

// Where the viewer stands: `azimuth_deg` around the `up_axis` (0 = x, 1 = y, 2 = z) measured
// from the first other axis, `elevation_deg` above the plane normal to it. The defaults give
// the 3/4 view of a technical drawing, looking down on the part from the front right.
struct ViewAngles {
  double azimuth_deg = -55, elevation_deg = 28;
  int up_axis = 2;
};

// Returns the camera that shows every point of `points` inside a width x height picture with
// `margin` (a fraction of the picture) left free on each side.
Camera framePoints(const std::vector<P3>& points, const ViewAngles& view, int width, int height, double margin = 0.05);

class Raster {
 public:
  Raster(const Camera& camera, int supersample = 3, Rgb background = {255, 255, 255});

  // A triangle shaded by the angle between its normal and the light (which comes from above
  // left, behind the viewer; both faces lit alike), hidden where something nearer was drawn.
  void shadedTriangle(const P3& a, const P3& b, const P3& c, Rgb colour);
  // A planar-looking quad: both halves shaded with the quad's own normal (diagonals' cross).
  void shadedQuad(const P3& a, const P3& b, const P3& c, const P3& d, Rgb colour);
  // A triangle in one flat colour (no shading), z-buffered.
  void flatTriangle(const P3& a, const P3& b, const P3& c, Rgb colour);
  // A segment `width_px` picture pixels wide, drawn where it is not behind a surface; `lift` (in
  // length units) moves it toward the viewer before the depth test, so a mesh's own edges
  // are not hidden by its faces.
  void line(const P3& a, const P3& b, Rgb colour, double width_px, double lift);
  // A filled disc of `radius_px` picture pixels, depth-tested like line().
  void dot(const P3& p, Rgb colour, double radius_px, double lift);

  // The picture at its final size.
  Image image() const;
  // The supersampled picture and depth buffer (tests).
  const Image& fine() const { return fine_; }
  double depthAt(int x, int y) const { return depth_[size_t(y) * size_t(fine_.width) + size_t(x)]; }
  int supersample() const { return ss_; }

 private:
  P3 project(const P3& p) const;  // fine pixel x, y and depth
  void fill(const P3& a, const P3& b, const P3& c, Rgb colour);
  Rgb lit(const P3& normal, Rgb colour) const;
  Camera camera_;
  int ss_;
  Image fine_;
  std::vector<double> depth_;
};

}  // namespace isoquad::report
