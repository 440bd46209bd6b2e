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
  // Chords of a flat region straight in its plane (else all in the circle chart).
  bool planar_chords = true;
};

// Returns the layout curves of `mesh` made by the general construction; error naming the
// region and why when a region is outside it (genus >= 1, no loop, cannot be cut into a disk).
Result<LayoutCurves> generalLayout(TriMesh& mesh, const DecomposeOptions& options, const GeneralLayoutOptions& general = {});

}  // namespace isoquad
