#include "layout/arc_counts.h"

#include "layout/arc_geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>

namespace isoquad {
namespace {

int findRoot(std::vector<int>& parent, int a) {
  while (parent[a] != a) a = parent[a] = parent[parent[a]];
  return a;
}

std::vector<double> chordLengths(const QuadLayout& layout, const Chords& chords,
                                 ChordLength rule) {
  std::vector<double> out(chords.arcs.size(), 0.0);
  for (size_t c = 0; c < chords.arcs.size(); ++c) {
    for (int a : chords.arcs[c]) {
      double len = polylineLength(layout.arcs[a].polyline);
      if (!std::isfinite(len))
        throw LayoutError("arc " + std::to_string(a) + ": polyline length is not finite");
      out[c] = rule == ChordLength::Max ? std::max(out[c], len) : out[c] + len;
    }
    if (rule == ChordLength::Mean) out[c] /= static_cast<double>(chords.arcs[c].size());
  }
  return out;
}

std::vector<int> countsFromLengths(const Chords& chords, const std::vector<double>& lengths,
                                   double h) {
  std::vector<int> counts(chords.chord_of_arc.size(), 1);
  for (size_t a = 0; a < counts.size(); ++a) {
    double n = std::round(lengths[chords.chord_of_arc[a]] / h);
    counts[a] = static_cast<int>(std::clamp(n, 1.0, 1e6));  // 1e6: far beyond any mesh
  }
  return counts;
}

}  // namespace

Chords computeChords(const QuadLayout& layout) {
  std::vector<int> parent(layout.arcs.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (const LayoutPatch& p : layout.patches)
    for (int k = 0; k < 2; ++k) {
      int a = findRoot(parent, p.sides[k].arc), b = findRoot(parent, p.sides[k + 2].arc);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  Chords chords;
  chords.chord_of_arc.assign(layout.arcs.size(), -1);
  std::vector<int> chord_of_root(layout.arcs.size(), -1);
  for (size_t a = 0; a < layout.arcs.size(); ++a) {
    int r = findRoot(parent, static_cast<int>(a));
    if (chord_of_root[r] < 0) {
      chord_of_root[r] = static_cast<int>(chords.arcs.size());
      chords.arcs.emplace_back();
    }
    chords.chord_of_arc[a] = chord_of_root[r];
    chords.arcs[chord_of_root[r]].push_back(static_cast<int>(a));
  }
  return chords;
}

std::vector<int> countsForEdgeLength(const QuadLayout& layout, double h, ChordLength rule) {
  if (!(h > 0) || !std::isfinite(h))
    throw LayoutError("target edge length must be a positive number, got " + std::to_string(h));
  Chords chords = computeChords(layout);
  return countsFromLengths(chords, chordLengths(layout, chords, rule), h);
}

size_t quadCount(const QuadLayout& layout, const std::vector<int>& counts) {
  size_t n = 0;
  for (const LayoutPatch& p : layout.patches)
    n += static_cast<size_t>(counts[p.sides[0].arc]) * static_cast<size_t>(counts[p.sides[1].arc]);
  return n;
}

std::vector<int> countsForFaceCount(const QuadLayout& layout, size_t target_faces,
                                    ChordLength rule) {
  Chords chords = computeChords(layout);
  std::vector<double> lengths = chordLengths(layout, chords, rule);
  double longest = 0.0;
  for (double l : lengths) longest = std::max(longest, l);
  std::vector<int> ones(layout.arcs.size(), 1);
  if (longest <= 0 || target_faces <= layout.patches.size()) return ones;
  // The quad count never grows with h: bracket the target, then bisect in log h.
  double hi = 2.0 * longest, lo = hi;
  auto faces = [&](double h) { return quadCount(layout, countsFromLengths(chords, lengths, h)); };
  for (int i = 0; i < 200 && faces(lo) < target_faces; ++i) lo *= 0.5;
  for (int i = 0; i < 100; ++i) {
    double mid = std::sqrt(lo * hi);
    (faces(mid) >= target_faces ? lo : hi) = mid;
  }
  auto gap = [&](double h) {
    size_t f = faces(h);
    return f > target_faces ? f - target_faces : target_faces - f;
  };
  return countsFromLengths(chords, lengths, gap(lo) <= gap(hi) ? lo : hi);
}

void setCounts(QuadLayout& layout, const std::vector<int>& counts) {
  if (counts.size() != layout.arcs.size())
    throw LayoutError("got " + std::to_string(counts.size()) + " arc counts for a layout of " +
                      std::to_string(layout.arcs.size()) + " arcs");
  for (size_t a = 0; a < counts.size(); ++a) layout.arcs[a].count = counts[a];
}

std::optional<std::string> firstGraphMismatch(const QuadLayout& ref, const QuadLayout& inst) {
  auto sizes = [](const char* what, size_t r, size_t i) -> std::optional<std::string> {
    if (r == i) return std::nullopt;
    return std::string(what) + ": reference has " + std::to_string(r) + ", instance has " +
           std::to_string(i);
  };
  if (auto m = sizes("nodes", ref.nodes.size(), inst.nodes.size())) return m;
  if (auto m = sizes("arcs", ref.arcs.size(), inst.arcs.size())) return m;
  if (auto m = sizes("patches", ref.patches.size(), inst.patches.size())) return m;
  for (size_t a = 0; a < ref.arcs.size(); ++a) {
    const LayoutArc &r = ref.arcs[a], &i = inst.arcs[a];
    if (r.from != i.from || r.to != i.to)
      return "arc " + std::to_string(a) + ": reference joins nodes " + std::to_string(r.from) +
             " -> " + std::to_string(r.to) + ", instance joins " + std::to_string(i.from) +
             " -> " + std::to_string(i.to);
  }
  static const char* side_name[4] = {"bottom", "right", "top", "left"};
  for (size_t p = 0; p < ref.patches.size(); ++p) {
    const LayoutPatch &r = ref.patches[p], &i = inst.patches[p];
    if (r.id != i.id)
      return "patch " + std::to_string(p) + ": reference id " + std::to_string(r.id) +
             ", instance id " + std::to_string(i.id);
    for (int k = 0; k < 4; ++k)
      if (r.sides[k].arc != i.sides[k].arc || r.sides[k].forward != i.sides[k].forward)
        return "patch " + std::to_string(p) + " " + side_name[k] + " side: reference arc " +
               std::to_string(r.sides[k].arc) + (r.sides[k].forward ? "" : " reversed") +
               ", instance arc " + std::to_string(i.sides[k].arc) +
               (i.sides[k].forward ? "" : " reversed");
  }
  return std::nullopt;
}

void applyReferenceCounts(const QuadLayout& reference, QuadLayout& instance,
                          const std::string& instance_name) {
  if (auto m = firstGraphMismatch(reference, instance))
    throw LayoutError(instance_name + ": layout graph differs from the reference's: " + *m);
  for (size_t a = 0; a < reference.arcs.size(); ++a) instance.arcs[a].count = reference.arcs[a].count;
}

}  // namespace isoquad
