// The reference meshed once, its quad vertices located on it, and carried by the transport.
#include "family/carried_quads.h"

#include "family/replay_layout.h"
#include "layout/arc_counts.h"
#include "param/layout_embedding.h"
#include "quads/extract_quads.h"
#include "surface/closest_point.h"

namespace isoquad {

namespace {

std::shared_ptr<const ReferenceQuads> makeReferenceQuads(const FamilyLayout& f) {
  if (!f.transport || !f.reference_mesh || !f.reference_curves)
    throw LayoutError(f.reference + ": --param carried needs the transport (--transfer transport when the layout is made)");
  TriMesh mesh = *f.reference_mesh;  // the embedding cuts its own copy
  auto e = embedLayout(mesh, *f.reference_curves);
  if (!e) throw LayoutError(f.reference + ": the reference's layout cannot be embedded: " + e.error);
  applyReferenceCounts(f.layout, e.value->layout, f.reference);
  std::vector<PatchMap> maps;
  for (size_t p = 0; p < e.value->layout.patches.size(); ++p) maps.push_back(e.value->patchMap(int(p)));
  auto out = std::make_shared<ReferenceQuads>();
  out->quads = extractQuads(e.value->layout, maps);
  const ClosestPoint closest(*f.reference_mesh);
  out->at.reserve(out->quads.positions.size());
  for (const auto& x : out->quads.positions) out->at.push_back(closest(Vec3(x[0], x[1], x[2])));
  return out;
}

}  // namespace

const ReferenceQuads& referenceQuads(const FamilyLayout& f) {
  ReferenceQuadsOnce& once = *f.reference_quads;
  std::call_once(once.once, [&] {
    try {
      once.quads = makeReferenceQuads(f);
    } catch (const std::exception& e) {
      once.error = e.what();
    }
  });
  if (!once.quads) throw LayoutError(once.error);
  return *once.quads;
}

QuadMesh carriedQuads(const FamilyLayout& f, TriMesh& instance, const std::string& name, TransportReport* report) {
  const ReferenceQuads& ref = referenceQuads(f);
  auto images = transportPoints(*f.transport, *f.reference_mesh, instance, ref.at, report);
  if (!images) throw LayoutError(name + ": the reference's quads have no image: " + images.error);
  QuadMesh q = ref.quads;
  for (size_t i = 0; i < q.positions.size(); ++i) {
    const Vec3 x = position(instance, images.value[i]);
    q.positions[i] = {x[0], x[1], x[2]};
  }
  return q;
}

}  // namespace isoquad
