// Triangle shape statistics of mesh files (any format loadMesh reads, CAD included): how near
// to isotropic and how evenly sized a triangulation is, the figures docs/step.md compares the
// CAD route's triangulation with gmsh's by. Optionally writes the triangles as OBJ.
// With --edges-obj, a CAD file's B-Rep edges as OBJ polylines, one object per edge named by its
// kind (where the seams and tangent edges run: lines the triangulation keeps that gmsh's may not).
// Usage: triangle_quality FILE... [--obj OUT.obj] [--edges-obj OUT.obj] [--max-edge REL]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "mesh/brep_tags.h"
#include "mesh/load_mesh.h"
#include "mesh/mesh_error.h"

using namespace isoquad;

namespace {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, size_t(q * double(v.size())))];
}

void report(const LoadedMesh& m) {
  const TriMesh& mesh = *m.mesh;
  const double diag = boundingBoxDiagonal(mesh), mean = meanEdgeLength(mesh);
  std::vector<double> aspect, min_angle, length, aspect_edge;
  // CAD input: the triangles with a side on a B-Rep edge apart (their edge points are fixed).
  OpenMesh::EPropHandleT<int> brep_edge;
  const bool cad = mesh.get_property_handle(brep_edge, kPropBrepEdge);
  for (auto e : mesh.edges()) length.push_back(mesh.calc_edge_length(e) / mean);
  for (auto f : mesh.faces()) {
    Vec3 p[3];
    int k = 0;
    for (auto v : mesh.fv_range(f)) p[k++] = mesh.point(v);
    double l[3], lmax = 0;
    for (int i = 0; i < 3; ++i) lmax = std::max(lmax, l[i] = (p[(i + 1) % 3] - p[i]).norm());
    const double area = ((p[1] - p[0]) % (p[2] - p[0])).norm() / 2;
    // Aspect: longest edge over the height onto it, scaled to 1 for the equilateral triangle.
    aspect.push_back(area > 0 ? lmax * lmax / (2 * area) * std::sqrt(3.0) / 2 : INFINITY);
    if (cad)
      for (auto e : mesh.fe_range(f))
        if (mesh.property(brep_edge, e) >= 0) {
          aspect_edge.push_back(aspect.back());
          break;
        }
    double a = M_PI;
    for (int i = 0; i < 3; ++i) {
      const Vec3 u = p[(i + 1) % 3] - p[i], w = p[(i + 2) % 3] - p[i];
      a = std::min(a, std::acos(std::clamp((u | w) / (u.norm() * w.norm()), -1.0, 1.0)));
    }
    min_angle.push_back(a * 180 / M_PI);
  }
  std::printf("%s: %zu triangles, %zu vertices, mean edge %.4g (%.3g %% of diag %.4g)\n", m.path.c_str(),
              mesh.n_faces(), mesh.n_vertices(), mean, 100 * mean / diag, diag);
  std::printf("  edge / mean   p5 %.2f  p50 %.2f  p95 %.2f  max %.2f\n", quantile(length, 0.05), quantile(length, 0.5),
              quantile(length, 0.95), quantile(length, 1.0));
  std::printf("  aspect        p50 %.2f  p95 %.2f  p99 %.2f  max %.1f   (1 = equilateral)\n", quantile(aspect, 0.5),
              quantile(aspect, 0.95), quantile(aspect, 0.99), quantile(aspect, 1.0));
  if (cad)
    std::printf("  aspect on a B-Rep edge (%zu triangles)  p50 %.2f  p95 %.2f  p99 %.2f  max %.1f\n", aspect_edge.size(),
                quantile(aspect_edge, 0.5), quantile(aspect_edge, 0.95), quantile(aspect_edge, 0.99),
                quantile(aspect_edge, 1.0));
  std::printf("  min angle     p1 %.1f  p5 %.1f  p50 %.1f deg; below 20 deg: %.2f %%\n", quantile(min_angle, 0.01),
              quantile(min_angle, 0.05), quantile(min_angle, 0.5),
              100.0 * double(std::count_if(min_angle.begin(), min_angle.end(), [](double a) { return a < 20; })) /
                  double(std::max<size_t>(1, min_angle.size())));
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> files;
  std::string obj, edges_obj;
  LoadOptions options;
  options.self_intersections = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--obj") && i + 1 < argc) obj = argv[++i];
    else if (!std::strcmp(argv[i], "--edges-obj") && i + 1 < argc) edges_obj = argv[++i];
    else if (!std::strcmp(argv[i], "--max-edge") && i + 1 < argc) options.read.cad.max_edge = std::atof(argv[++i]);
    else files.push_back(argv[i]);
  }
  if (files.empty()) {
    std::fprintf(stderr, "usage: triangle_quality FILE... [--obj OUT.obj] [--edges-obj OUT.obj] [--max-edge REL]\n");
    return 2;
  }
  for (const std::string& f : files) {
    try {
      LoadedMesh m = loadMesh(f, options);
      if (!m.mesh) {
        std::fprintf(stderr, "%s: no valid mesh\n", f.c_str());
        return 1;
      }
      report(m);
      if (!obj.empty()) {
        std::ofstream out(obj);
        out.precision(12);
        for (auto v : m.mesh->vertices()) {
          const Vec3 p = m.mesh->point(v);
          out << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
        }
        for (auto fh : m.mesh->faces()) {
          out << 'f';
          for (auto v : m.mesh->fv_range(fh)) out << ' ' << v.idx() + 1;
          out << '\n';
        }
      }
      if (const BrepTags* tags = brepTags(*m.mesh); tags && !edges_obj.empty()) {
        std::ofstream out(edges_obj);
        out.precision(12);
        for (auto v : m.mesh->vertices()) {
          const Vec3 p = m.mesh->point(v);
          out << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
        }
        for (size_t i = 0; i < tags->edges.size(); ++i) {
          const cad::CadEdge& e = tags->edges[i];
          out << "o edge" << i << '_' << cad::edgeKindName(e.kind) << "\nl";
          for (int p : e.points) out << ' ' << p + 1;
          out << '\n';
        }
      }
    } catch (const MeshError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return 1;
    }
  }
  return 0;
}
