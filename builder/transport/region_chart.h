#pragma once
// Internal to the transport: one feature region cut into a disk along paths that join its
// loops, and that disk mapped onto the unit circle (MVC, design decision 2) with a boundary
// parameter tau in [0, 1) that the reference fixes and the instance reproduces.
#include <array>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "surface/point_location.h"
#include "transport/region_set.h"

namespace isoquad::transport {

// A cut path from original vertex `start` on loop `from` to original vertex `end` on loop
// `to`, as a curve on the region's patch mesh: the exact geodesic between them, or (where that
// touches a loop or another path) the shortest edge path through the region's interior.
struct CutPath {
  int from = -1, to = -1;
  int start = -1, end = -1;
  SurfaceCurve curve;
};

// Returns the ends of region r's cut paths on the reference: loops joined into a tree, each
// new loop at the ends of the shortest edge path from the loops already joined; error when there
// is none. (Each path's curve is that edge path.)
Result<std::vector<CutPath>> referenceCutEnds(const RegionSet& s, int region);

// Where a boundary vertex of the disk lies: on a cut path (a side of it) or on a loop.
struct BoundaryPlace {
  int path = -1;    // cut path index, or -1
  int dir = 0;      // +1 when the disk's counter-clockwise boundary runs from the path's start to its end here
  double f = 0;     // fraction of the path's length from its start
  int loop = -1;    // loop id when the vertex lies on a loop (also at a path's ends)
  double s = 0;     // arc length along that loop
  double length = 0;  // that loop's length
};

struct RegionChart {
  std::unique_ptr<TriMesh> disk;       // the region cut open along its paths (held apart: the locator points at it)
  std::vector<SurfacePoint> vertex_original;  // disk vertex -> point of the original mesh
  std::vector<int> face_original;      // disk face -> original face (a cut through faces splits them)
  std::vector<std::array<std::array<double, 3>, 3>> corner_bary;  // per disk face, its corners in the original face's barycentrics
  std::vector<int> boundary;           // disk boundary vertices, counter-clockwise with the faces
  std::vector<BoundaryPlace> place;    // per boundary vertex
  std::vector<double> tau;             // per boundary vertex
  std::vector<Eigen::Vector2d> uv;     // per disk vertex
  std::vector<int> flipped;            // disk faces whose image is not positively oriented
  std::unique_ptr<UvLocator> locator;
  std::vector<std::vector<int>> disk_faces;  // original face -> the disk faces it was split into (none outside the region)
};

// Returns region r of `mesh` cut into a disk between the given ends (start, end per path, in
// order) with its boundary places: along the geodesics when they run through the interior and
// open the region into one disk, else along shortest edge paths; error when neither does.
Result<RegionChart> chartBetween(const TriMesh& mesh, const RegionSet& s, int region, const std::vector<CutPath>& ends);
// Sets tau by arc length round the boundary (the reference's choice).
void tauByLength(RegionChart& c);
// Returns tau of a point on the reference chart's boundary: on side `dir` of path `path` at
// fraction f, or (path -1) on loop `loop` at arc length s; -1 when the chart has no such place.
double tauAt(const RegionChart& ref, const BoundaryPlace& where);
// Returns the uv of a place on chart c's own boundary (NaN when it has none there).
Eigen::Vector2d uvAt(const RegionChart& c, const BoundaryPlace& where);
// Returns the disk's points along side `dir` of cut path `path` from fraction fa to fb (ends
// included): where a reference arc runs along its cut, the instance's arc runs along the cut.
std::vector<SurfacePoint> alongCut(const RegionChart& c, int path, int dir, double fa, double fb);
// Returns the boundary place of uv q when q lies on the boundary polygon (path and loop -1 otherwise).
BoundaryPlace placeAt(const RegionChart& c, const Eigen::Vector2d& q);
// Solves the MVC map with the boundary at (cos 2 pi tau, sin 2 pi tau); error when tau does not
// run once round the circle in order, or the solve fails.
Result<bool> mapToCircle(RegionChart& c);

// Returns the uv of p, a point of the original mesh in the closure of original face `face`
// (a face of the region), or NaN when the face is not the chart's.
Eigen::Vector2d chartUv(const TriMesh& mesh, const RegionChart& c, const SurfacePoint& p, int face);
// Returns the images of the straight segment p-q of original face `face` (a face of the region):
// one uv segment per disk triangle it passes through, in order from p (a cut through the face
// gives the two sides' pieces separate images; their places tell they meet).
std::vector<std::array<Eigen::Vector2d, 2>> chartSegments(const TriMesh& mesh, const RegionChart& c, const SurfacePoint& p,
                                                         const SurfacePoint& q, int face);
// Returns the point of the original mesh whose image is q; error when q is outside the disk.
Result<SurfacePoint> chartPoint(const TriMesh& mesh, const RegionChart& c, const Eigen::Vector2d& q);
// Returns q, or the nearest point of the disk's boundary polygon when q lies outside it (a
// point of the reference's boundary lies on the reference's chords, a hair off the instance's).
Eigen::Vector2d intoDisk(const RegionChart& c, const Eigen::Vector2d& q);
// Returns a point of the chart's disk as a point of the original mesh.
SurfacePoint toOriginal(const TriMesh& mesh, const RegionChart& c, const SurfacePoint& p);

}  // namespace isoquad::transport
