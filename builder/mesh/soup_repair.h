#pragma once
// Safe fixes on a polygon soup. Each returns how many elements it changed, so callers can say
// exactly what --repair did.
#include "mesh/polygon_soup.h"

namespace isoquad {

// Merges vertices within `tolerance` (0: identical positions); returns how many were removed.
size_t mergeVertices(PolygonSoup& soup, double tolerance);
// Drops vertices no face uses; returns how many were dropped.
size_t removeUnreferencedVertices(PolygonSoup& soup);
// Splits polygons with more than 3 corners into a fan; returns how many polygons were split.
// (A fan is exact for convex polygons; a folded fan on a concave one is then reported by the
// zero-area / self-intersection checks rather than silently accepted.)
size_t triangulatePolygons(PolygonSoup& soup);
// Drops faces that repeat a vertex index; returns how many were dropped.
size_t removeIndexDegenerateFaces(PolygonSoup& soup);
// Drops repeated faces (same vertex set, either orientation), keeping the first; returns count.
size_t removeDuplicateFaces(PolygonSoup& soup);
// Flips faces so neighbours across every two-face edge agree, keeping the orientation of the
// first face of each component; closed components end up with positive volume (outward).
// Returns the number of faces flipped; sets `orientable` false if some component cannot be
// oriented (Moebius-like), in which case nothing in that component is flipped.
size_t orientConsistently(PolygonSoup& soup, bool& orientable);

}  // namespace isoquad
