#include "layout/quad_layout.h"

#include <cmath>
#include <limits>

namespace isoquad {

std::array<int, 4> patchCorners(const QuadLayout& layout, const LayoutPatch& patch) {
  std::array<int, 4> c{};
  for (int k = 0; k < 4; ++k) c[k] = sideStart(layout, patch.sides[k]);
  return c;
}

double layoutDiagonal(const QuadLayout& l) {
  Vec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  auto add = [&](const Vec3& p) {
    lo.minimize(p);
    hi.maximize(p);
  };
  for (const LayoutNode& n : l.nodes) add(n.position);
  for (const LayoutArc& a : l.arcs)
    for (const Vec3& p : a.polyline) add(p);
  double d = (hi - lo).norm();
  return (std::isfinite(d) && d > 0) ? d : 1.0;
}

void annotateLayout(QuadLayout& layout) {
  std::vector<int> uses(layout.arcs.size(), 0);
  for (const LayoutPatch& p : layout.patches)
    for (const PatchSide& s : p.sides) ++uses[s.arc];
  for (LayoutNode& n : layout.nodes) {
    n.valence = 0;
    n.on_boundary = false;
  }
  for (size_t a = 0; a < layout.arcs.size(); ++a) {
    LayoutArc& arc = layout.arcs[a];
    arc.boundary = uses[a] == 1;
    for (int end : {arc.from, arc.to}) {
      ++layout.nodes[end].valence;
      if (arc.boundary) layout.nodes[end].on_boundary = true;
    }
  }
  for (LayoutNode& n : layout.nodes) n.irregular = n.valence != (n.on_boundary ? 3 : 4);
}

}  // namespace isoquad
