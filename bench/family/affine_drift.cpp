// affine_drift AFFINE.json QUADS_DIR [REFERENCE_STEM] [--json] [--fail-above T]: vertex
// analogy on an exact-analogy family (samples/affine): every instance i is the same part mapped
// by x -> A_i x, so the analogous point of the reference's quad vertex v on instance i is
// exactly A_i A_ref^-1 q_ref(v). Per instance and vertex the drift is
//   |q_i(v) - A_i A_ref^-1 q_ref(v)| / (mean quad edge length of instance i);
// printed per instance (max, mean, worst vertex) and over the family (the reference, 0 by
// construction, left out of the family figures).
//
// AFFINE.json: {"matrices": {"<mesh>": [[a00, a01, a02], [a10, ...], [...]], ...}} (rows of A;
// 9 numbers in row-major order are accepted too; a bare {"<mesh>": matrix} object as well).
// Quads are QUADS_DIR/<mesh stem>.obj with identical connectivity. REFERENCE_STEM defaults to
// the reference recorded in QUADS_DIR/layout.json. --fail-above T: exit 3 when the family max
// exceeds T edge lengths. Exit 1 on unreadable input or differing connectivity, 2 on usage.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "family_quads.h"
#include "quads/family_checks.h"

namespace {

using Mat3 = std::array<std::array<double, 3>, 3>;

Mat3 readMatrix(const nlohmann::json& j, const std::string& mesh) {
  std::vector<double> v;
  if (j.is_array() && j.size() == 3) {
    for (const auto& row : j) {
      if (!row.is_array() || row.size() != 3) throw std::runtime_error(mesh + ": a matrix row is not 3 numbers");
      for (const auto& x : row) v.push_back(x.get<double>());
    }
  } else if (j.is_array() && j.size() == 9) {
    for (const auto& x : j) v.push_back(x.get<double>());
  } else {
    throw std::runtime_error(mesh + ": the matrix is neither 3 rows of 3 nor 9 numbers");
  }
  Mat3 a;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      a[r][c] = v[3 * r + c];
      if (!std::isfinite(a[r][c])) throw std::runtime_error(mesh + ": the matrix has a non-finite entry");
    }
  return a;
}

Mat3 multiply(const Mat3& a, const Mat3& b) {
  Mat3 m{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) m[r][c] += a[r][k] * b[k][c];
  return m;
}

Mat3 inverse(const Mat3& a, const std::string& mesh) {
  const double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                     a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                     a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  double scale = 0;
  for (const auto& row : a)
    for (double x : row) scale = std::max(scale, std::abs(x));
  if (!(std::abs(det) > 1e-12 * scale * scale * scale)) throw std::runtime_error(mesh + ": the matrix is singular");
  Mat3 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      // cofactor of (c, r) over det: the adjugate
      const int r1 = (c + 1) % 3, r2 = (c + 2) % 3, c1 = (r + 1) % 3, c2 = (r + 2) % 3;
      m[r][c] = (a[r1][c1] * a[r2][c2] - a[r1][c2] * a[r2][c1]) / det;
    }
  return m;
}

struct InstanceDrift {
  std::string stem;
  double edge = 0, max = 0, mean = 0;
  size_t worst_vertex = 0;
};

int usage() {
  std::fprintf(stderr,
               "usage: affine_drift AFFINE.json QUADS_DIR [REFERENCE_STEM] [--json] [--fail-above T]\n"
               "  drift of quad vertex v on instance i: |q_i(v) - A_i A_ref^-1 q_ref(v)| / mean edge length of i\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace isoquad;
  std::vector<std::string> pos;
  bool json_out = false;
  double fail_above = -1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--json") {
      json_out = true;
    } else if (a == "--fail-above") {
      if (i + 1 >= argc) return usage();
      char* end = nullptr;
      fail_above = std::strtod(argv[++i], &end);
      if (*end || !(fail_above >= 0)) return std::fprintf(stderr, "affine_drift: --fail-above needs a number >= 0\n"), 2;
    } else if (a == "-h" || a == "--help") {
      usage();
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      return std::fprintf(stderr, "affine_drift: unknown option %s\n", a.c_str()), 2;
    } else {
      pos.push_back(a);
    }
  }
  if (pos.size() < 2 || pos.size() > 3) return usage();
  try {
    const nlohmann::json doc = bench::readJsonFile(pos[0]);
    const nlohmann::json& mats = doc.contains("matrices") ? doc.at("matrices") : doc;
    if (!mats.is_object() || mats.empty()) throw std::runtime_error(pos[0] + ": no matrices");
    std::string ref_stem = pos.size() > 2 ? pos[2] : bench::layoutReferenceStem(pos[1]);
    if (ref_stem.empty())
      throw std::runtime_error("no REFERENCE_STEM given and no reference in " + pos[1] + "/layout.json");
    std::vector<std::string> stems;
    std::vector<Mat3> a;
    std::vector<QuadMesh> meshes;
    size_t ref = mats.size();
    for (auto it = mats.begin(); it != mats.end(); ++it) {
      const std::string stem = meshStem(it.key());
      if (stem == ref_stem) ref = stems.size();
      stems.push_back(stem);
      a.push_back(readMatrix(it.value(), it.key()));
      meshes.push_back(bench::readInstanceQuads(pos[1], it.key()));
    }
    if (ref == mats.size()) throw std::runtime_error("reference " + ref_stem + " is not in " + pos[0]);
    std::vector<const QuadMesh*> ptrs;
    for (const auto& m : meshes) ptrs.push_back(&m);
    if (auto diff = firstConnectivityDifference(ptrs, stems)) throw std::runtime_error("connectivity differs: " + *diff);
    const QuadMesh& q_ref = meshes[ref];
    if (q_ref.positions.empty()) throw std::runtime_error(ref_stem + ": empty quad mesh");
    const Mat3 ref_inv = inverse(a[ref], stems[ref]);

    std::vector<InstanceDrift> rows;
    double fam_max = 0, fam_sum = 0;
    size_t fam_count = 0, worst_inst = ref, worst_vertex = 0;
    for (size_t i = 0; i < meshes.size(); ++i) {
      const Mat3 b = multiply(a[i], ref_inv);
      InstanceDrift r;
      r.stem = stems[i];
      r.edge = meanEdgeLength(meshes[i]);
      double sum = 0;
      for (size_t v = 0; v < q_ref.positions.size(); ++v) {
        const auto& p = q_ref.positions[v];
        const auto& q = meshes[i].positions[v];
        double d2 = 0;
        for (int k = 0; k < 3; ++k) {
          const double e = q[k] - (b[k][0] * p[0] + b[k][1] * p[1] + b[k][2] * p[2]);
          d2 += e * e;
        }
        const double d = r.edge > 0 ? std::sqrt(d2) / r.edge : std::sqrt(d2);
        sum += d;
        if (d > r.max) r.max = d, r.worst_vertex = v;
      }
      r.mean = sum / double(q_ref.positions.size());
      if (i != ref) {
        fam_sum += sum;
        fam_count += q_ref.positions.size();
        if (r.max > fam_max || worst_inst == ref) fam_max = r.max, worst_inst = i, worst_vertex = r.worst_vertex;
      }
      rows.push_back(r);
    }
    const double fam_mean = fam_count ? fam_sum / double(fam_count) : 0.0;
    const bool failed = fail_above >= 0 && fam_max > fail_above;
    if (json_out) {
      nlohmann::json j = {{"affine", pos[0]},
                          {"quads", pos[1]},
                          {"reference", stems[ref]},
                          {"instances_measured", meshes.size() - 1},
                          {"vertices", q_ref.positions.size()},
                          {"max", fam_max},
                          {"mean", fam_mean},
                          {"worst_instance", stems[worst_inst]},
                          {"worst_vertex", worst_vertex},
                          {"worst_vertex_reference_position", q_ref.positions[worst_vertex]},
                          {"unit", "mean quad edge length of the instance"}};
      if (fail_above >= 0) j["fail_above"] = fail_above, j["pass"] = !failed;
      nlohmann::json list = nlohmann::json::array();
      for (const auto& r : rows)
        list.push_back({{"mesh", r.stem}, {"edge_length", r.edge}, {"max", r.max}, {"mean", r.mean}, {"worst_vertex", r.worst_vertex}});
      j["instances"] = list;
      std::printf("%s\n", j.dump(1).c_str());
    } else {
      std::printf("%zu instances, %zu quad vertices, reference %s (x_i = A_i A_ref^-1 x_ref)\n", meshes.size(),
                  q_ref.positions.size(), stems[ref].c_str());
      for (const auto& r : rows)
        std::printf("  %-20s max %.3f mean %.3f edge lengths (edge %.4g, worst vertex %zu)%s\n", r.stem.c_str(), r.max, r.mean,
                    r.edge, r.worst_vertex, r.stem == stems[ref] ? " [reference]" : "");
      const auto& w = q_ref.positions[worst_vertex];
      std::printf("affine drift max %.3f mean %.3f edge lengths over %zu instances (worst: vertex %zu at %s, reference position "
                  "%.3f %.3f %.3f)\n",
                  fam_max, fam_mean, meshes.size() - 1, worst_vertex, stems[worst_inst].c_str(), w[0], w[1], w[2]);
      if (fail_above >= 0) std::printf("%s: max %.3f %s %.3f\n", failed ? "FAIL" : "PASS", fam_max, failed ? ">" : "<=", fail_above);
    }
    return failed ? 3 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "affine_drift: %s\n", e.what());
    return 1;
  }
}
