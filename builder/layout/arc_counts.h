#pragma once
// Subdivision counts of layout arcs (design brief, decision 5). Opposite sides of a patch must
// share a count, so arcs fall into chords (classes of the "opposite side" relation, closed
// transitively over patches); one count per chord. Counts are chosen on the reference
// instance and applied unchanged to every other instance of the family.
#include "layout/quad_layout.h"

#include <optional>
#include <string>
#include <vector>

namespace isoquad {

struct Chords {
  std::vector<int> chord_of_arc;          // chord index per arc
  std::vector<std::vector<int>> arcs;     // arcs per chord, increasing
};

// The chords of the layout, numbered by their smallest arc (indices must be valid).
Chords computeChords(const QuadLayout& layout);

// How a chord's length is taken from the lengths of its arcs.
enum class ChordLength { Max, Mean };

// Per-arc counts: each chord gets max(1, round(chord length / h)).
std::vector<int> countsForEdgeLength(const QuadLayout& layout, double h,
                                     ChordLength rule = ChordLength::Max);

// Per-arc counts from an edge length h searched so that the quad count is as close as
// possible to `target_faces` (never fewer than one quad per patch).
std::vector<int> countsForFaceCount(const QuadLayout& layout, size_t target_faces,
                                    ChordLength rule = ChordLength::Max);

// Number of quads the counts produce: sum over patches of count(bottom) * count(right).
size_t quadCount(const QuadLayout& layout, const std::vector<int>& counts);

// Writes per-arc counts into the layout (counts.size() must equal the arc count).
void setCounts(QuadLayout& layout, const std::vector<int>& counts);

// The first difference between two layout graphs under the identity numbering (node, arc
// and patch counts, arc end nodes, patch sides and their directions), or nullopt if equal.
std::optional<std::string> firstGraphMismatch(const QuadLayout& reference,
                                              const QuadLayout& instance);

// Copies the reference's counts onto the instance; throws LayoutError naming `instance_name`
// and the first mismatch when the two graphs differ.
void applyReferenceCounts(const QuadLayout& reference, QuadLayout& instance,
                          const std::string& instance_name);

}  // namespace isoquad
