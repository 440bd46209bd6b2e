#pragma once
// Layout embedding optimization (issue 15, item 3; after Campen and Kobbelt 2014, "Quad
// layout embedding via aligned parameterization", node relocation): the nodes and free arcs
// move to where a relaxed global parameterization puts the integer grid.
//
// One iteration: the relaxed parameterization (global_solve.h: free arcs neither field
// features nor iso-lines, irregular nodes fixed as cones, nodes on features keeping their
// feature's iso-value, every other node held near its anchor -- where the layout transfer put
// it -- by a soft point); every node not fixed moves to the preimage of its integer point
// (nodes on a sharp arc slide along it, the two sharp arcs meeting there re-cut); every free
// arc is re-traced as the iso-line segment between its nodes' integer points; the curves are
// embedded again, the layout graph checked identical to the reference's, and the constrained
// parameterization (what the quads are read from) solved on it. The iteration is kept when
// that map folds no more and its energy -- the constrained solve's plus the anchor term,
// anchor_weight * sum over nodes of (scale * distance to the anchor)^2 -- is lower;
// otherwise the optimization stops with the embedding before it.
//
// Not done: irregular nodes (the field's cones) are not relocated (no local search on the
// energy); nodes on closed sharp loops, where more than two sharp arcs meet, or at feature
// corners do not move.
#include <memory>
#include <string>
#include <vector>

#include "decompose/decompose.h"
#include "param/global_layout_maps.h"
#include "param/layout_embedding.h"

namespace isoquad {

struct EmbeddingOptions {
  int max_iterations = 3;
  // SoftPoint::weight of the anchors: a node one quad away from where the transfer put it
  // costs as much energy as one quad of surface whose map gradient is off by its full length.
  double anchor_weight = 1;
  // Stop once an iteration lowers the energy by less than this fraction.
  double min_gain = 0.01;
};

struct EmbeddingIteration {
  double relaxed_energy = 0;     // of the relaxed map (field term, soft points aside)
  double energy = 0;             // the constrained map's energy after the move
  double anchor_energy = 0;      // anchor_weight * sum (scale * distance to anchor)^2
  size_t relaxed_folds = 0, folds = 0;
  size_t moved_nodes = 0, retraced_arcs = 0;
  double max_shift = 0;          // quads: the largest node move of the iteration
  bool kept = false;
  std::string note;              // why it was not kept (empty when kept)
};

struct EmbeddingReport {
  double initial_energy = 0, final_energy = 0;  // constrained energy + anchor term
  int iterations = 0;            // kept
  size_t moves = 0;              // node moves over the kept iterations
  double max_anchor_distance = 0;  // quads: the furthest final node from its anchor
  std::vector<EmbeddingIteration> history;
  double seconds = 0;
};

struct OptimizedEmbedding {
  LayoutCurves curves;
  std::shared_ptr<EmbeddedLayout> embedded;       // counts set
  std::shared_ptr<GlobalLayoutMaps> maps;         // its constrained parameterization
  EmbeddingReport report;
};

// Starting from `curves` embedded as `embedded` (counts set from `reference`) with constrained
// maps `maps`, the optimized embedding; the start itself when no iteration lowers the energy.
// An iteration that cannot be made (a relaxed map that fails or folds, an arc the trace loses,
// curves that no longer embed, a changed graph) ends the optimization and says why in its note.
OptimizedEmbedding optimizeEmbedding(const TriMesh& mesh, const LayoutCurves& curves, std::shared_ptr<EmbeddedLayout> embedded,
                                     std::shared_ptr<GlobalLayoutMaps> maps, const QuadLayout& reference,
                                     const EmbeddingOptions& options = {});

}  // namespace isoquad
