#pragma once
// The integer data a seamless parameterization needs (seamless_param.h), read off a reference
// map given in charts: the per-patch maps of a quad layout (each patch its n x m rectangle,
// nodes at integer points), or an analytic map with periods. The charts are developed along
// the cut's dual tree into one chart of the cut mesh, turned by the quarter that aligns it
// with the combed field, and each cut arc's translation is read where its two sides meet.
// Nothing is rounded: the translations come out as the reference has them, and
// integerTranslations refuses any that is not an integer.
#include <array>
#include <vector>

#include "param/global/cut_graph.h"
#include "param/global/seamless_param.h"

namespace isoquad {

struct ChartTranslations {
  std::vector<UV> translation;   // per cut arc
  std::vector<UV> wedge_uv;      // the developed reference per wedge (the map the translations belong to)
  int quarter = 0;               // quarter turns applied to align the reference with the field
  size_t misaligned_faces = 0;   // faces whose reference gradient is nearer another quarter
};

// `corner_uv`, per halfedge with a face: the point of from_vertex(h) in face(h)'s chart (any
// value on boundary halfedges). Charts of faces sharing an edge must differ by a rotation by a
// multiple of 90 degrees and a translation, and the reference must be seamless where the cut
// does not run; each arc's two sides must differ by the field's own rotation. Errors say which
// edge, vertex or arc breaks that, by how much (tolerance in the reference's units).
Result<ChartTranslations> translationsFromCharts(const TriMesh& mesh, const CutGraph& cut, const std::vector<UV>& corner_uv,
                                                 double tolerance = 1e-7);

// The translations as integers; refuses one further than `tolerance` from an integer.
Result<std::vector<std::array<int, 2>>> integerTranslations(const ChartTranslations& t, double tolerance = 1e-6);

}  // namespace isoquad
