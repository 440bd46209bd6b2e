// Pants cycles moved off the holes: level curves of a harmonic function on two pants.
#include "decompose/pants/pants_relax.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "decompose/loops.h"
#include "surface/cut.h"
#include "surface/harmonic.h"
#include "surface/iso_curves.h"

namespace isoquad {

namespace {

// Two loops are the same curve: same centroid and length, within tol.
bool same(const LoopShape& a, const LoopShape& b, double tol) {
  return (a.centroid - b.centroid).norm() <= tol && std::abs(a.length - b.length) <= tol;
}

}  // namespace

Result<RelaxedCycles> relaxPantsCycles(const TriMesh& mesh, const PantsDecomposition& pd) {
  using R = Result<RelaxedCycles>;
  RelaxedCycles out;
  out.cycles = pd.cycles;
  out.moved.assign(pd.cycles.size(), 0);
  out.levels.assign(pd.cycles.size(), 0.0);
  const double tol = 1e-6 * boundingBoxDiagonal(mesh);
  for (size_t k = 0; k < out.cycles.size(); ++k) {
    const std::string which = "cycle " + std::to_string(k);
    const LoopShape ck = closedPolylineShape(positions(mesh, out.cycles[k]));
    // The two pants along cycle k, with the cycles as they are now; their other loops.
    auto pants = cut_along(mesh, out.cycles);
    if (!pants) return R::failure(which + ": cutting into pants: " + pants.error);
    std::vector<LoopShape> side[2];
    int found = 0;
    for (const Patch& P : pants.value.patches) {
      std::vector<LoopShape> loops;
      bool along = false;
      for (const auto& l : boundary_loops(P.mesh)) {
        LoopShape s = loopShape(P.mesh, l);
        if (same(s, ck, tol)) along = true;
        else loops.push_back(s);
      }
      if (!along) continue;
      if (found == 2 || loops.size() != 2) return R::failure(which + ": its pants are not two pants with two more loops each");
      side[found++] = std::move(loops);
    }
    if (found != 2) return R::failure(which + ": " + std::to_string(found) + " pants along it, expected 2");
    // U: the two pants together (the mesh cut along the other cycles).
    std::vector<SurfaceCurve> others;
    for (size_t j = 0; j < out.cycles.size(); ++j)
      if (j != k) others.push_back(out.cycles[j]);
    auto cut = cut_along(mesh, others);
    if (!cut) return R::failure(which + ": cutting along the other cycles: " + cut.error);
    int u = -1;
    std::vector<int> zero, one;
    for (size_t p = 0; p < cut.value.patches.size() && u < 0; ++p) {
      const TriMesh& pm = cut.value.patches[p].mesh;
      auto loops = boundary_loops(pm);
      if (loops.size() != 4) continue;
      std::vector<int> z, o;
      size_t matched = 0;
      for (const auto& l : loops) {
        const LoopShape s = loopShape(pm, l);
        for (int sd = 0; sd < 2; ++sd)
          for (const LoopShape& t : side[sd])
            if (same(s, t, tol)) (sd ? o : z).insert((sd ? o : z).end(), l.begin(), l.end()), ++matched;
      }
      if (matched == 4) u = int(p), zero = std::move(z), one = std::move(o);
    }
    if (u < 0) return R::failure(which + ": the union of its two pants was not found");
    const TriMesh& U = cut.value.patches[size_t(u)].mesh;
    auto phi = harmonic_function(U, zero, one);
    if (!phi) return R::failure(which + ": harmonic function on its two pants: " + phi.error);
    // Levels whose set is one closed curve; the middle of the longest run of them.
    constexpr int kSamples = 40;
    std::vector<char> single(kSamples + 1, 0);
    for (int i = 1; i < kSamples; ++i) {
      auto c = iso_curves(U, phi.value, double(i) / kSamples);
      single[size_t(i)] = c && c.value.size() == 1 && c.value[0].closed;
    }
    int best_from = -1, best_len = 0;
    for (int i = 1; i < kSamples;) {
      if (!single[size_t(i)]) { ++i; continue; }
      int j = i;
      while (j < kSamples && single[size_t(j)]) ++j;
      if (j - i > best_len) best_len = j - i, best_from = i;
      i = j;
    }
    if (best_from < 0) continue;  // no level is a single curve: the shortest cycle stays
    const double level = (best_from + 0.5 * (best_len - 1)) / kSamples;
    auto c = iso_curves(U, phi.value, level);
    if (!c || c.value.size() != 1 || !c.value[0].closed) continue;
    SurfaceCurve moved = to_original(mesh, cut.value, u, c.value[0]);
    moved.closed = true;
    out.cycles[k] = std::move(moved);
    out.moved[k] = 1;
    out.levels[k] = level;
  }
  return R::success(std::move(out));
}

}  // namespace isoquad
