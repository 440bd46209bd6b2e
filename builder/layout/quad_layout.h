#pragma once
// The quad layout (design brief, decision 3): nodes on the surface, arcs between them with an
// integer subdivision count, and four-sided patches. It is built on the reference instance,
// replayed on every instance with the same numbering, and drives quad extraction.
#include <OpenMesh/Core/Geometry/VectorT.hh>

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace isoquad {

using Vec3 = OpenMesh::Vec3d;  // same type as the TriMesh point

// Bad layout data (a file, a replay mismatch, a failed check); the message says what and where.
struct LayoutError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Where a node sits on the input mesh, if known: a face and barycentric coordinates. The layout
// only stores it; the surface stage that created the node gives it meaning.
struct FaceLocation {
  int face = -1;
  std::array<double, 3> bary{{0.0, 0.0, 0.0}};
};

struct LayoutNode {
  Vec3 position{0.0, 0.0, 0.0};
  std::optional<FaceLocation> location;
  int valence = 0;           // arc ends at the node (annotateLayout fills it)
  bool on_sharp = false;     // on a sharp feature (given by the stage that found it)
  bool on_boundary = false;  // touches a boundary arc (annotateLayout fills it)
  bool irregular = false;    // interior valence != 4 or boundary valence != 3 (annotateLayout)
};

struct LayoutArc {
  std::vector<Vec3> polyline;  // from node `from` to node `to`; ends equal the node positions
  int from = -1, to = -1;
  int count = 0;               // subdivisions along the arc; 0 = not chosen yet
  bool sharp = false;          // follows a sharp feature (given)
  bool boundary = false;       // borders one patch and the surface boundary (annotateLayout)
};

// One side of a patch: an arc, walked from->to when `forward`, to->from otherwise.
struct PatchSide {
  int arc = -1;
  bool forward = true;
};

// A four-sided patch. Sides in order bottom, right, top, left, counter-clockwise seen from
// outside; corner k is where side k starts, so corner 0 maps to (0,0) of the unit square,
// corner 1 to (1,0), corner 2 to (1,1), corner 3 to (0,1).
struct LayoutPatch {
  int id = -1;
  std::array<PatchSide, 4> sides;
  std::vector<int> faces;  // optional: the input faces the patch covers
};

struct QuadLayout {
  std::vector<LayoutNode> nodes;
  std::vector<LayoutArc> arcs;
  std::vector<LayoutPatch> patches;
};

// Node where a side starts (in the side's walking direction).
inline int sideStart(const QuadLayout& l, const PatchSide& s) {
  return s.forward ? l.arcs[s.arc].from : l.arcs[s.arc].to;
}
// Node where a side ends.
inline int sideEnd(const QuadLayout& l, const PatchSide& s) {
  return s.forward ? l.arcs[s.arc].to : l.arcs[s.arc].from;
}
// The patch's four corner nodes, corner k = start of side k (indices must be valid).
std::array<int, 4> patchCorners(const QuadLayout& layout, const LayoutPatch& patch);

// Bounding-box diagonal of the layout's nodes and arc polylines (1 when empty or degenerate),
// the length unit of its tolerances.
double layoutDiagonal(const QuadLayout& layout);

// Recomputes the derived fields: node valence, on_boundary, irregular and arc boundary flags
// (an arc used by exactly one patch side is a boundary arc). Indices must be in range.
void annotateLayout(QuadLayout& layout);

}  // namespace isoquad
