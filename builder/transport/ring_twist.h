#pragma once
// Internal to the transport (--loop-turn shape): a disk region bounded by one loop without
// corners can turn freely at every depth, not only at its rim (a section of a cup that twists
// about its axis turns by more near the apex than near the rim). The disk maps share one domain,
// the unit circle; its rings |uv| = r, spaced to enclose equal parts of the reference region's
// area, are the region's sections. Per ring, the instance's section (through the relaxed map) is
// matched to the reference's by shape where its shape tells a turn (alignShift, loop_map.h: an
// elliptic or lobed section), point by point (curveCorrespondence: a squeezed section's points
// turn by angles that vary round it), else it is left as the map has it, or (inside a ring that
// told) turned as that ring. The instance chart then takes every point round to where its ring's
// correspondence says, blended linearly between rings and the identity at the rim (the loop's own
// rotation holds there): each ring's map is monotone round it, so the disk map stays a bijection;
// a piecewise-linear one that would still flip a triangle is not applied.
//
// Rings are not sections of an arbitrary region: on a disk whose chart rings do not follow its
// shape (a flat face with an irregular outline) the shapes seldom tell a turn, and nothing turns.
#include <vector>

#include "transport/region_chart.h"

namespace isoquad::transport {

struct RingTwistReport {
  std::vector<double> turn;  // per ring (enclosing j / (turn.size() - 1) of the area), its mean turn (radians)
  double max_turn = 0;    // the largest turn applied (turns, absolute)
  bool applied = false;   // false when no ring's shape told a turn, or the turn would flip a triangle
};

// Turns inst's uv ring by ring against `ref` (its paired reference chart, the same region) and
// rebuilds its locator when anything turned.
RingTwistReport twistRings(const RegionChart& ref, RegionChart& inst);

}  // namespace isoquad::transport
