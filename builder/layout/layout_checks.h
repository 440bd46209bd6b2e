#pragma once
// Validity checks of a quad layout, each problem a sentence naming the element at fault.
//
// Discrete Gauss-Bonnet for a quad layout (the paper's eq. (3), extended to boundaries).
// With V nodes, E arcs, F patches, E_b boundary arcs: every patch has four sides, so
// 4F = 2E - E_b, and the sum of valences is 2E. Each boundary loop has as many nodes as arcs,
// so the boundary nodes number E_b (when every boundary node has exactly two boundary arcs).
// Then chi = V - E + F = sum_interior (1 - v/4) + sum_boundary (3 - v)/4.
// A boundary node of valence 3 (a T on the boundary) is regular and counts 0, a boundary
// corner of valence 2 counts +1/4, an interior valence-4 node 0. Examples: a disk made of one
// quad has four boundary corners, 4 * 1/4 = 1 = chi(disk); a cylinder made of four patches
// has eight valence-3 boundary nodes, sum 0 = chi(cylinder); a cube, eight valence-3 interior
// nodes, 8 * 1/4 = 2 = chi(sphere).
// Once the other checks pass (sides chain, arcs used once or twice, two boundary arcs per
// boundary node) this sum equals V - E + F by construction; it tells whether the layout
// covers the surface when compared with the surface's own chi (expected_euler), computed from
// the input mesh. A layout whose patches are not disks, or that misses a handle, fails it.
#include "layout/quad_layout.h"

#include <optional>
#include <string>
#include <vector>

namespace isoquad {

struct LayoutCheckOptions {
  std::optional<int> expected_euler;  // chi of the surface the layout covers, if known
  bool require_counts = true;         // every arc count >= 1, opposite sides equal
  double endpoint_tolerance = 1e-6;   // polyline ends vs node positions, relative to bbox diag
};

// The problems found (empty when the layout is valid); stops early only on bad indices.
std::vector<std::string> checkLayout(const QuadLayout& layout,
                                     const LayoutCheckOptions& options = {});

// Throws LayoutError listing every problem checkLayout finds, prefixed by `where`.
void requireValidLayout(const QuadLayout& layout, const std::string& where,
                        const LayoutCheckOptions& options = {});

// The Gauss-Bonnet sum above from the stored valences and boundary flags, times 4 (an integer).
int gaussBonnetSumTimes4(const QuadLayout& layout);

// V - E + F of the layout graph.
int layoutEulerCharacteristic(const QuadLayout& layout);

}  // namespace isoquad
