#include "rom/validation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "quads/quad_mesh_io.h"
#include "rom/snapshots.h"

namespace isoquad::rom {

ValidationResult validateRom(const Rom& rom, const ParamTable& table, Progress& progress) {
  const size_t D = rom.parameters.size();
  std::vector<Eigen::Index> column(D);
  for (size_t d = 0; d < D; ++d) {
    const auto& name = rom.parameters[d].name;
    auto it = std::find(table.names.begin(), table.names.end(), name);
    if (it == table.names.end())
      throw std::runtime_error(table.csv_path + ": no column for the ROM's parameter '" + name + "'");
    column[d] = Eigen::Index(it - table.names.begin());
    // Units are labels, never converted: values in another unit would be silently wrong.
    const std::string& unit = size_t(column[d]) < table.units.size() ? table.units[size_t(column[d])] : "";
    if (!unit.empty() && !rom.parameters[d].unit.empty() && unit != rom.parameters[d].unit)
      throw std::runtime_error(table.csv_path + ": column '" + name + "' is in " + unit + ", the ROM's parameter in " +
                               rom.parameters[d].unit + " (values are not converted)");
  }
  ValidationResult r;
  double sum2 = 0;
  const size_t N = rom.vertexCount();
  for (size_t i = 0; i < table.meshes.size(); ++i) {
    progress.report("validation", i + 1, table.meshes.size(), table.meshes[i]);
    const QuadMesh mesh = readQuadMesh(table.meshes[i]);
    if (std::string diff = connectivityDifference(rom.topology, mesh); !diff.empty())
      throw std::runtime_error(table.csv_path + ": instance " + std::to_string(i) + " (" + table.meshes[i] +
                               ") does not have the ROM's connectivity: " + diff);
    Eigen::VectorXd raw(static_cast<Eigen::Index>(D));
    bool outside = false;
    for (size_t d = 0; d < D; ++d) {
      raw(Eigen::Index(d)) = table.values(Eigen::Index(i), column[d]);
      const auto& p = rom.parameters[d];
      outside |= p.period == 0 && (raw(Eigen::Index(d)) < p.min || raw(Eigen::Index(d)) > p.max);
    }
    r.extrapolated += outside;
    const Eigen::VectorXd x = predictPositions(rom, raw);
    double s = 0, mx = 0;
    for (size_t v = 0; v < N; ++v) {
      const Eigen::Vector3d truth(mesh.positions[v][0], mesh.positions[v][1], mesh.positions[v][2]);
      const double d2 = (x.segment<3>(Eigen::Index(3 * v)) - truth).squaredNorm();
      s += d2;
      mx = std::max(mx, d2);
    }
    sum2 += s;
    r.meshes.push_back(table.meshes[i]);
    r.rms.push_back(std::sqrt(s / double(N)));
    r.max.push_back(std::sqrt(mx));
    r.max_all = std::max(r.max_all, r.max.back());
  }
  r.rms_all = std::sqrt(sum2 / double(N * std::max<size_t>(1, table.meshes.size())));
  progress.done("validation", std::to_string(table.meshes.size()) + " instances");
  return r;
}

}  // namespace isoquad::rom
