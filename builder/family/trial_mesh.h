#pragma once
// The quads a layout's curves give on the reference, measured: the trial mesh by which
// candidate layouts are scored (candidate_layouts.h). The same steps as a family's own
// meshes with the default parameterization: the curves embedded, the arc counts for the
// request's size, the layout checked, one patch map per patch, quads extracted.
#include <memory>
#include <optional>

#include "decompose/decompose.h"
#include "layout/layout_checks.h"
#include "mesh/tri_mesh.h"
#include "param/layout_embedding.h"
#include "quads/quality.h"

namespace isoquad {

// The counts' target: a face count when given, else the edge length.
struct TrialSizing {
  double edge_length = 0;
  std::optional<size_t> faces;
};

struct TrialMesh {
  std::shared_ptr<EmbeddedLayout> embedded;  // the curves embedded (counts not set)
  ElementQuality quality;
  size_t irregular_nodes = 0;  // layout nodes of irregular valence
};

// The checks a layout on `mesh` must pass (its Euler characteristic the mesh's).
LayoutCheckOptions layoutChecksFor(const TriMesh& mesh);

// Returns the trial mesh of `curves` on `mesh`, or why there is none: the curves do not embed,
// a patch map flips triangles, the layout fails its checks, extraction fails or a quad is
// inverted (scaled Jacobian <= 0).
Result<TrialMesh> trialMesh(const TriMesh& mesh, const LayoutCurves& curves, const TrialSizing& sizing);

}  // namespace isoquad
