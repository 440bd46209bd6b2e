#pragma once
// Integral curves across faces: of the gradient of a piecewise-linear function (constant per
// face) or of any per-face tangent vector field. The curve crosses faces exactly (each step
// ends on an edge or vertex) and follows an edge when both neighbouring faces push into it.
#include <cmath>
#include <vector>

#include "mesh/tri_mesh.h"
#include "surface/result.h"
#include "surface/surface_point.h"

namespace isoquad {

struct TraceOptions {
  int max_steps = 1000000;       // guard against cycling in a rotational field
  bool stop_at_boundary = true;  // stop on reaching the mesh boundary (the start point may lie on it)
  double target = NAN;           // gradient tracing only: stop where the function reaches this value
  bool descend = false;          // gradient tracing only: follow -grad f instead of grad f
};

enum class TraceStop { Boundary, Target, Critical, StepLimit };

struct Trace {
  SurfaceCurve curve;  // starts at the start point; consecutive points share a face
  TraceStop stop = TraceStop::Critical;
};

// Returns the gradient of the piecewise-linear function f in each face (zero for degenerate faces).
std::vector<Vec3> face_gradients(const TriMesh& mesh, const std::vector<double>& f);
// Returns the steepest ascent (or descent) curve of f from `start`.
Result<Trace> trace_gradient(const TriMesh& mesh, const std::vector<double>& f, const SurfacePoint& start,
                             const TraceOptions& options = {});
// Returns the integral curve of the per-face field (projected onto each face's plane) from `start`.
Result<Trace> trace_field(const TriMesh& mesh, const std::vector<Vec3>& field, const SurfacePoint& start,
                          const TraceOptions& options = {});

}  // namespace isoquad
