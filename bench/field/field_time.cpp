// field_time MESH [QUADS.obj] [--repeat N]: the cross field of one instance mesh, timed.
// Features: detectSharpFeatures' defaults. With QUADS.obj (the instance's quads from `isoquad
// build --quads-out`, layout.json beside it) each layout node is snapped to the nearest mesh
// vertex: off features an irregular node is a cone of its valence's index; on features each
// of its quads counts a quarter turn in the sector of the mesh face nearest the quad's centroid
// (an approximation: nodes lie on feature curves, not at mesh vertices). Without it, no cones.
// Prints the field report and the best wall time of N runs (feature detection not included),
// then the seamless parameterization's cut of the field (builder/param/global) and its time.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <map>
#include <string>

#include "family_quads.h"

#include "family/build_instance.h"
#include "field/cross_field.h"
#include "mesh/sharp_features.h"
#include "param/global/cut_graph.h"
#include "quads/quad_mesh_io.h"
#include "quads/quad_topology.h"
#include "quads/quality.h"

using namespace isoquad;

int main(int argc, char** argv) {
  std::string mesh_path, quads_path;
  int repeat = 3;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--repeat" && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
    else if (mesh_path.empty()) mesh_path = a;
    else quads_path = a;
  }
  if (mesh_path.empty()) return std::fprintf(stderr, "usage: field_time MESH [QUADS.obj] [--repeat N]\n"), 2;
  try {
    TriMesh mesh = readInstanceMesh(mesh_path);
    detectSharpFeatures(mesh);
    CrossFieldInput in{sharpFeatureEdges(mesh), {}, {}};
    if (!quads_path.empty()) {
      // Layout nodes are quad vertices 0 .. nodes-1 (layout.json beside the quads).
      const QuadMesh q = readQuadMesh(quads_path);
      const std::string dir = std::filesystem::path(quads_path).parent_path().string();
      const size_t nodes = bench::readJsonFile(dir + "/layout.json")["nodes"].size();
      const QuadTopology t = analyzeQuadTopology(q);
      std::vector<std::vector<uint32_t>> quads_at(q.positions.size());
      for (uint32_t i = 0; i < q.quads.size(); ++i)
        for (uint32_t v : q.quads[i]) quads_at[v].push_back(i);
      OpenMesh::EPropHandleT<bool> sharp;
      mesh.get_property_handle(sharp, kPropFeatureEdge);
      std::vector<char> taken(mesh.n_vertices(), 0);
      auto at = [&](uint32_t v) { return Vec3(q.positions[v][0], q.positions[v][1], q.positions[v][2]); };
      std::vector<char> feature_vertex(mesh.n_vertices(), 0);
      for (auto e : mesh.edges())
        if (mesh.is_boundary(e) || mesh.property(sharp, e))
          feature_vertex[size_t(mesh.from_vertex_handle(mesh.halfedge_handle(e, 0)).idx())] =
              feature_vertex[size_t(mesh.to_vertex_handle(mesh.halfedge_handle(e, 0)).idx())] = 1;
      const double edge = meanEdgeLength(mesh);
      std::vector<int> region(mesh.n_faces(), -1);  // faces joined across non-feature edges
      for (auto f0 : mesh.faces()) {
        if (region[size_t(f0.idx())] >= 0) continue;
        std::vector<int> stack{f0.idx()};
        region[size_t(f0.idx())] = f0.idx();
        while (!stack.empty()) {
          const auto f = TriMesh::FaceHandle(stack.back());
          stack.pop_back();
          for (auto h : mesh.fh_range(f)) {
            const auto e = mesh.edge_handle(h);
            if (mesh.is_boundary(e) || mesh.property(sharp, e)) continue;
            const int g = mesh.face_handle(mesh.opposite_halfedge_handle(h)).idx();
            if (region[size_t(g)] < 0) region[size_t(g)] = f0.idx(), stack.push_back(g);
          }
        }
      }
      for (uint32_t v = 0; v < nodes && v < q.positions.size(); ++v) {
        // The nearest vertex; a boundary node takes the nearest boundary vertex, and any node
        // the nearest feature vertex when that is less than half an edge further.
        int best = -1, best_feature = -1;
        double d = 1e300, df = 1e300;
        for (auto w : mesh.vertices()) {
          const double dw = (mesh.point(w) - at(v)).norm();
          if (t.on_boundary[v] && !mesh.is_boundary(w)) continue;
          if (dw < d) d = dw, best = w.idx();
          if (feature_vertex[size_t(w.idx())] && dw < df) df = dw, best_feature = w.idx();
        }
        if (best_feature >= 0 && df < d + 0.5 * edge) best = best_feature;
        if (best < 0) return std::fprintf(stderr, "field_time: no mesh vertex for layout node %u\n", v), 1;
        if (taken[size_t(best)]) {
          std::fprintf(stderr, "field_time: two layout nodes nearest to mesh vertex %d\n", best);
          return 1;
        }
        taken[size_t(best)] = 1;
        const auto wh = TriMesh::VertexHandle(best);
        bool on_feature = mesh.is_boundary(wh);
        for (auto e : mesh.ve_range(wh)) on_feature |= mesh.property(sharp, e);
        if (!on_feature) {
          if (const int i4 = singularityIndexOfValence(int(t.valence[v]), t.on_boundary[v] != 0); i4 != 0) in.singularities.push_back({best, i4});
          continue;
        }
        // Each quad at the node counts in the sector of the node's vertex that lies in the
        // feature region of the mesh face nearest the quad's centroid (a face of that sector;
        // where the vertex has two sectors in that region, the one nearest the centroid).
        std::map<int, int> count;  // face -> quads
        for (uint32_t qi : quads_at[v]) {
          Vec3 c(0, 0, 0);
          for (uint32_t k : q.quads[qi]) c += at(k) / 4.0;
          int nearest = -1;
          double dn = 1e300;
          for (auto f : mesh.faces())
            if (double d2 = (mesh.calc_face_centroid(f) - c).sqrnorm(); d2 < dn) dn = d2, nearest = f.idx();
          const int reg = region[size_t(nearest)];
          int pick = -1;
          double dp = 1e300;
          for (auto f : mesh.vf_range(wh))
            if (region[size_t(f.idx())] == reg)
              if (double d2 = (mesh.calc_face_centroid(f) - c).sqrnorm(); d2 < dp) dp = d2, pick = f.idx();
          ++count[pick >= 0 ? pick : nearest];
        }
        for (const auto& [f, n] : count) in.corners.push_back({best, f, n});
      }
    }
    if (std::getenv("FIELD_TIME_VERBOSE")) {
      for (const auto& p : in.singularities) std::fprintf(stderr, "cone v%d index %d/4\n", p.vertex, p.index4);
      for (const auto& c : in.corners) std::fprintf(stderr, "corner v%d face %d quarters %d\n", c.vertex, c.face, c.quarters);
    }
    double best_s = 1e300, best_cpu = 1e300;
    Result<CrossField> f;
    for (int r = 0; r < repeat; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      const std::clock_t c0 = std::clock();
      f = computeCrossField(mesh, in);
      best_cpu = std::min(best_cpu, double(std::clock() - c0) / CLOCKS_PER_SEC);
      best_s = std::min(best_s, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      if (!f) break;
    }
    if (!f) return std::fprintf(stderr, "field_time: %s: %s\n", mesh_path.c_str(), f.error.c_str()), 1;
    const CrossFieldReport& r = f.value.report;
    size_t prescribed = 0, corners = 0;
    for (const Singularity& s : r.singularities)
      prescribed += s.kind == SingularityKind::Prescribed, corners += s.kind == SingularityKind::FeatureCorner;
    std::printf("%s: %zu triangles, %zu prescribed cones, %zu regions (%zu free, %zu curvature faces), %zu global rows in %d rounds\n",
                mesh_path.c_str(), size_t(mesh.n_faces()), in.singularities.size(), r.regions, r.free_regions,
                r.curvature_faces, r.global_rows, r.rounds);
    std::printf("singularities: %zu prescribed, %zu feature corners, %zu unexpected; seen elsewhere by nearest quarter: %zu "
                "(%zu edges turn >= 45 deg); max rotation %.1f deg; alignment max %.2g deg (constraint edges %.2g); energy %.4g\n",
                prescribed, corners, r.unexpected, r.seen_elsewhere.size(), r.ambiguous_edges, r.max_rotation * 180 / 3.14159265358979,
                r.alignment_max * 180 / 3.14159265358979, r.constraint_alignment_max * 180 / 3.14159265358979, r.energy);
    if (std::getenv("FIELD_TIME_VERBOSE")) {  // the edges that turn 45 degrees or more
      for (auto e : mesh.edges()) {
        const double rot = std::abs(f.value.rotation[size_t(e.idx())]) * 180 / 3.14159265358979;
        if (rot < 45) continue;
        const auto h = mesh.halfedge_handle(e, 0);
        const Vec3 p = mesh.point(mesh.from_vertex_handle(h));
        std::fprintf(stderr, "edge %d (v%d-v%d) turns %.1f deg at %.2f %.2f %.2f\n", e.idx(), mesh.from_vertex_handle(h).idx(),
                     mesh.to_vertex_handle(h).idx(), rot, p[0], p[1], p[2]);
      }
    }
    std::printf("time: %.3f s wall, %.3f s CPU (best of %d)\n", best_s, best_cpu, repeat);
    // The seamless parameterization's cut of this field (builder/param/global/cut_graph.h).
    const auto t0 = std::chrono::steady_clock::now();
    const auto cut = cutThroughCones(mesh, f.value);
    const double cut_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!cut) return std::fprintf(stderr, "field_time: %s: %s\n", mesh_path.c_str(), cut.error.c_str()), 1;
    size_t cut_edges = 0;
    for (char c : cut.value.cut) cut_edges += c;
    std::printf("cut: %zu cones, %zu arcs, %zu nodes, %zu edges, genus %d, %d boundary loops, chi of the cut mesh %ld; %.4f s wall\n",
                cut.value.cones.size(), cut.value.arcs.size(), cut.value.nodes.size(), cut_edges, cut.value.genus,
                cut.value.boundary_loops,
                long(cut.value.wedge_vertex.size()) - long(mesh.n_edges() + cut_edges) + long(mesh.n_faces()), cut_s);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "field_time: %s\n", e.what());
    return 1;
  }
  return 0;
}
