// The paper's four-cuboid pant ("Cuboid decomposition templates", the 4-cuboid template) as
// a RegionLayout: on a pant whose hub loop the builder chose (FourCuboidPant), and on a pant cut
// out of a loops-n or genus region, whose hub it chooses itself (CutPant).
#include "decompose/constructions.h"

#include <algorithm>
#include <limits>

#include "decompose/cuboid/pant_four_cuboid.h"

namespace isoquad {

namespace {

using OpenMesh::VertexHandle;
using R = Result<RegionPieces>;

// The region loop along mesh loop `hub` and the other two, sorted by id; false if `hub` is none of them.
bool splitLoops(const Region& g, int hub, const RegionLoop*& hl, std::vector<const RegionLoop*>& others) {
  hl = nullptr;
  others.clear();
  for (auto& l : g.loops) {
    if (l.mesh_loop == hub) hl = &l;
    else others.push_back(&l);
  }
  std::sort(others.begin(), others.end(), [](auto a, auto b) { return a->mesh_loop < b->mesh_loop; });
  return hl != nullptr;
}

// Nodes 0-7 (the central cuboid; 0-3 on a sharp hub are sharp), then D (paper-maps), then the arcs.
void addCuboid(RegionPieces& out, const FourCuboid& fc, bool sharp_hub) {
  for (int i = 0; i < 8; ++i) out.node({fc.nodes[size_t(i)], sharp_hub && i < 4});
  for (const SurfacePoint& p : fc.branch_nodes) out.node({p, false});
  for (auto& a : fc.arcs) out.arcs.push_back({a.curve, a.from, a.to, sharp_hub && a.on_hub});
}

class FourCuboidPant final : public RegionLayout {
 public:
  ConstructionInfo info() const override {
    return {"four-cuboid", "Cuboid decomposition templates: the 4-cuboid pant", true};
  }
  R layout(const RegionInput& in) const override {
    const Region& g = *in.region;
    const PantTemplate& t = in.options->templates.pant;
    const DecompositionRecord* rec = in.reference;
    const size_t k = in.index;
    const RegionLoop* hl;
    std::vector<const RegionLoop*> others;
    splitLoops(g, in.hub, hl, others);
    FourCuboidOptions fo;
    fo.hub_square_level = t.hub_square_level;
    fo.hub_square = t.hub_square;  // the level found on every instance anew
    fo.construction = t.construction;
    if (rec) {
      if (k >= rec->pant_corner_fractions.size()) return R::failure(in.name + ": the layout records no corner fractions for it");
      fo.corner_fractions = rec->pant_corner_fractions[k];
      fo.hub_square = k < rec->pant_square_curvature.size() && rec->pant_square_curvature[k] ? HubSquare::Curvature : HubSquare::Level;
    } else {
      fo.corner_points = in.feature_points;
    }
    // paper-maps: D on the legs' (and a smooth hub's) loops at the reference's directions (pant_branch_arcs.h)
    const bool sh = in.isSharp(in.hub);
    const int branch_loop[3] = {others[0]->mesh_loop, others[1]->mesh_loop, in.hub};
    for (size_t l = 0; l < 3 && rec; ++l)
      if (size_t(branch_loop[l]) < rec->loop_directions.size()) fo.branch_directions[l] = rec->loop_directions[size_t(branch_loop[l])];
    for (size_t l = 0; l < (sh ? 2u : 3u) && rec && fo.construction == CuboidConstruction::PaperMaps; ++l)
      if (fo.branch_directions[l].size() != 4)
        return R::failure(in.name + ": the layout records " + std::to_string(fo.branch_directions[l].size()) +
                          " directions of D on " + in.loopName(branch_loop[l]) + ", paper-maps needs 4: rerun 'isoquad layout'");
    if (sh) fo.branch_directions[2].clear();  // a sharp hub's branch (another region) keeps the annulus template's
    // paper-maps on a sharp hub: the leg maps on the pant with the real branch across the hub
    // (the annulus region on the loop's other side), as the paper's pant has it.
    if (sh && fo.construction == CuboidConstruction::PaperMaps)
      for (const Region& o : in.regions->regions) {
        if (&o == &g || !o.kind.is(RegionClass::Annulus)) continue;
        for (const RegionLoop& l : o.loops)
          if (l.mesh_loop == in.hub) fo.hub_branch = &in.regions->cut.patches[size_t(o.patch)].mesh, fo.hub_branch_loop = l.vertices;
      }
    auto fc = fourCuboid(in.patch(), hl->vertices, others[0]->vertices, others[1]->vertices, sh, fo);
    if (!fc) return R::failure(in.name + ": " + fc.error);
    RegionPieces out;
    out.pant = PantChoice{in.hub, PantScheme::FourCuboid, fc.value.corner_fractions, fc.value.square_from_curvature, std::nullopt};
    addCuboid(out, fc.value, sh);
    for (size_t l = 0; l < 3; ++l)
      if (!fc.value.branch_directions[l].empty()) out.loop_directions.emplace_back(branch_loop[l], fc.value.branch_directions[l]);
    return R::success(std::move(out));
  }
};

// A pant cut out of a loops-n or genus region always takes four-cuboid: it puts 4 nodes on
// each of its loops, so neighbours across a cycle or a sharp curve meet with equal counts
// (hub-ring leaves 3 on a leg). Hub candidates on the reference: every loop (a sharp loop not
// yet a hub), the best cuboid of all kept and recorded; an instance takes the recorded hub.
class CutPant final : public RegionLayout {
 public:
  ConstructionInfo info() const override {
    return {"four-cuboid (cut pant)", "Cuboid decomposition templates: the 4-cuboid pant, hub by room", true};
  }
  R layout(const RegionInput& in) const override {
    const PantTemplate& t = in.options->templates.pant;
    const CutPantOptions& co = in.options->cut_pant;
    const TriMesh& pm = in.patch();
    const double diag = boundingBoxDiagonal(pm);
    std::string errors;
    struct Best { double score = -1; int hub = -1; double level = 0; FourCuboid fc; } best;
    for (int hub : in.hub_candidates) {
      const RegionLoop* hl;
      std::vector<const RegionLoop*> others;
      if (!splitLoops(*in.region, hub, hl, others)) return R::failure(in.name + ": not bounded by the reference's hub loop " + std::to_string(hub));
      const bool sh = in.isSharp(hub);
      const bool cycle = size_t(hub) >= in.loops->size();
      // Level 0: the hub's junction square is the hub loop itself (a sharp hub, or a cycle not
      // yet the square of a neighbouring pant: its 4 nodes are then given to that neighbour,
      // whose leg it is). Else the square is the iso-curve f3 = level. On a long pant (two
      // holes wrapped by one cycle) f3 stays low in the waist and the template's level splits
      // the square in two or squeezes the cuboid, so lower levels are tried too (per hub the
      // highest that works); the reference keeps the hub whose cuboid has the most room
      // (corners apart and off the legs' loops) and records hub and level; an instance
      // replays them.
      std::vector<double> levels;
      if (in.recorded_level) {
        levels = {*in.recorded_level};
      } else if (sh) {
        levels = {0.0};
      } else {
        if (cycle && !in.square_cycles->count(hub)) levels.push_back(0.0);
        for (double level = t.hub_square_level; level > co.smallest_level; level *= co.level_step) levels.push_back(level);
      }
      for (double level : levels) {
        FourCuboidOptions fo;
        fo.hub_square_level = level > 0 ? level : t.hub_square_level;
        auto fc = fourCuboid(pm, hl->vertices, others[0]->vertices, others[1]->vertices, level == 0, fo);
        if (!fc) {
          errors += (errors.empty() ? "" : "; ") + std::string("hub ") + std::to_string(hub) + " level " + std::to_string(level) + ": " + fc.error;
          continue;
        }
        double gap = std::numeric_limits<double>::infinity();
        for (size_t a = 0; a < 8; ++a) {
          const Vec3 x = position(pm, fc.value.nodes[a]);
          for (size_t b = a + 1; b < 8; ++b) gap = std::min(gap, (x - position(pm, fc.value.nodes[b])).norm() / diag);
          for (const RegionLoop* leg : others)  // a corner on a leg's loop leaves its branch no room
            for (int v : leg->vertices) gap = std::min(gap, (x - pm.point(VertexHandle(v))).norm() / diag);
        }
        if (gap <= co.min_room) {
          errors += (errors.empty() ? "" : "; ") + std::string("hub ") + std::to_string(hub) + " level " + std::to_string(level) +
                    ": the cuboid's corners (nearly) coincide or touch a leg's loop";
          continue;
        }
        if (gap > best.score) best = {gap, hub, sh ? 0.0 : level, std::move(fc.value)};
        break;  // the highest level that works: lower ones squeeze the square against the hub
      }
    }
    if (best.hub < 0) return R::failure(in.name + ": four-cuboid: " + errors);
    RegionPieces out;
    // A loops-n region's pants record their levels (pant_levels), not a curvature flag.
    out.pant = PantChoice{best.hub, PantScheme::FourCuboid, best.fc.corner_fractions, 0, best.level};
    const bool sh = in.isSharp(best.hub);
    for (int i = 0; i < 8; ++i) out.node({best.fc.nodes[size_t(i)], sh && i < 4});
    for (auto& a : best.fc.arcs) out.arcs.push_back({a.curve, a.from, a.to, sh && a.on_hub});
    return R::success(std::move(out));
  }
};

}  // namespace

const RegionLayout& fourCuboidPantLayout() {
  static const FourCuboidPant c;
  return c;
}
const RegionLayout& cutPantLayout() {
  static const CutPant c;
  return c;
}

}  // namespace isoquad
