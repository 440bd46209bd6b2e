#pragma once
// Internal to the general construction: the arcs that run along input edges — the loops cut
// into pieces between their nodes, and the cut paths that open a region into a disk — each
// with its midpoint node (the midpoint subdivision splits every arc of the coarse graph).
#include <map>
#include <vector>

#include "decompose/general/layout_sink.h"
#include "decompose/loops.h"

namespace isoquad::general {

struct EdgePathArc {
  std::vector<int> vertices;  // input vertices from node `from` to node `to`
  int from = -1, to = -1;
  bool sharp = false;
  int mid = -1;               // midpoint node (half the arc length)
  size_t mid_segment = 0;     // the midpoint lies on vertices[mid_segment] .. vertices[mid_segment + 1]
  double mid_t = 0;           // at this fraction of that segment
  int halves[2] = {-1, -1};   // the sink's arcs from `from` to `mid` and from `mid` to `to`
};

class EdgePathArcs {
 public:
  // Adds the arc along `vertices` (skipped when it is there already, either way round); returns its index.
  int add(std::vector<int> vertices, int from, int to, bool sharp);
  // Returns the index of the arc along `vertices` (either way round), -1 when there is none.
  int find(const std::vector<int>& vertices) const;
  // Makes every arc's midpoint node and its two halves as arcs of the sink.
  void subdivide(const TriMesh& mesh, LayoutSink& sink);
  const std::vector<EdgePathArc>& arcs() const { return arcs_; }

 private:
  std::vector<EdgePathArc> arcs_;
  std::map<std::vector<int>, int> key_;
};

// Makes the loops' nodes: the feature corners; then each loop with fewer than `min_nodes`
// takes the nodes of the loops it shares an annulus region with (`partners`, loop ids; the
// nearest vertex to each, so that the two ends of a band start their arcs across it alike),
// or else nodes at the middle of its longest gaps by arc length. Loops with corners go first.
void placeLoopNodes(const TriMesh& mesh, const std::vector<MeshLoop>& loops, const std::vector<int>& corners,
                    const std::vector<std::vector<int>>& partners, int min_nodes, LayoutSink& sink);
// Adds each loop's pieces between consecutive nodes to `arcs`; a piece longer than
// `max_ratio` times the median piece is first split evenly (new nodes at the nearest loop
// vertices): a quad strip takes the count of its longest arc, so arcs of like lengths keep it
// from over-refining the short ones. So is a piece that turns by more than `max_turn` radians
// (its 3D turning between its ends, evenly by turning): a cell bounded by a piece that bends
// into it loses that turn from the sum of its corner angles (0: no such split).
void loopPieces(const TriMesh& mesh, const std::vector<MeshLoop>& loops, double max_ratio, double max_turn, LayoutSink& sink,
                EdgePathArcs& arcs);

}  // namespace isoquad::general
