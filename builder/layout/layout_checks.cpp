#include "layout/layout_checks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

namespace isoquad {
namespace {

std::string patchName(const QuadLayout& l, size_t p) {
  return "patch " + std::to_string(p) + " (id " + std::to_string(l.patches[p].id) + ")";
}

const char* kSideName[4] = {"bottom", "right", "top", "left"};

bool badIndices(const QuadLayout& l, std::vector<std::string>& out) {
  const int V = static_cast<int>(l.nodes.size()), E = static_cast<int>(l.arcs.size());
  size_t before = out.size();
  for (int a = 0; a < E; ++a) {
    const LayoutArc& arc = l.arcs[a];
    if (arc.from < 0 || arc.from >= V || arc.to < 0 || arc.to >= V)
      out.push_back("arc " + std::to_string(a) + " joins nodes " + std::to_string(arc.from) +
                    " and " + std::to_string(arc.to) + ", but there are " + std::to_string(V) +
                    " nodes");
  }
  for (size_t p = 0; p < l.patches.size(); ++p)
    for (int k = 0; k < 4; ++k) {
      int a = l.patches[p].sides[k].arc;
      if (a < 0 || a >= E)
        out.push_back(patchName(l, p) + ": " + kSideName[k] + " side names arc " +
                      std::to_string(a) + ", but there are " + std::to_string(E) + " arcs");
    }
  return out.size() != before;
}

void checkArcs(const QuadLayout& l, const LayoutCheckOptions& o, std::vector<std::string>& out) {
  const double tol = o.endpoint_tolerance * layoutDiagonal(l);
  for (size_t a = 0; a < l.arcs.size(); ++a) {
    const LayoutArc& arc = l.arcs[a];
    std::string name = "arc " + std::to_string(a);
    // A loop arc (from == to) is allowed: the torus' one patch has loops for sides. A patch
    // that uses one must have all four corners on that node (checkPatches).
    if (o.require_counts && arc.count < 1)
      out.push_back(name + " has subdivision count " + std::to_string(arc.count) +
                    " (must be >= 1)");
    if (arc.polyline.size() < 2) {
      out.push_back(name + " has a polyline of " + std::to_string(arc.polyline.size()) +
                    " points (needs >= 2)");
      continue;
    }
    for (size_t i = 0; i < arc.polyline.size(); ++i)
      if (!std::isfinite(arc.polyline[i].sqrnorm())) {
        out.push_back(name + ": polyline point " + std::to_string(i) + " is not finite");
        break;
      }
    if ((arc.polyline.front() - l.nodes[arc.from].position).norm() > tol)
      out.push_back(name + ": polyline starts away from its start node " +
                    std::to_string(arc.from));
    if ((arc.polyline.back() - l.nodes[arc.to].position).norm() > tol)
      out.push_back(name + ": polyline ends away from its end node " + std::to_string(arc.to));
  }
}

void checkPatches(const QuadLayout& l, const LayoutCheckOptions& o,
                  std::vector<std::string>& out) {
  std::set<int> ids;
  for (size_t p = 0; p < l.patches.size(); ++p) {
    const LayoutPatch& patch = l.patches[p];
    const std::string name = patchName(l, p);
    if (!ids.insert(patch.id).second) out.push_back(name + ": patch id used twice");
    for (int k = 0; k < 4; ++k) {
      const PatchSide& s = patch.sides[k];
      const PatchSide& t = patch.sides[(k + 1) % 4];
      if (sideEnd(l, s) != sideStart(l, t))
        out.push_back(name + ": " + kSideName[k] + " side (arc " + std::to_string(s.arc) +
                      ") ends at node " + std::to_string(sideEnd(l, s)) + " but the " +
                      kSideName[(k + 1) % 4] + " side (arc " + std::to_string(t.arc) +
                      ") starts at node " + std::to_string(sideStart(l, t)));
    }
    std::array<int, 4> c = patchCorners(l, patch);
    bool all_loops = true;  // one node, four loop sides: the one-patch torus
    for (const PatchSide& side : patch.sides) all_loops = all_loops && l.arcs[side.arc].from == l.arcs[side.arc].to;
    const size_t distinct = std::set<int>(c.begin(), c.end()).size();
    if (distinct != 4 && !(distinct == 1 && all_loops))
      out.push_back(name + ": corners " + std::to_string(c[0]) + "," + std::to_string(c[1]) +
                    "," + std::to_string(c[2]) + "," + std::to_string(c[3]) +
                    " are not 4 distinct nodes");
    if (!o.require_counts) continue;
    for (int k = 0; k < 2; ++k) {
      int n0 = l.arcs[patch.sides[k].arc].count, n1 = l.arcs[patch.sides[k + 2].arc].count;
      if (n0 != n1)
        out.push_back(name + ": opposite sides " + kSideName[k] + " (arc " +
                      std::to_string(patch.sides[k].arc) + ", count " + std::to_string(n0) +
                      ") and " + kSideName[k + 2] + " (arc " +
                      std::to_string(patch.sides[k + 2].arc) + ", count " +
                      std::to_string(n1) + ") differ");
    }
  }
}

// Each arc borders one patch and the boundary, or two patches walking it in opposite
// directions (consistent orientation); the stored boundary flag must say which.
void checkArcUse(const QuadLayout& l, std::vector<std::string>& out) {
  std::vector<std::vector<std::pair<size_t, bool>>> uses(l.arcs.size());
  for (size_t p = 0; p < l.patches.size(); ++p)
    for (const PatchSide& s : l.patches[p].sides) uses[s.arc].push_back({p, s.forward});
  for (size_t a = 0; a < l.arcs.size(); ++a) {
    const std::string name = "arc " + std::to_string(a);
    const auto& u = uses[a];
    if (u.empty()) {
      out.push_back(name + " borders no patch");
    } else if (u.size() > 2) {
      std::string list;
      for (const auto& [p, f] : u) list += (list.empty() ? "" : ", ") + std::to_string(p);
      out.push_back(name + " borders " + std::to_string(u.size()) + " patch sides (patches " +
                    list + "); an arc borders at most two");
    } else if (u.size() == 2 && u[0].second == u[1].second) {
      out.push_back(name + ": patches " + std::to_string(u[0].first) + " and " +
                    std::to_string(u[1].first) +
                    " walk it in the same direction (inconsistent orientation)");
    }
    bool boundary = u.size() == 1;
    if (l.arcs[a].boundary != boundary)
      out.push_back(name + (boundary ? " borders one patch but is not flagged boundary"
                                     : " is flagged boundary but does not border exactly one patch"));
  }
}

// Returns false when a node problem makes the Gauss-Bonnet identity meaningless.
bool checkNodes(const QuadLayout& l, std::vector<std::string>& out) {
  std::vector<int> valence(l.nodes.size(), 0), boundary_arcs(l.nodes.size(), 0);
  for (const LayoutArc& a : l.arcs)
    for (int end : {a.from, a.to}) {
      ++valence[end];
      if (a.boundary) ++boundary_arcs[end];
    }
  bool ok = true;
  for (size_t v = 0; v < l.nodes.size(); ++v) {
    const LayoutNode& n = l.nodes[v];
    const std::string name = "node " + std::to_string(v);
    if (valence[v] == 0) {
      out.push_back(name + " lies on no arc");
      ok = false;
      continue;
    }
    if (n.valence != valence[v]) {
      out.push_back(name + ": stored valence " + std::to_string(n.valence) + ", its arcs give " +
                    std::to_string(valence[v]));
      ok = false;
    }
    if (n.on_boundary != (boundary_arcs[v] > 0)) {
      out.push_back(name + (n.on_boundary ? " is flagged boundary but touches no boundary arc"
                                          : " touches a boundary arc but is not flagged boundary"));
      ok = false;
    }
    if (boundary_arcs[v] != 0 && boundary_arcs[v] != 2) {
      out.push_back(name + " touches " + std::to_string(boundary_arcs[v]) +
                    " boundary arcs (a boundary node has exactly 2; more is a pinch)");
      ok = false;
    }
    bool irregular = n.valence != (n.on_boundary ? 3 : 4);
    if (n.irregular != irregular)
      out.push_back(name + ": irregular flag disagrees with valence " +
                    std::to_string(n.valence) + (n.on_boundary ? " on the boundary" : ""));
  }
  return ok;
}

std::string quarters(int times4) {
  if (times4 % 4 == 0) return std::to_string(times4 / 4);
  return std::to_string(times4) + "/4";
}

}  // namespace

int gaussBonnetSumTimes4(const QuadLayout& layout) {
  int sum = 0;
  for (const LayoutNode& n : layout.nodes) sum += n.on_boundary ? 3 - n.valence : 4 - n.valence;
  return sum;
}

int layoutEulerCharacteristic(const QuadLayout& layout) {
  return static_cast<int>(layout.nodes.size()) - static_cast<int>(layout.arcs.size()) +
         static_cast<int>(layout.patches.size());
}

std::vector<std::string> checkLayout(const QuadLayout& layout,
                                     const LayoutCheckOptions& options) {
  std::vector<std::string> out;
  if (layout.patches.empty()) out.push_back("the layout has no patches");
  if (badIndices(layout, out)) return out;
  checkArcs(layout, options, out);
  checkPatches(layout, options, out);
  checkArcUse(layout, out);
  if (!checkNodes(layout, out)) return out;
  // Given the checks above the sum always equals V - E + F (see the header), so eq. (3) is
  // only informative against the chi of the surface itself.
  const int gb4 = gaussBonnetSumTimes4(layout);
  if (options.expected_euler && gb4 != 4 * *options.expected_euler)
    out.push_back("eq. (3): the valence sum gives chi = " + quarters(gb4) +
                  " but the surface has chi = " + std::to_string(*options.expected_euler));
  return out;
}

void requireValidLayout(const QuadLayout& layout, const std::string& where,
                        const LayoutCheckOptions& options) {
  std::vector<std::string> problems = checkLayout(layout, options);
  if (problems.empty()) return;
  std::ostringstream msg;
  msg << where << ": invalid quad layout (" << problems.size() << " problem"
      << (problems.size() > 1 ? "s" : "") << "):";
  for (const std::string& p : problems) msg << "\n  " << p;
  throw LayoutError(msg.str());
}

}  // namespace isoquad
