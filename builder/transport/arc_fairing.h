#pragma once
// Transported arcs carry the kinks of the map that carried them: reference -> disk -> instance
// is piecewise linear over the triangles of both meshes, so the image of a smooth reference arc
// bends at every edge of either mesh (on a coarse instance, by up to half an edge length, enough
// to fold a quad beside a node). The arc's run through one region is faired at that scale only,
// and only where the map is not affine: each run point is compared with its reference point
// (the same disk coordinates on the reference's chart); the best affine fit of the run's points
// to their reference points is kept, and what is left (the map's deviation from it) is averaged
// along the arc by a Gaussian whose width the caller gives (the transport: twice the larger of
// the two regions' mean edge lengths).
// The points are put back on the instance's disk (nearest point within two face rings) and
// traced again straight in the disk. The ends stay where they were (the average is taken
// against the run reflected through each end); a map that is affine along the run (a rigid
// motion, a scaling, a shear) leaves the run as it is.
#include <vector>

#include <Eigen/Core>

#include "decompose/decompose.h"
#include "surface/surface_point.h"
#include "transport/region_chart.h"

namespace isoquad::transport {

// Returns `run` (points of c's disk, consecutive ones sharing a disk face) faired at width
// `sigma` (length units) against `ref`, the paired reference chart, and traced again on c's
// disk; its ends are the run's own. The run itself when a point has no reference point, when
// the faired run would cross itself, or when its trace leaves the disk.
std::vector<SurfacePoint> fairedRun(const RegionChart& c, const RegionChart& ref, const std::vector<SurfacePoint>& run, double sigma);

// Puts back the curve as transported (as_transported[a], non-empty where arc a was faired) of
// every faired arc that crosses or touches another arc anywhere but at their ends, until no
// faired arc does; returns how many were put back. Fairing moves an arc by a fraction of an
// edge length, which is enough to cross a neighbour that leaves the same node at a small angle.
size_t keepApart(const TriMesh& mesh, std::vector<CurveArc>& arcs, std::vector<SurfaceCurve>& as_transported);

}  // namespace isoquad::transport
