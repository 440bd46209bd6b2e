// kink_sites LAYOUT.json QUADS.obj [K]: where an instance's worst grid-line kinks
// (builder/quads/grid_kink.h) are. For the K largest turning angles: the vertex, what it is in
// the layout (node, point of arc a -- sharp or free -- or patch interior, from extractQuads'
// vertex order), its distance in mean edge lengths to the nearest irregular quad vertex and to
// the nearest layout node, and that node's valence.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "layout/layout_json.h"
#include "quads/grid_kink.h"
#include "quads/quad_mesh_io.h"
#include "quads/quality.h"

int main(int argc, char** argv) {
  using namespace isoquad;
  if (argc < 3) return std::fprintf(stderr, "usage: kink_sites LAYOUT.json QUADS.obj [K]\n"), 2;
  try {
    const QuadLayout L = loadLayoutJson(argv[1]);
    const QuadMesh q = readQuadMesh(argv[2]);
    const size_t K = argc > 3 ? size_t(std::stoul(argv[3])) : 10;
    const GridKinks k = gridKinks(q);
    const IrregularVertices irr = irregularVertices(q, layoutBoundaryCorners(L));
    std::vector<uint32_t> irregular = irr.interior;
    irregular.insert(irregular.end(), irr.boundary.begin(), irr.boundary.end());
    auto pt = [&](uint32_t v) { return q.positions[v]; };
    auto dist = [&](uint32_t a, uint32_t b) {
      const auto &x = pt(a), &y = pt(b);
      return std::sqrt((x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) + (x[2] - y[2]) * (x[2] - y[2]));
    };
    double edge = 0;
    size_t ne = 0;
    for (const auto& f : q.quads)
      for (int i = 0; i < 4; ++i) edge += dist(f[size_t(i)], f[size_t((i + 1) % 4)]), ++ne;
    edge /= double(std::max<size_t>(ne, 1));
    std::vector<int> valence(L.nodes.size(), 0);
    for (const LayoutArc& a : L.arcs) ++valence[size_t(a.from)], ++valence[size_t(a.to)];
    std::vector<std::pair<double, size_t>> order;  // (angle, index into vertices)
    for (size_t i = 0; i < k.vertices.size(); ++i)
      order.emplace_back(std::max(k.angles_deg[2 * i], k.angles_deg[2 * i + 1]), i);
    std::sort(order.rbegin(), order.rend());
    std::printf("angle_deg  vertex  what  d_irregular  d_node  node(valence, sharp)\n");
    for (size_t r = 0; r < std::min(K, order.size()); ++r) {
      const uint32_t v = k.vertices[order[r].second];
      std::string what = "interior";
      if (v < L.nodes.size()) {
        what = "node " + std::to_string(v);
      } else {
        size_t at = L.nodes.size();
        for (size_t a = 0; a < L.arcs.size(); ++a) {
          const size_t n = size_t(std::max(L.arcs[a].count - 1, 0));
          if (v < at + n) {
            what = std::string(L.arcs[a].sharp ? "sharp" : "free") + " arc " + std::to_string(a) + " point " +
                   std::to_string(v - at + 1) + "/" + std::to_string(L.arcs[a].count);
            break;
          }
          at += n;
        }
      }
      double di = 1e300, dn = 1e300;
      size_t nn = 0;
      for (uint32_t w : irregular) di = std::min(di, dist(v, w));
      for (size_t n = 0; n < L.nodes.size(); ++n)
        if (dist(v, uint32_t(n)) < dn) dn = dist(v, uint32_t(n)), nn = n;
      std::printf("%8.2f  %6u  %-28s  %6.2f  %6.2f  %zu(%d, %s)\n", order[r].first, v, what.c_str(), di / edge, dn / edge, nn,
                  valence[nn], L.nodes[nn].on_sharp ? "sharp" : "free");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kink_sites: %s\n", e.what());
    return 1;
  }
  return 0;
}
