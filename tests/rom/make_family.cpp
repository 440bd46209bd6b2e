// Writes an analytic quad family as OBJ files + params.csv, the fixtures of the CLI tests:
//   rom_make_family DIR   -> DIR/train.csv (24 bump sheets), DIR/test.csv (10 held out),
//                            DIR/bad.csv (one instance with a different quad), DIR/cyl.csv,
//                            DIR/test_cm.csv (3 held out, height labelled in another unit)
// Header cells carry units (`height[mm]`) where the parameter has one.
#include <cstdio>
#include <fstream>
#include <string>

#include "quads/quad_mesh_io.h"
#include "rom_test_families.h"

using namespace isoquad;

namespace {
void writeFamily(const std::string& dir, const std::string& name, const Eigen::MatrixXd& P,
                 const std::vector<std::string>& headers, bool cylinder, int corrupt = -1) {
  std::ofstream csv(dir + "/" + name + ".csv");
  csv << "mesh";
  for (const auto& h : headers) csv << "," << h;
  csv << "\n";
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    const Eigen::VectorXd p = P.row(i).transpose();
    QuadMesh m = cylinder ? rom::fam::cylinder(p(0), p(1)) : rom::fam::bumpSheet(p);
    if (i == corrupt) std::swap(m.quads[3][0], m.quads[3][1]);
    const std::string file = name + "_" + std::to_string(i) + (i % 2 ? ".ply" : ".obj");
    writeQuadMesh(dir + "/" + file, m);
    csv << file;
    for (Eigen::Index d = 0; d < p.size(); ++d) {
      char b[40];
      std::snprintf(b, sizeof b, ",%.17g", p(d));
      csv << b;
    }
    csv << "\n";
  }
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: rom_make_family DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  const Eigen::Vector3d lo(0.2, 0.3, 0), hi(1, 0.7, 1);
  const std::vector<std::string> names{"height[mm]", "position[mm]", "stretch"};
  writeFamily(dir, "train", rom::fam::randomPoints(24, lo, hi, 1), names, false);
  writeFamily(dir, "test", rom::fam::randomPoints(10, lo + Eigen::Vector3d::Constant(0.05),
                                                  hi - Eigen::Vector3d::Constant(0.05), 2), names, false);
  writeFamily(dir, "test_cm", rom::fam::randomPoints(3, lo + Eigen::Vector3d::Constant(0.05),
                                                     hi - Eigen::Vector3d::Constant(0.05), 5),
              {"height[cm]", "position[mm]", "stretch"}, false);
  writeFamily(dir, "bad", rom::fam::randomPoints(5, lo, hi, 3), names, false, 3);
  writeFamily(dir, "cyl", rom::fam::randomPoints(8, Eigen::Vector2d(1, 2), Eigen::Vector2d(3, 5), 4),
              {"radius", "height"}, true);
  return 0;
}
