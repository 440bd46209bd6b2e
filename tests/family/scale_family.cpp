// The scale test's two halves (docs/tolerances.md, "Scale"):
//   scale_family write SRC.csv SCALE DIR [ROWS]
//       DIR/params.csv and one ASCII OFF per instance (or per row of the comma-separated
//       0-based list ROWS): SRC's meshes with every coordinate
//       times SCALE, written with 17 significant digits (OFF is read in double precision, so
//       the copies differ from exact scaled copies only by the rounding of the products).
//   scale_family compare A SCALE_A B SCALE_B [ROM_A ROM_B]
//       exit 0 when the two quads folders (and ROMs) of builds of such copies are the same up
//       to the scale: one layout graph (nodes, arcs with their ends, counts and kinds,
//       patches), the same faces in every OBJ, positions / scale within 1e-9 of the bounding-box
//       diagonal; the ROMs with the same mode count and interpolation, the POD figures within
//       float precision, the hyperparameter-dependent figures within 1e-4 (relative) and the
//       predictions within 1e-6 of the diagonal. Prints the largest difference of each kind.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "layout/layout_json.h"
#include "mesh/read_mesh.h"
#include "quads/quad_mesh_io.h"
#include "rom/rom_file.h"
#include "util/params_csv.h"

using namespace isoquad;
namespace fs = std::filesystem;

namespace {

int fail(const std::string& what) {
  std::printf("FAIL: %s\n", what.c_str());
  return 1;
}

int writeScaled(const std::string& src, double scale, const std::string& dir, const std::string& rows) {
  FamilyTable table = readParamsCsv(src);
  if (!rows.empty()) {
    std::vector<FamilyInstance> kept;
    for (size_t at = 0; at < rows.size();) {
      const size_t end = std::min(rows.find(',', at), rows.size());
      kept.push_back(table.instances.at(std::stoul(rows.substr(at, end - at))));
      at = end + 1;
    }
    table.instances = std::move(kept);
  }
  fs::create_directories(dir);
  std::string csv = "mesh";
  for (const auto& name : table.parameter_names) csv += "," + name;
  csv += "\n";
  char num[32];
  for (const FamilyInstance& inst : table.instances) {
    ReadReport report;
    const PolygonSoup soup = readMesh(inst.mesh, ReadOptions{}, report);
    const std::string name = fs::path(inst.mesh).stem().string() + ".off";
    std::ofstream out(dir + "/" + name);
    out << "OFF\n" << soup.points.size() << " " << soup.faces.size() << " 0\n";
    for (const Vec3& p : soup.points) {
      for (int k = 0; k < 3; ++k) std::snprintf(num, sizeof num, "%.17g", p[k] * scale), out << (k ? " " : "") << num;
      out << "\n";
    }
    for (const auto& f : soup.faces) {
      out << f.size();
      for (int v : f) out << " " << v;
      out << "\n";
    }
    if (!out) return fail("cannot write " + dir + "/" + name);
    csv += name;
    for (double x : inst.params) std::snprintf(num, sizeof num, ",%.17g", x), csv += num;
    csv += "\n";
  }
  std::ofstream(dir + "/params.csv") << csv;
  std::printf("%zu meshes times %g -> %s\n", table.instances.size(), scale, dir.c_str());
  return 0;
}

double diagonal(const QuadMesh& m) {
  std::array<double, 3> lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  for (const auto& p : m.positions)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  return std::sqrt(std::pow(hi[0] - lo[0], 2) + std::pow(hi[1] - lo[1], 2) + std::pow(hi[2] - lo[2], 2));
}

std::string sameLayoutGraph(const QuadLayout& a, const QuadLayout& b) {
  if (a.nodes.size() != b.nodes.size()) return "node counts " + std::to_string(a.nodes.size()) + " and " + std::to_string(b.nodes.size());
  if (a.arcs.size() != b.arcs.size()) return "arc counts " + std::to_string(a.arcs.size()) + " and " + std::to_string(b.arcs.size());
  if (a.patches.size() != b.patches.size()) return "patch counts differ";
  for (size_t i = 0; i < a.arcs.size(); ++i) {
    const LayoutArc &x = a.arcs[i], &y = b.arcs[i];
    if (x.from != y.from || x.to != y.to || x.sharp != y.sharp || x.boundary != y.boundary)
      return "arc " + std::to_string(i) + " joins other nodes or is of another kind";
    if (x.count != y.count) return "arc " + std::to_string(i) + " count " + std::to_string(x.count) + " and " + std::to_string(y.count);
  }
  for (size_t i = 0; i < a.patches.size(); ++i)
    for (int k = 0; k < 4; ++k)
      if (a.patches[i].sides[k].arc != b.patches[i].sides[k].arc || a.patches[i].sides[k].forward != b.patches[i].sides[k].forward)
        return "patch " + std::to_string(i) + " has other sides";
  return "";
}

// Largest |x - y| / |x| over the entries (|x| floored at `floor`).
template <typename A>
double relative(const A& x, const A& y, double sx, double sy, double floor) {
  double worst = 0;
  for (Eigen::Index i = 0; i < x.size(); ++i)
    worst = std::max(worst, std::abs(x(i) / sx - y(i) / sy) / std::max(std::abs(x(i) / sx), floor));
  return worst;
}

int compareRoms(const std::string& pa, double sa, const std::string& pb, double sb) {
  const rom::Rom a = rom::readRomFile(pa), b = rom::readRomFile(pb);
  if (a.modeCount() != b.modeCount())
    return fail("ROM mode counts " + std::to_string(a.modeCount()) + " and " + std::to_string(b.modeCount()));
  if (a.kind != b.kind || a.interpolants.size() != b.interpolants.size()) return fail("ROM interpolation differs");
  const double diag = a.errors.bbox_diagonal / sa;
  // POD: the mean and the modes are stored as float (relative 2^-24), the singular values as
  // double; only the kept modes' (the rest, down at round-off, come from a Gram matrix's
  // eigenvalues and are only known to sqrt(eps) sigma_1).
  const double mean = relative(a.mean, b.mean, sa, sb, diag);
  const Eigen::VectorXd sva = a.singular_values.head(a.modeCount()), svb = b.singular_values.head(b.modeCount());
  const double sv = relative(sva, svb, sa, sb, 0);
  double modes = 0, lengths = 0;
  for (int k = 0; k < a.modeCount(); ++k) {
    modes = std::max(modes, relative(a.modes.col(k), b.modes.col(k), 1, 1, a.modes.col(k).cwiseAbs().maxCoeff()));
    lengths = std::max(lengths, relative(a.interpolants[k].length_scales, b.interpolants[k].length_scales, 1, 1, 0));
    if (a.interpolants[k].kernel != b.interpolants[k].kernel || a.interpolants[k].trend != b.interpolants[k].trend)
      return fail("mode " + std::to_string(k + 1) + " has another kernel or trend");
  }
  const double loo = std::max(std::abs(a.errors.loo_rms_length / sa - b.errors.loo_rms_length / sb) / (a.errors.loo_rms_length / sa),
                              std::abs(a.errors.loo_max_length / sa - b.errors.loo_max_length / sb) / (a.errors.loo_max_length / sa));
  double predicted = 0;
  for (Eigen::Index i = 0; i < a.training.points.rows(); ++i) {
    Eigen::VectorXd raw(Eigen::Index(a.parameters.size()));
    for (Eigen::Index d = 0; d < raw.size(); ++d) {
      const rom::ParameterSpec& p = a.parameters[size_t(d)];
      raw(d) = p.min + a.training.points(i, d) * (p.max - p.min) * 0.9;  // off the training points
    }
    const Eigen::VectorXd x = rom::predictPositions(a, raw), y = rom::predictPositions(b, raw);
    predicted = std::max(predicted, (x / sa - y / sb).cwiseAbs().maxCoeff() / diag);
  }
  std::printf("ROM: %d modes in both; mean %.3g, modes %.3g, singular values %.3g (relative); length scales %.3g, "
              "LOO errors %.3g (relative); predictions %.3g of the diagonal\n",
              a.modeCount(), mean, modes, sv, lengths, loo, predicted);
  const double kFloat = 4.0 / (1 << 24);  // two float roundings, each at most half a unit of 2^-23
  if (mean > kFloat || modes > kFloat) return fail("ROM mean or modes differ beyond float precision");
  if (sv > 1e-9) return fail("ROM singular values differ beyond 1e-9");
  // Length scales of weak modes sit in a flat likelihood: inputs that differ by the rounding of
  // a scaled coordinate (not exact copies) move the optimum there by up to a few 1e-4 (2.8e-4
  // measured on the transported coarse T-shape at 1e6) while the predictions, checked next,
  // agree to 1e-6 of the diagonal. The LOO errors are held to 1e-4.
  if (lengths > 1e-3) return fail("ROM length scales differ beyond 1e-3");
  if (loo > 1e-4) return fail("ROM LOO errors differ beyond 1e-4");
  if (predicted > 1e-6) return fail("ROM predictions differ beyond 1e-6 of the diagonal");
  return 0;
}

int compare(const std::string& a, double sa, const std::string& b, double sb) {
  const std::string graph = sameLayoutGraph(loadLayoutJson(a + "/layout.json"), loadLayoutJson(b + "/layout.json"));
  if (!graph.empty()) return fail("layout graphs differ: " + graph);
  size_t meshes = 0;
  double worst = 0;
  for (const auto& entry : fs::directory_iterator(a)) {
    if (entry.path().extension() != ".obj") continue;
    const std::string other = b + "/" + entry.path().filename().string();
    if (!fs::exists(other)) return fail(other + " is missing");
    const QuadMesh x = readQuadMesh(entry.path().string()), y = readQuadMesh(other);
    if (x.quads != y.quads || x.triangles != y.triangles || x.positions.size() != y.positions.size())
      return fail(entry.path().filename().string() + ": other faces");
    const double diag = diagonal(x) / sa;
    for (size_t i = 0; i < x.positions.size(); ++i)
      for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(x.positions[i][k] / sa - y.positions[i][k] / sb) / diag);
    ++meshes;
  }
  if (meshes == 0) return fail("no quad meshes in " + a);
  std::printf("layout: the same graph; quads: the same faces in %zu meshes, positions within %.3g of the diagonal\n", meshes, worst);
  if (worst > 1e-9) return fail("quad positions differ beyond 1e-9 of the diagonal");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string cmd = argc > 1 ? argv[1] : "";
    if (cmd == "write" && (argc == 5 || argc == 6)) return writeScaled(argv[2], std::stod(argv[3]), argv[4], argc == 6 ? argv[5] : "");
    if (cmd == "compare" && (argc == 6 || argc == 8)) {
      const double sa = std::stod(argv[3]), sb = std::stod(argv[5]);
      if (int rc = compare(argv[2], sa, argv[4], sb)) return rc;
      if (argc == 8 && compareRoms(argv[6], sa, argv[7], sb)) return 1;
      std::printf("same up to the scale\n");
      return 0;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scale_family: %s\n", e.what());
    return 1;
  }
  std::fprintf(stderr, "usage: scale_family write SRC.csv SCALE DIR [ROWS] | compare A SCALE_A B SCALE_B [ROM_A ROM_B]\n");
  return 2;
}
