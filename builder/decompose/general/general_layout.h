#pragma once
// The general layout construction (issue 16, item 1): a conforming quad layout for a mesh whose
// feature regions the templates refuse — any number of loops, any number of corners on them,
// genus 0 regions (see README.md in this folder for the method and why it is general).
//
// It runs on the reference only: its DecompositionRecord marks every region as laid out by this
// construction, and decomposeReplay refuses such a record by name, because an instance gets
// the layout through the transport (builder/transport), which carries any nodes and arcs.
#include "decompose/decompose.h"

namespace isoquad {

struct GeneralLayoutOptions {
  // Every loop carries at least this many nodes (corners first, then evenly by arc length): a
  // region's polygon needs three to be cut into cells, a loop with one would give an arc from a
  // node to itself, and with four a round hole's rim is cut into quarters (the O-grid's: cells
  // across a band between two rims are quadrilaterals, and a disk's four nodes make one).
  int min_loop_nodes = 4;
  // A loop piece longer than this many times the median piece is split evenly (edge_path_arcs.h:
  // a quad strip takes the count of its longest arc); 0: never.
  double max_piece_ratio = 2.0;
  // A loop piece that turns by more than this (degrees, its 3D turning) is split evenly by
  // turning: a cell beside a piece that bends into it (a hole's rim seen from the face round
  // it) loses the turn from its corner angles' sum (a triangle's 180 degrees, a quad's 360), so
  // a hole cut into quarters leaves a triangle beside it 90 degrees for its three corners; at
  // 45 a triangle keeps 135, a quad 315. 0 (the default): never. Off because, measured on the
  // coarse corpus (docs/corpus.md, 2026-12-22), 45 builds half the link rods but folds every hex
  // nut and one-hole plate (the cells the extra nodes make on curved regions, whose chords are
  // straight in the circle chart, have corners the chart does not show).
  double max_piece_turn = 0.0;
  // Cells also scored by the corners their subdivision makes (at the sides' midpoints, where the
  // spoke from the centre meets the side, and at the centre; read in the tangent plane). Off by
  // default: the estimate is sound in flat regions only, and on the coarse corpus it refuses
  // regions (every partition has a spoke meeting a strongly curved side at a grazing angle)
  // that mesh with it off; with max_piece_turn it is the check that the split makes sense.
  bool score_patch_corners = false;
  // Chords of a flat region straight in its plane (else all in the circle chart).
  bool planar_chords = true;
};

// Returns the layout curves of `mesh` made by the general construction; error naming the
// region and why when a region is outside it (genus >= 1, no loop, cannot be cut into a disk).
Result<LayoutCurves> generalLayout(TriMesh& mesh, const DecomposeOptions& options, const GeneralLayoutOptions& general = {});

}  // namespace isoquad
