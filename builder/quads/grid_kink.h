#pragma once
// Grid-line kinks of a quad mesh: how sharply its grid lines turn inside the surface.
//
// At an interior vertex with exactly four quads, the edges to its four neighbours n0..n3 (in
// cyclic order) form two grid lines, n0-v-n2 and n1-v-n3. A line's turning angle is the angle
// between (v - n0) and (n2 - v) after both are projected into the tangent plane at v (normal =
// the mean of its four quads' unit normals), so a line that only bends with the surface reads
// 0 and a line that turns within the surface reads its turn. Left out, because there a grid
// line is not expected to run straight:
//  - crease vertices: two of the vertex's quads have normals more than `crease_deg` apart;
//  - vertices within `irregular_radius` mean edge lengths (straight-line distance) of an
//    irregular vertex (quality.h irregularVertices, every boundary vertex of valence 2 exempt:
//    a one-quad boundary corner is an intended patch corner).
// Issue "The paper's direction field ..." sets the target on every sample family at
// p99 <= 5 deg and max <= 20 deg.
#include "quads/quad_mesh.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace isoquad {

struct GridKinkOptions {
  double crease_deg = 30.0;       // quad normals further apart than this make a crease vertex
  double irregular_radius = 1.5;  // in mean edge lengths of the quad mesh
};

struct GridKinks {
  std::vector<double> angles_deg;   // two per measured vertex (its two lines), in vertex order
  std::vector<uint32_t> vertices;   // the measured vertices
  size_t skipped_crease = 0;        // four-quad vertices left out as creases
  size_t skipped_irregular = 0;     // ... as near an irregular vertex (and not a crease)
  size_t skipped_open_fan = 0;      // four quads that do not close a fan (boundary, misoriented)
  double p50 = 0, p99 = 0, max = 0; // of angles_deg (0 when none)
  uint32_t max_vertex = 0;          // where the max is
};

// The turning angles of the grid lines at every measured vertex, with their percentiles
// (nearest rank).
GridKinks gridKinks(const QuadMesh& mesh, const GridKinkOptions& options = {});

}  // namespace isoquad
