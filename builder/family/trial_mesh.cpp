// A layout's trial quads on the reference (trial_mesh.h).
#include "family/trial_mesh.h"

#include "layout/arc_counts.h"
#include "mesh/topology.h"
#include "quads/extract_quads.h"

namespace isoquad {

LayoutCheckOptions layoutChecksFor(const TriMesh& mesh) {
  LayoutCheckOptions o;
  o.expected_euler = int(computeTopology(mesh).euler);
  return o;
}

Result<TrialMesh> trialMesh(const TriMesh& mesh, const LayoutCurves& curves, const TrialSizing& sizing) {
  using R = Result<TrialMesh>;
  auto e = embedLayout(mesh, curves);
  if (!e) return R::failure("does not embed: " + e.error);
  if (e.value->flipped) return R::failure(std::to_string(e.value->flipped) + " triangles flip in the patch maps");
  QuadLayout layout = e.value->layout;
  setCounts(layout, sizing.faces ? countsForFaceCount(layout, *sizing.faces) : countsForEdgeLength(layout, sizing.edge_length));
  TrialMesh out;
  try {
    requireValidLayout(layout, "the layout", layoutChecksFor(mesh));
    std::vector<PatchMap> maps;
    for (size_t p = 0; p < layout.patches.size(); ++p) maps.push_back(e.value->patchMap(int(p)));
    // No distance to the input: it costs 5-15 times the rest of the trial (docs/layout.md).
    out.quality = elementQuality(extractQuads(layout, maps));
  } catch (const std::exception& err) {  // LayoutError, or a patch map's point outside its domain
    return R::failure(err.what());
  }
  if (out.quality.inverted) return R::failure(std::to_string(out.quality.inverted) + " quads are inverted (scaled Jacobian <= 0)");
  for (const LayoutNode& n : e.value->layout.nodes) out.irregular_nodes += n.irregular;  // annotated by the embedding
  out.embedded = e.value;
  return R::success(std::move(out));
}

}  // namespace isoquad
