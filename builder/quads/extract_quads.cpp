#include "quads/extract_quads.h"

#include "layout/arc_geometry.h"
#include "layout/layout_checks.h"

#include <cmath>
#include <limits>

namespace isoquad {
namespace {

// First vertex index of each arc's interior points and of each patch's interior grid.
struct Offsets {
  std::vector<size_t> arc, patch;
  size_t total = 0;
};

Offsets computeOffsets(const QuadLayout& l) {
  Offsets o;
  size_t next = l.nodes.size();
  for (const LayoutArc& a : l.arcs) {
    o.arc.push_back(next);
    next += static_cast<size_t>(a.count - 1);
  }
  for (const LayoutPatch& p : l.patches) {
    o.patch.push_back(next);
    next += static_cast<size_t>(l.arcs[p.sides[0].arc].count - 1) *
            static_cast<size_t>(l.arcs[p.sides[1].arc].count - 1);
  }
  o.total = next;
  return o;
}

// Vertex k (0..count) along a side, in the side's walking direction.
uint32_t sideVertex(const QuadLayout& l, const Offsets& o, const PatchSide& s, int k) {
  const LayoutArc& a = l.arcs[s.arc];
  int along = s.forward ? k : a.count - k;  // position from the arc's `from` end
  if (along == 0) return static_cast<uint32_t>(a.from);
  if (along == a.count) return static_cast<uint32_t>(a.to);
  return static_cast<uint32_t>(o.arc[s.arc] + static_cast<size_t>(along - 1));
}

std::vector<uint32_t> gridVertices(const QuadLayout& l, const Offsets& o, int p) {
  const LayoutPatch& patch = l.patches[p];
  const int nu = l.arcs[patch.sides[0].arc].count, nv = l.arcs[patch.sides[1].arc].count;
  std::vector<uint32_t> g(static_cast<size_t>(nu + 1) * (nv + 1));
  auto at = [&](int i, int j) -> uint32_t& { return g[static_cast<size_t>(j) * (nu + 1) + i]; };
  for (int i = 0; i <= nu; ++i) {
    at(i, 0) = sideVertex(l, o, patch.sides[0], i);        // bottom: (0,0) -> (1,0)
    at(nu - i, nv) = sideVertex(l, o, patch.sides[2], i);  // top: (1,1) -> (0,1)
  }
  for (int j = 0; j <= nv; ++j) {
    at(nu, j) = sideVertex(l, o, patch.sides[1], j);       // right: (1,0) -> (1,1)
    at(0, nv - j) = sideVertex(l, o, patch.sides[3], j);   // left: (0,1) -> (0,0)
  }
  for (int j = 1; j < nv; ++j)
    for (int i = 1; i < nu; ++i)
      at(i, j) = static_cast<uint32_t>(o.patch[p] + static_cast<size_t>(j - 1) * (nu - 1) + (i - 1));
  return g;
}

std::array<double, 3> toArray(const Vec3& p) { return {p[0], p[1], p[2]}; }

}  // namespace

size_t extractedVertexCount(const QuadLayout& layout) { return computeOffsets(layout).total; }

std::vector<uint32_t> patchGridVertices(const QuadLayout& layout, int patch) {
  return gridVertices(layout, computeOffsets(layout), patch);
}

QuadMesh extractQuads(const QuadLayout& layout, const std::vector<PatchMap>& maps,
                      const ExtractOptions& options) {
  requireValidLayout(layout, "quad extraction");
  if (maps.size() != layout.patches.size())
    throw LayoutError("quad extraction: " + std::to_string(maps.size()) + " patch maps for " +
                      std::to_string(layout.patches.size()) + " patches");
  const Offsets o = computeOffsets(layout);
  if (o.total > std::numeric_limits<uint32_t>::max())
    throw LayoutError("quad extraction: the counts give more than 2^32 vertices");
  QuadMesh mesh;
  mesh.positions.resize(o.total);
  for (size_t n = 0; n < layout.nodes.size(); ++n) mesh.positions[n] = toArray(layout.nodes[n].position);
  for (size_t a = 0; a < layout.arcs.size(); ++a) {
    const LayoutArc& arc = layout.arcs[a];
    std::vector<Vec3> pts = sampleByArcLength(arc.polyline, arc.count);
    for (int k = 1; k < arc.count; ++k) mesh.positions[o.arc[a] + k - 1] = toArray(pts[k]);
  }
  if (options.arc_points_from_maps) {
    std::vector<char> done(layout.arcs.size(), 0);
    for (size_t p = 0; p < layout.patches.size(); ++p) {
      const LayoutPatch& patch = layout.patches[p];
      const int nu = layout.arcs[patch.sides[0].arc].count, nv = layout.arcs[patch.sides[1].arc].count;
      for (int s = 0; s < 4; ++s) {
        const PatchSide& side = patch.sides[size_t(s)];
        if (done[size_t(side.arc)] || !maps[p]) continue;
        done[size_t(side.arc)] = 1;
        const int count = layout.arcs[side.arc].count;
        for (int k = 1; k < count; ++k) {
          const int w = side.forward ? k : count - k;  // position along the side's walk
          const double u = s == 0 ? double(w) / nu : s == 1 ? 1.0 : s == 2 ? double(nu - w) / nu : 0.0;
          const double v = s == 0 ? 0.0 : s == 1 ? double(w) / nv : s == 2 ? 1.0 : double(nv - w) / nv;
          const Vec3 x = maps[p](u, v);
          if (!std::isfinite(x.sqrnorm()))
            throw LayoutError("quad extraction: patch " + std::to_string(p) + " gives a non-finite point on arc " +
                              std::to_string(side.arc));
          mesh.positions[o.arc[size_t(side.arc)] + size_t(k - 1)] = toArray(x);
        }
      }
    }
  }
  const double tol = options.corner_tolerance * layoutDiagonal(layout);
  const double corner_uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (size_t p = 0; p < layout.patches.size(); ++p) {
    const LayoutPatch& patch = layout.patches[p];
    const std::string name = "quad extraction: patch " + std::to_string(p) + " (id " +
                             std::to_string(patch.id) + ")";
    if (!maps[p]) throw LayoutError(name + ": no patch map");
    const std::array<int, 4> corners = patchCorners(layout, patch);
    for (int k = 0; k < 4; ++k) {
      Vec3 c = maps[p](corner_uv[k][0], corner_uv[k][1]);
      double d = (c - layout.nodes[corners[k]].position).norm();
      if (!(d <= tol))
        throw LayoutError(name + ": the map puts corner " + std::to_string(k) + " " +
                          std::to_string(d) + " away from node " + std::to_string(corners[k]) +
                          " (wrong patch, or a rotated/mirrored map?)");
    }
    const int nu = layout.arcs[patch.sides[0].arc].count;
    const int nv = layout.arcs[patch.sides[1].arc].count;
    for (int j = 1; j < nv; ++j)
      for (int i = 1; i < nu; ++i) {
        const double u = double(i) / nu, v = double(j) / nv;
        Vec3 x = maps[p](u, v);
        if (!std::isfinite(x.sqrnorm()))
          throw LayoutError(name + ": the map gives a non-finite point at (u, v) = (" +
                            std::to_string(u) + ", " + std::to_string(v) + ")");
        mesh.positions[o.patch[p] + static_cast<size_t>(j - 1) * (nu - 1) + (i - 1)] = toArray(x);
      }
    const std::vector<uint32_t> g = gridVertices(layout, o, static_cast<int>(p));
    for (int j = 0; j < nv; ++j)
      for (int i = 0; i < nu; ++i) {
        auto at = [&](int ii, int jj) { return g[static_cast<size_t>(jj) * (nu + 1) + ii]; };
        mesh.quads.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
        mesh.quad_patch.push_back(static_cast<uint32_t>(p));
      }
  }
  return mesh;
}

}  // namespace isoquad
