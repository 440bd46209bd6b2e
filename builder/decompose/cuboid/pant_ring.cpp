// Hub nodes and ring of a pant: harmonic g between the two non-hub loops, its iso-curve
// through the middle of g's range on the hub.
#include "decompose/cuboid/pant_ring.h"

#include <algorithm>
#include <string>
#include <unordered_map>

#include "decompose/loops.h"
#include "surface/harmonic.h"
#include "surface/iso_curves.h"

namespace isoquad {

Result<HubRing> hubRing(const TriMesh& pant, const std::vector<int>& hub, const std::vector<int>& zero,
                        const std::vector<int>& one, double level) {
  using R = Result<HubRing>;
  auto g = harmonic_function(pant, zero, one);
  if (!g) return R::failure("pant harmonic function: " + g.error);
  const auto& f = g.value;
  size_t imax = 0, imin = 0;
  for (size_t i = 1; i < hub.size(); ++i) {
    if (f[hub[i]] > f[hub[imax]]) imax = i;
    if (f[hub[i]] < f[hub[imin]]) imin = i;
  }
  const double c = f[hub[imin]] + level * (f[hub[imax]] - f[hub[imin]]);
  if (!(f[hub[imax]] - f[hub[imin]] > 1e-9)) return R::failure("g is constant along the pant's hub loop");
  auto curves = iso_curves(pant, f, c);
  if (!curves) return R::failure("pant ring: " + curves.error);
  std::unordered_map<int, int> at;
  for (size_t i = 0; i < hub.size(); ++i) at[hub[i]] = int(i);
  const size_t n = hub.size();
  // Parameters along the hub measured from the max, so the order max < start < min < end holds.
  auto rel = [&](double t) { return std::fmod(t - double(imax) + double(n), double(n)); };
  std::vector<std::pair<double, SurfaceCurve>> rings;
  for (auto& cv : curves.value) {
    if (cv.closed || cv.points.size() < 2) continue;
    double ta = loopPosition(pant, at, n, cv.points.front()), tb = loopPosition(pant, at, n, cv.points.back());
    if (ta < 0 || tb < 0) continue;
    if (rel(ta) > rel(tb)) std::reverse(cv.points.begin(), cv.points.end()), std::swap(ta, tb);
    rings.emplace_back(length(pant, cv), std::move(cv));
  }
  if (rings.size() != 1)
    return R::failure("the pant's ring (iso-curve of g at the middle of its range on the hub) has " +
                      std::to_string(rings.size()) + " pieces joining the hub, expected 1: g along the hub is not unimodal");
  HubRing out;
  out.ring = std::move(rings[0].second);
  const double ts = rel(loopPosition(pant, at, n, out.ring.points.front()));
  const double te = rel(loopPosition(pant, at, n, out.ring.points.back()));
  const double tmin = rel(double(imin));
  if (!(ts > 0 && ts < tmin && tmin < te))
    return R::failure("the pant's ring ends do not separate g's max and min on the hub");
  out.nodes = {SurfacePoint::at_vertex(OpenMesh::VertexHandle(hub[imax])), out.ring.points.front(),
               SurfacePoint::at_vertex(OpenMesh::VertexHandle(hub[imin])), out.ring.points.back()};
  return R::success(std::move(out));
}

}  // namespace isoquad
