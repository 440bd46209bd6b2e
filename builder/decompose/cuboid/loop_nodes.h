#pragma once
// Family-consistent nodes on a loop that has no feature point (an arm end, a pant leg, the
// rim of an open cylinder). The loop's frame is its length-weighted centroid and best-fit
// plane, the normal oriented by the loop's direction (right-hand rule). On the reference each
// node is recorded as a WORLD unit vector: its direction from the centroid, in the plane. On an
// instance the recorded vector is projected onto the instance's plane and the node is the loop
// point hit by the ray from the centroid in that direction (a point on a loop edge, not
// snapped to a vertex).
//
// Sound for CAD families modelled in one world frame (all our samples) and for aligned scans:
// a loop that moves and stretches keeps its nodes at the same world angles. A family whose
// instances are rotated against each other would need the directions in a frame of its own.
// The loop must be star-shaped around its centroid in its plane (the angle of the loop
// around the centroid monotone); otherwise the ray is ambiguous and the functions say so.
#include <string>
#include <vector>

#include "mesh/tri_mesh.h"
#include "surface/result.h"
#include "surface/surface_point.h"

namespace isoquad {

struct LoopFrame {
  Vec3 centroid{0, 0, 0};  // length-weighted
  Vec3 normal{0, 0, 1};    // of the best-fit plane, turning with the loop counter-clockwise
};

// Returns the frame of the closed polyline through `loop` (vertices of `mesh`, in order); error naming `name` if degenerate.
Result<LoopFrame> loopFrame(const TriMesh& mesh, const std::vector<int>& loop, const std::string& name);
// Returns the world unit direction of p seen from the frame's centroid, projected into its plane; error if p is on the axis.
Result<Vec3> loopDirection(const LoopFrame& frame, const Vec3& p, const std::string& name);
// Returns four directions in the loop's plane: the world axis most orthogonal to the normal, projected, and its turns by 90°.
std::vector<Vec3> loopAxisDirections(const LoopFrame& frame);
// Returns, per direction (projected onto this loop's plane), the loop point its ray from the
// centroid hits, in the order given; error naming `name` if the loop is not star-shaped around
// its centroid or a direction is (nearly) normal to the plane.
Result<std::vector<SurfacePoint>> loopNodesFromDirections(const TriMesh& mesh, const std::vector<int>& loop,
                                                          const std::vector<Vec3>& directions, const std::string& name);

}  // namespace isoquad
