#pragma once
// An isotopological quad mesh as the ROM sees it: flat arrays, vertex order meaningful.
// Vertex i of every instance of a family is the analogous point; quads index vertices.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace isoquad {

struct QuadMesh {
  std::vector<std::array<double, 3>> positions;
  std::vector<std::array<uint32_t, 4>> quads;      // counter-clockwise seen from outside
  std::vector<std::array<uint32_t, 3>> triangles;  // non-quad leftovers (normally none)
  std::vector<uint32_t> quad_patch;                // layout patch per quad (may be empty)
};

}  // namespace isoquad
