// Boundary loops and closed sharp curves, and their matching across a family.
#include "decompose/loops.h"

#include <limits>
#include <string>

#include "surface/harmonic.h"

namespace isoquad {

namespace {

void measure(const TriMesh& mesh, MeshLoop& loop) {
  Vec3 sum(0, 0, 0);
  double total = 0;
  const size_t n = loop.vertices.size();
  for (size_t i = 0; i < n; ++i) {
    Vec3 a = mesh.point(OpenMesh::VertexHandle(loop.vertices[i]));
    Vec3 b = mesh.point(OpenMesh::VertexHandle(loop.vertices[(i + 1) % n]));
    double l = (b - a).norm();
    sum += 0.5 * l * (a + b);
    total += l;
  }
  loop.length = total;
  loop.centroid = total > 0 ? sum / total : sum;
}

std::string describe(const MeshLoop& l, size_t i) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "loop %zu (%s, centroid %.4g %.4g %.4g, length %.4g)", i,
                l.sharp ? "sharp curve" : "boundary", l.centroid[0], l.centroid[1], l.centroid[2], l.length);
  return buf;
}

}  // namespace

Result<std::vector<MeshLoop>> meshLoops(const TriMesh& mesh, const FeatureGraph& features) {
  using R = Result<std::vector<MeshLoop>>;
  std::vector<MeshLoop> out;
  for (auto& vs : boundary_loops(mesh)) {
    MeshLoop l;
    l.vertices = std::move(vs);
    measure(mesh, l);
    out.push_back(std::move(l));
  }
  for (const FeatureCurve& c : features.curves) {
    if (c.boundary) continue;
    if (!c.closed)
      return R::failure("the sharp-feature graph has an open curve (corners at vertices " +
                        std::to_string(c.vertices.front()) + " and " + std::to_string(c.vertices.back()) +
                        "): only closed sharp curves have a layout template so far");
    MeshLoop l;
    l.sharp = true;
    l.vertices = c.vertices;
    measure(mesh, l);
    out.push_back(std::move(l));
  }
  return R::success(std::move(out));
}

Result<std::vector<MeshLoop>> matchLoops(std::vector<MeshLoop> loops, const std::vector<MeshLoop>& reference) {
  using R = Result<std::vector<MeshLoop>>;
  auto count = [](const std::vector<MeshLoop>& v, bool sharp) {
    size_t n = 0;
    for (auto& l : v) n += l.sharp == sharp;
    return n;
  };
  for (bool sharp : {false, true})
    if (count(loops, sharp) != count(reference, sharp))
      return R::failure(std::string("feature graph differs from the reference: ") + std::to_string(count(loops, sharp)) +
                        (sharp ? " closed sharp curves" : " boundary loops") + ", reference has " +
                        std::to_string(count(reference, sharp)));
  std::vector<MeshLoop> out(reference.size());
  std::vector<int> taken(loops.size(), -1);
  for (size_t r = 0; r < reference.size(); ++r) {
    double best = std::numeric_limits<double>::infinity();
    int bi = -1;
    for (size_t i = 0; i < loops.size(); ++i) {
      if (loops[i].sharp != reference[r].sharp) continue;
      double d = (loops[i].centroid - reference[r].centroid).norm();
      if (d < best) best = d, bi = int(i);
    }
    if (taken[bi] >= 0)
      return R::failure("cannot match the loops to the reference's: " + describe(loops[bi], bi) +
                        " is the nearest to both reference loops " + std::to_string(taken[bi]) + " and " +
                        std::to_string(r));
    taken[bi] = int(r);
    out[r] = loops[bi];
  }
  return R::success(std::move(out));
}

SurfaceCurve loopCurve(const MeshLoop& loop) {
  SurfaceCurve c;
  c.closed = true;
  for (int v : loop.vertices) c.points.push_back(SurfacePoint::at_vertex(OpenMesh::VertexHandle(v)));
  return c;
}

}  // namespace isoquad
